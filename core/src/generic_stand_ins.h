// generic_stand_ins.h (private to coopt::core): a plant and costs with the sizes, names and
// proven derivative patterns of real ones, whose values are generic numbers instead of
// physics: each derivative entry the pattern allows is a pseudo-random number of magnitude
// 1 to 2 and random sign, every other entry exactly 0.
//
// Why: PhaseCollocation's interval blocks are the transcription's chain rule through the
// node Jacobians and Hessians (hermite_simpson.cpp, lobatto_defect.cpp), branch-free double
// arithmetic. Run on these stand-ins, each block entry is a polynomial in the generic
// numbers and the point; it is exactly 0 for every choice when the patterns force it, and
// otherwise non-zero unless the numbers happen to be a root of it, which floating-point
// numbers drawn at random almost never are (PhaseCollocation takes the union over two
// independent draws). So the blocks' non-zeros are the structural ones of the real plant:
// never fewer (the patterns are proven, dependency_tracer.h), more only where a real plant's
// values are tied (a Hessian that is the Jacobian's derivative) in ways no pattern says.
//
// The numbers depend on the arguments' bits, so different nodes (and the Hermite-Simpson
// midpoint) get different ones, and the same call the same ones: no state, thread-safe.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "coopt/cost.h"
#include "coopt/plant.h"

namespace coopt::detail {

class GenericPlant final : public Plant {
 public:
  explicit GenericPlant(const Plant& real);
  int numStates() const override { return nx_; }
  int numInputs() const override { return nu_; }
  int numParams() const override { return np_; }
  std::vector<std::string> stateNames() const override { return states_; }
  std::vector<std::string> inputNames() const override { return inputs_; }
  std::vector<std::string> paramNames() const override { return params_; }
  void dynamics(const double* x, const double* u, const double* p, double* xdot) const override;
  void dynamicsJacobian(const double* x, const double* u, const double* p, double* xdot,
                        Eigen::Ref<Eigen::MatrixXd> jacobian) const override;
  /// The same generic matrix whatever the weights: their pattern is the union anyway.
  void dynamicsHessian(const double* x, const double* u, const double* p, const double* weights,
                       Eigen::Ref<Eigen::MatrixXd> hessian) const override;
  DerivativePattern dynamicsPattern() const override { return pattern_; }

 private:
  int nx_, nu_, np_;
  std::vector<std::string> states_, inputs_, params_;
  DerivativePattern pattern_;
};

class GenericRunningCost final : public RunningCost {
 public:
  explicit GenericRunningCost(const RunningCost& real) : nx_(real.numStates()), nu_(real.numInputs()), pattern_(real.pattern()) {}
  int numStates() const override { return nx_; }
  int numInputs() const override { return nu_; }
  double value(const double* x, const double* u) const override;
  double gradient(const double* x, const double* u, Eigen::Ref<Eigen::VectorXd> grad) const override;
  void hessian(const double* x, const double* u, Eigen::Ref<Eigen::MatrixXd> hess) const override;
  DerivativePattern pattern() const override { return pattern_; }

 private:
  int nx_, nu_;
  DerivativePattern pattern_;
};

class GenericFinalCost final : public FinalCost {
 public:
  explicit GenericFinalCost(const FinalCost& real) : nx_(real.numStates()), pattern_(real.pattern()) {}
  int numStates() const override { return nx_; }
  double value(const double* x) const override;
  double gradient(const double* x, Eigen::Ref<Eigen::VectorXd> grad) const override;
  void hessian(const double* x, Eigen::Ref<Eigen::MatrixXd> hess) const override;
  DerivativePattern pattern() const override { return pattern_; }

 private:
  int nx_;
  DerivativePattern pattern_;
};

}  // namespace coopt::detail
