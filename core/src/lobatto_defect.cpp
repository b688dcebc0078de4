#include "coopt/lobatto_defect.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

namespace coopt {
namespace {

// Legendre-Gauss-Lobatto nodes on [0, 1]: the ends and the roots of P'_{s-1}.
Eigen::VectorXd lobattoNodes(int s) {
  switch (s) {
    case 2: return Eigen::Vector2d(0.0, 1.0);
    case 3: return Eigen::Vector3d(0.0, 0.5, 1.0);
    case 4: {
      const double a = 0.5 / std::sqrt(5.0);
      return Eigen::Vector4d(0.0, 0.5 - a, 0.5 + a, 1.0);
    }
    case 5: {
      const double a = 0.5 * std::sqrt(3.0 / 7.0);
      Eigen::VectorXd t(5);
      t << 0.0, 0.5 - a, 0.5, 0.5 + a, 1.0;
      return t;
    }
    default:
      throw std::invalid_argument("Lobatto collocation takes 2 to 5 nodes per interval (got " +
                                  std::to_string(s) + ")");
  }
}

// [1, tau, ..., tau^(s-1)]: l_k(tau) = powers . basis.col(k).
Eigen::VectorXd powers(double tau, int s) {
  Eigen::VectorXd v(s);
  v(0) = 1.0;
  for (int j = 1; j < s; ++j) v(j) = v(j - 1) * tau;
  return v;
}

// [tau, tau^2/2, ..., tau^s/s]: int_0^tau l_k = integratedPowers . basis.col(k).
Eigen::VectorXd integratedPowers(double tau, int s) {
  Eigen::VectorXd v = powers(tau, s);
  for (int j = 0; j < s; ++j) v(j) *= tau / (j + 1);
  return v;
}

}  // namespace

LobattoDefect::LobattoDefect(const Plant& plant, int s)
    : IntervalDefect(plant, lobattoNodes(s), (s - 1) * plant.numStates()) {
  Eigen::MatrixXd vandermonde(s, s);
  for (int i = 0; i < s; ++i) vandermonde.row(i) = powers(tau_(i), s).transpose();
  basis_ = vandermonde.inverse();  // l_k(tau_i) = delta_ik; s <= 5 keeps this well conditioned
  A_.resize(s, s);
  for (int j = 0; j < s; ++j) A_.row(j) = integratedPowers(tau_(j), s).transpose() * basis_;
  weights_ = A_.row(s - 1).transpose();
}

bool LobattoDefect::evaluate(const double* w, const double* /*p*/, double h, const NodeDynamics* f,
                             Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* jacobian) {
  const int s = numNodes(), stride = nx_ + nu_, cp = s * stride, ch = cp + np_;
  const Eigen::Map<const Eigen::VectorXd> x0(w, nx_);
  for (int j = 1; j < s; ++j) {
    auto gj = g.segment((j - 1) * nx_, nx_);
    gj = (Eigen::Map<const Eigen::VectorXd>(w + j * stride, nx_) - x0) / h;
    for (int k = 0; k < s; ++k) gj -= A_(j, k) * f[k].f;
  }
  if (!jacobian) return g.allFinite();

  Eigen::MatrixXd& J = *jacobian;
  J.setZero(rows(), jacobianCols());
  const auto I = Eigen::MatrixXd::Identity(nx_, nx_);
  for (int j = 1; j < s; ++j) {
    auto Jj = J.middleRows((j - 1) * nx_, nx_);
    for (int k = 0; k < s; ++k) {
      Jj.middleCols(k * stride, stride) -= A_(j, k) * f[k].jacobian.leftCols(stride);
      Jj.middleCols(cp, np_) -= A_(j, k) * f[k].jacobian.rightCols(np_);
    }
    Jj.middleCols(j * stride, nx_) += I / h;
    Jj.leftCols(nx_) -= I / h;
    Jj.col(ch) = -(Eigen::Map<const Eigen::VectorXd>(w + j * stride, nx_) - x0) / (h * h);
  }
  return g.allFinite() && J.allFinite();
}

bool LobattoDefect::addDefectHessian(const double* w, const double* /*p*/, double h,
                                     const NodeDynamics* /*f*/, const double* lambda,
                                     Eigen::Ref<Eigen::MatrixXd> block, Eigen::VectorXd* node_weights) {
  const int s = numNodes(), stride = nx_ + nu_, ch = jacobianCols() - 1;
  const Eigen::Map<const Eigen::VectorXd> x0(w, nx_);
  for (int j = 1; j < s; ++j) {
    const Eigen::Map<const Eigen::VectorXd> lj(lambda + (j - 1) * nx_, nx_);
    for (int k = 0; k < s; ++k) node_weights[k] -= A_(j, k) * lj;
    // lambda_j^T (x_j - x_0) / h: d2/dh2 = 2 lambda_j^T (x_j - x_0) / h^3, d2/dh dx_j = -lambda_j / h^2.
    const Eigen::Map<const Eigen::VectorXd> xj(w + j * stride, nx_);
    block(ch, ch) += 2.0 * lj.dot(xj - x0) / (h * h * h);
    block.row(ch).segment(j * stride, nx_) -= lj.transpose() / (h * h);
    block.col(ch).segment(j * stride, nx_) -= lj / (h * h);
    block.row(ch).head(nx_) += lj.transpose() / (h * h);
    block.col(ch).head(nx_) += lj / (h * h);
  }
  return true;
}

void LobattoDefect::interpolate(const double* w, double h, const NodeDynamics* f, double tau,
                                Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xdot,
                                Eigen::Ref<Eigen::VectorXd> u) const {
  const int s = numNodes(), stride = nx_ + nu_;
  const Eigen::VectorXd l = basis_.transpose() * powers(tau, s);
  const Eigen::VectorXd L = basis_.transpose() * integratedPowers(tau, s);
  x = Eigen::Map<const Eigen::VectorXd>(w, nx_);
  xdot.setZero();
  u.setZero();
  for (int k = 0; k < s; ++k) {
    x += (h * L(k)) * f[k].f;
    xdot += l(k) * f[k].f;
    u += l(k) * Eigen::Map<const Eigen::VectorXd>(w + k * stride + nx_, nu_);
  }
}

}  // namespace coopt
