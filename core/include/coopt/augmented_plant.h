// coopt/augmented_plant.h: the thesis' augmented system (eq. 3.13): y = [x; alpha],
// ydot = [f(x, u, alpha); 0], with no parameters of its own. Transcribing it with the
// ordinary collocation puts a copy of alpha at every knot, and the alpha rows of the
// defects force the copies equal (eqs. 3.15-3.19).
#pragma once

#include <memory>
#include <vector>

#include "coopt/plant.h"

namespace coopt {

class AugmentedPlant final : public Plant {
 public:
  explicit AugmentedPlant(std::shared_ptr<const Plant> base);

  const Plant& base() const { return *base_; }
  int numStates() const override { return nx_ + np_; }
  int numInputs() const override { return nu_; }
  int numParams() const override { return 0; }
  std::vector<std::string> stateNames() const override;
  std::vector<std::string> inputNames() const override { return base_->inputNames(); }
  std::vector<std::string> paramNames() const override { return {}; }

  void dynamics(const double* y, const double* u, const double* p, double* ydot) const override;
  void dynamicsJacobian(const double* y, const double* u, const double* p, double* ydot,
                        Eigen::Ref<Eigen::MatrixXd> jacobian) const override;
  /// The alpha rows have zero dynamics, so only the first nx weights matter.
  void dynamicsHessian(const double* y, const double* u, const double* p, const double* weights,
                       Eigen::Ref<Eigen::MatrixXd> hessian) const override;
  void dynamicsJacobianAndHessian(const double* y, const double* u, const double* p, const double* weights,
                                  double* ydot, Eigen::Ref<Eigen::MatrixXd> jacobian,
                                  Eigen::Ref<Eigen::MatrixXd> hessian) const override;
  /// The base's pattern, its columns moved as the Jacobian's are; the alpha rows are empty.
  DerivativePattern dynamicsPattern() const override;

 private:
  std::shared_ptr<const Plant> base_;
  int nx_, nu_, np_;
  // No workspace: the base writes into the caller's matrices, whose columns are then moved
  // in place, so one plant may be evaluated from several threads at once.
};

}  // namespace coopt
