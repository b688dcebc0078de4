#include "coopt/hermite_simpson.h"

namespace coopt {

HermiteSimpsonDefect::HermiteSimpsonDefect(const Plant& plant)
    : IntervalDefect(plant, Eigen::Vector2d(0.0, 1.0), plant.numStates()), plant_(plant) {
  weights_ = Eigen::Vector2d(0.5, 0.5);  // unused: runningCost() is Simpson's rule
  c_.setZero(nx_);
  um_.setZero(nu_);
  cdot_.setZero(nx_);
  cost_grad_.setZero(nx_ + nu_);
  mid_.resize(plant);
  dc_.setZero(nx_, jacobianCols());
  dcdot_.setZero(nx_, jacobianCols());
}

void HermiteSimpsonDefect::midpoint(const double* w, double h, const NodeDynamics* f,
                                    bool with_jacobian) {
  using Eigen::Map;
  using Eigen::VectorXd;
  const int s = nx_ + nu_, cp = 2 * s, ch = 2 * s + np_;
  const Map<const VectorXd> X0(w, nx_), U0(w + nx_, nu_), X1(w + s, nx_), U1(w + s + nx_, nu_);
  const NodeDynamics &k0 = f[0], &k1 = f[1];
  c_ = 0.5 * (X0 + X1) + (h / 8.0) * (k0.f - k1.f);    // (3.7)
  um_ = 0.5 * (U0 + U1);                                // (3.4) at the midpoint
  cdot_ = (1.5 / h) * (X1 - X0) - 0.25 * (k0.f + k1.f);  // (3.8)
  if (!with_jacobian) return;

  const auto I = Eigen::MatrixXd::Identity(nx_, nx_);
  // dc/dw from (3.7), through the knot Jacobians.
  dc_.leftCols(s) = (h / 8.0) * k0.jacobian.leftCols(s);
  dc_.middleCols(s, s) = (-h / 8.0) * k1.jacobian.leftCols(s);
  dc_.leftCols(nx_) += 0.5 * I;
  dc_.middleCols(s, nx_) += 0.5 * I;
  dc_.middleCols(cp, np_) = (h / 8.0) * (k0.jacobian.rightCols(np_) - k1.jacobian.rightCols(np_));
  dc_.col(ch) = (k0.f - k1.f) / 8.0;
  // dcdot/dw from (3.8).
  dcdot_.leftCols(s) = -0.25 * k0.jacobian.leftCols(s);
  dcdot_.middleCols(s, s) = -0.25 * k1.jacobian.leftCols(s);
  dcdot_.leftCols(nx_) -= (1.5 / h) * I;
  dcdot_.middleCols(s, nx_) += (1.5 / h) * I;
  dcdot_.middleCols(cp, np_) = -0.25 * (k0.jacobian.rightCols(np_) + k1.jacobian.rightCols(np_));
  dcdot_.col(ch) = (-1.5 / (h * h)) * (X1 - X0);
}

bool HermiteSimpsonDefect::evaluate(const double* w, const double* p, double h, const NodeDynamics* f,
                                    Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* jacobian) {
  midpoint(w, h, f, jacobian != nullptr);
  if (!jacobian) {
    plant_.dynamics(c_.data(), um_.data(), p, mid_.f.data());
    g = mid_.f - cdot_;  // (3.9)
    return mid_.f.allFinite();
  }
  plant_.dynamicsJacobian(c_.data(), um_.data(), p, mid_.f.data(), mid_.jacobian);
  g = mid_.f - cdot_;  // (3.9)

  // dg/dw = f_x dc/dw + f_u du_mid/dw + f_p dp/dw - dcdot/dw.
  const int s = nx_ + nu_, cp = 2 * s;
  Eigen::MatrixXd& J = *jacobian;
  J.noalias() = mid_.jacobian.leftCols(nx_) * dc_;
  J -= dcdot_;
  const auto fu = mid_.jacobian.middleCols(nx_, nu_);
  J.middleCols(nx_, nu_) += 0.5 * fu;
  J.middleCols(s + nx_, nu_) += 0.5 * fu;
  J.middleCols(cp, np_) += mid_.jacobian.rightCols(np_);
  return mid_.f.allFinite() && mid_.jacobian.allFinite();
}

void HermiteSimpsonDefect::interpolate(const double* w, double h, const NodeDynamics* f, double tau,
                                       Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xdot,
                                       Eigen::Ref<Eigen::VectorXd> u) const {
  using Eigen::Map;
  using Eigen::VectorXd;
  const int s = nx_ + nu_;
  const Map<const VectorXd> X0(w, nx_), U0(w + nx_, nu_), X1(w + s, nx_), U1(w + s + nx_, nu_);
  const double t2 = tau * tau, t3 = t2 * tau;
  // Cubic Hermite basis (3.5) and its derivative with respect to t = tau h (3.6).
  x = (2 * t3 - 3 * t2 + 1) * X0 + (t3 - 2 * t2 + tau) * h * f[0].f + (-2 * t3 + 3 * t2) * X1 +
      (t3 - t2) * h * f[1].f;
  xdot = ((6 * t2 - 6 * tau) / h) * (X0 - X1) + (3 * t2 - 4 * tau + 1) * f[0].f + (3 * t2 - 2 * tau) * f[1].f;
  u = (1.0 - tau) * U0 + tau * U1;
}

double HermiteSimpsonDefect::runningCost(const RunningCost& l, const double* w, double h,
                                         const NodeDynamics* f, const double* node_cost,
                                         const Eigen::VectorXd* node_cost_grad,
                                         Eigen::RowVectorXd* gradient) {
  midpoint(w, h, f, gradient != nullptr);
  if (!gradient) return h / 6.0 * (node_cost[0] + 4.0 * l.value(c_.data(), um_.data()) + node_cost[1]);
  const double lc = l.gradient(c_.data(), um_.data(), cost_grad_);
  // d l(c, u_mid)/dw = l_x dc/dw + l_u du_mid/dw, with du_mid/du0 = du_mid/du1 = I/2.
  const int s = nx_ + nu_;
  Eigen::RowVectorXd& g = *gradient;
  g.noalias() = (4.0 * h / 6.0) * (cost_grad_.head(nx_).transpose() * dc_);
  g.segment(nx_, nu_) += (h / 3.0) * cost_grad_.tail(nu_).transpose();
  g.segment(s + nx_, nu_) += (h / 3.0) * cost_grad_.tail(nu_).transpose();
  g.segment(0, s) += (h / 6.0) * node_cost_grad[0].transpose();
  g.segment(s, s) += (h / 6.0) * node_cost_grad[1].transpose();
  g(jacobianCols() - 1) += (node_cost[0] + 4.0 * lc + node_cost[1]) / 6.0;
  return h / 6.0 * (node_cost[0] + 4.0 * lc + node_cost[1]);
}

}  // namespace coopt
