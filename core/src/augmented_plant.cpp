#include "coopt/augmented_plant.h"

#include <stdexcept>

namespace coopt {

AugmentedPlant::AugmentedPlant(std::shared_ptr<const Plant> base)
    : base_(std::move(base)),
      nx_(base_ ? base_->numStates() : 0),
      nu_(base_ ? base_->numInputs() : 0),
      np_(base_ ? base_->numParams() : 0) {
  if (!base_) throw std::invalid_argument("AugmentedPlant: no base plant");
  base_jacobian_.setZero(nx_, nx_ + nu_ + np_);
  base_hessian_.setZero(nx_ + nu_ + np_, nx_ + nu_ + np_);
  for (int i = 0; i < nx_; ++i) column_of_.push_back(i);
  for (int i = 0; i < nu_; ++i) column_of_.push_back(nx_ + np_ + i);
  for (int i = 0; i < np_; ++i) column_of_.push_back(nx_ + i);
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
  // The base Jacobian's columns [x | u | alpha] become [x alpha | u] of the augmented one.
  base_->dynamicsJacobian(y, u, y + nx_, ydot, base_jacobian_);
  for (int i = 0; i < np_; ++i) ydot[nx_ + i] = 0.0;
  jacobian.setZero();
  jacobian.topLeftCorner(nx_, nx_) = base_jacobian_.leftCols(nx_);
  jacobian.block(0, nx_, nx_, np_) = base_jacobian_.rightCols(np_);
  jacobian.block(0, nx_ + np_, nx_, nu_) = base_jacobian_.middleCols(nx_, nu_);
}

void AugmentedPlant::dynamicsHessian(const double* y, const double* u, const double*,
                                     const double* weights,
                                     Eigen::Ref<Eigen::MatrixXd> hessian) const {
  base_->dynamicsHessian(y, u, y + nx_, weights, base_hessian_);
  const int n = nx_ + nu_ + np_;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) hessian(column_of_[i], column_of_[j]) = base_hessian_(i, j);
}

}  // namespace coopt
