#include "coopt/augmented_plant.h"

#include <stdexcept>

#include "block_rotation.h"

namespace coopt {

AugmentedPlant::AugmentedPlant(std::shared_ptr<const Plant> base)
    : base_(std::move(base)),
      nx_(base_ ? base_->numStates() : 0),
      nu_(base_ ? base_->numInputs() : 0),
      np_(base_ ? base_->numParams() : 0) {
  if (!base_) throw std::invalid_argument("AugmentedPlant: no base plant");
}

std::vector<std::string> AugmentedPlant::stateNames() const {
  std::vector<std::string> names = base_->stateNames();
  for (const std::string& p : base_->paramNames()) names.push_back(p);
  return names;
}

void AugmentedPlant::dynamics(const double* y, const double* u, const double*,
                              double* ydot) const {
  base_->dynamics(y, u, y + nx_, ydot);
  for (int i = 0; i < np_; ++i) ydot[nx_ + i] = 0.0;
}

void AugmentedPlant::dynamicsJacobian(const double* y, const double* u, const double*,
                                      double* ydot, Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  // The base Jacobian's columns [x | u | alpha] become [x alpha | u] of the augmented one;
  // the alpha rows are zero.
  auto top = jacobian.topRows(nx_);
  base_->dynamicsJacobian(y, u, y + nx_, ydot, top);
  for (int i = 0; i < np_; ++i) ydot[nx_ + i] = 0.0;
  detail::rotateColumns(top, nx_, nx_ + nu_, nx_ + nu_ + np_);
  jacobian.bottomRows(np_).setZero();
}

void AugmentedPlant::dynamicsHessian(const double* y, const double* u, const double*,
                                     const double* weights,
                                     Eigen::Ref<Eigen::MatrixXd> hessian) const {
  // The same permutation of [x | u | alpha] to [x alpha | u], on rows and columns.
  base_->dynamicsHessian(y, u, y + nx_, weights, hessian);
  const int n = nx_ + nu_ + np_;
  detail::rotateColumns(hessian, nx_, nx_ + nu_, n);
  detail::rotateRows(hessian, nx_, nx_ + nu_, n);
}

void AugmentedPlant::dynamicsJacobianAndHessian(const double* y, const double* u, const double*,
                                                const double* weights, double* ydot,
                                                Eigen::Ref<Eigen::MatrixXd> jacobian,
                                                Eigen::Ref<Eigen::MatrixXd> hessian) const {
  // As dynamicsJacobian() and dynamicsHessian(), from one pass of the base.
  auto top = jacobian.topRows(nx_);
  base_->dynamicsJacobianAndHessian(y, u, y + nx_, weights, ydot, top, hessian);
  for (int i = 0; i < np_; ++i) ydot[nx_ + i] = 0.0;
  const int n = nx_ + nu_ + np_;
  detail::rotateColumns(top, nx_, nx_ + nu_, n);
  jacobian.bottomRows(np_).setZero();
  detail::rotateColumns(hessian, nx_, nx_ + nu_, n);
  detail::rotateRows(hessian, nx_, nx_ + nu_, n);
}

DerivativePattern AugmentedPlant::dynamicsPattern() const {
  const DerivativePattern base = base_->dynamicsPattern();
  const int n = nx_ + nu_ + np_;
  DerivativePattern out{DerivativePattern::Mask::Zero(nx_ + np_, n), base.hessian};
  out.jacobian.topRows(nx_) = base.jacobian;
  auto top = out.jacobian.topRows(nx_);
  detail::rotateColumns(top, nx_, nx_ + nu_, n);
  detail::rotateColumns(out.hessian, nx_, nx_ + nu_, n);
  detail::rotateRows(out.hessian, nx_, nx_ + nu_, n);
  return out;
}

}  // namespace coopt
