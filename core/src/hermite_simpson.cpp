#include "coopt/hermite_simpson.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "coopt/derivative_pattern.h"

namespace coopt {
namespace {

int outputsOf(const std::vector<MidpointConstraint>& constraints) {
  int rows = 0;
  for (const MidpointConstraint& c : constraints) rows += c.g->numOutputs();
  return rows;
}

}  // namespace

HermiteSimpsonDefect::HermiteSimpsonDefect(const Plant& plant, bool bound_midpoints,
                                           std::vector<MidpointConstraint> midpoint_constraints)
    : IntervalDefect(plant, Eigen::Vector2d(0.0, 1.0),
                     (bound_midpoints ? 2 : 1) * plant.numStates() + outputsOf(midpoint_constraints)),
      plant_(plant),
      bound_midpoints_(bound_midpoints),
      midpoint_constraints_(std::move(midpoint_constraints)),
      midpoint_rows_(outputsOf(midpoint_constraints_)) {
  int most_args = 1, most_outputs = 1;
  for (const MidpointConstraint& c : midpoint_constraints_) {
    most_args = std::max(most_args, c.g->numArguments());
    most_outputs = std::max(most_outputs, c.g->numOutputs());
  }
  args_.setZero(most_args);
  gv_.setZero(most_args);
  gout_.setZero(most_outputs);
  gweights_.setZero(most_outputs);
  nu_c_.setZero(plant.numStates());
  jy_.setZero(most_args, jacobianCols());
  gjac_.setZero(most_outputs, most_args);
  ghess_.setZero(most_args, most_args);
  weights_ = Eigen::Vector2d(0.5, 0.5);  // unused: runningCost() is Simpson's rule
  c_.setZero(nx_);
  um_.setZero(nu_);
  cdot_.setZero(nx_);
  cost_grad_.setZero(nx_ + nu_);
  mid_.resize(plant);
  dc_.setZero(nx_, jacobianCols());
  dcdot_.setZero(nx_, jacobianCols());
  const int m = nx_ + nu_ + np_;
  jm_.setZero(m, jacobianCols());
  hm_.setZero(m, m);
  lhess_.setZero(nx_ + nu_, nx_ + nu_);
  const DerivativePattern::Mask curvature = plant.dynamicsPattern().hessian;
  for (int i = 0; i < m; ++i)
    if (curvature.row(i).any()) curved_.push_back(i);  // ascending: the states come first
  curved_states_ = static_cast<int>(std::count_if(curved_.begin(), curved_.end(), [&](int i) { return i < nx_; }));
  const int curved = static_cast<int>(curved_.size());
  curved_h_.setZero(curved, curved_states_);
  curved_dc_.setZero(curved_states_, jacobianCols());
  chain_.setZero(curved, jacobianCols());
  nu_w_.setZero(nx_);
  mu_.setZero(nx_);
  cross_.setZero(jacobianCols());
}

void HermiteSimpsonDefect::formMidpointArgumentJacobian() {
  const int s = nx_ + nu_;
  jm_.setZero();
  jm_.topRows(nx_) = dc_;
  for (int i = 0; i < nu_; ++i) jm_(nx_ + i, nx_ + i) = jm_(nx_ + i, s + nx_ + i) = 0.5;
  for (int i = 0; i < np_; ++i) jm_(s + i, 2 * s + i) = 1.0;
}

void HermiteSimpsonDefect::addMidpointCurvature(const Eigen::MatrixXd& H, Eigen::Ref<Eigen::MatrixXd> block) {
  // J_m^T H J_m with J_m = d[c; u_mid; p]/d[w p h]: c's rows are dc_, u_mid's average the
  // two knots' inputs and p's select a column, so only dc_ is multiplied out; the other
  // rows are copies of columns and rows. Only the arguments with curvature take part (H's
  // other rows and columns are zero by the plant's pattern): for the bat 11 of 18, with 8
  // of its 12 states, a little over half the dense products' work.
  const int s = nx_ + nu_, cp = 2 * s, curved = static_cast<int>(curved_.size());
  for (int b = 0; b < curved_states_; ++b) {
    curved_dc_.row(b) = dc_.row(curved_[b]);
    for (int a = 0; a < curved; ++a) curved_h_(a, b) = H(curved_[a], curved_[b]);
  }
  chain_.noalias() = curved_h_ * curved_dc_;  // (H J_m) on the curved rows
  for (int k = curved_states_; k < curved; ++k) {
    const int i = curved_[k];
    for (int a = 0; a < curved; ++a) {
      const double hai = H(curved_[a], i);
      if (i < s) {  // an input: u_mid = (u_0 + u_1) / 2
        chain_(a, i) += 0.5 * hai;
        chain_(a, s + i) += 0.5 * hai;
      } else {  // a parameter
        chain_(a, cp + i - s) += hai;
      }
    }
  }
  block.noalias() += curved_dc_.transpose() * chain_.topRows(curved_states_);
  for (int k = curved_states_; k < curved; ++k) {
    const int i = curved_[k];
    if (i < s) {
      block.row(i) += 0.5 * chain_.row(k);
      block.row(s + i) += 0.5 * chain_.row(k);
    } else {
      block.row(cp + i - s) += chain_.row(k);
    }
  }
}

void HermiteSimpsonDefect::addStateCurvature(const Eigen::VectorXd& nu, double h, const NodeDynamics* f,
                                             Eigen::Ref<Eigen::MatrixXd> block,
                                             Eigen::VectorXd* node_weights) {
  const int s = nx_ + nu_, cp = 2 * s, ch = jacobianCols() - 1;
  node_weights[0] += (h / 8.0) * nu;
  node_weights[1] -= (h / 8.0) * nu;
  // d2 c / dh dw = (df0/dw - df1/dw) / 8; c is linear in h, so d2 c / dh2 = 0.
  cross_.setZero();
  cross_.segment(0, s).noalias() = (nu.transpose() * f[0].jacobian.leftCols(s)) / 8.0;
  cross_.segment(s, s).noalias() = -(nu.transpose() * f[1].jacobian.leftCols(s)) / 8.0;
  cross_.segment(cp, np_).noalias() =
      (nu.transpose() * (f[0].jacobian.rightCols(np_) - f[1].jacobian.rightCols(np_))) / 8.0;
  block.row(ch) += cross_;
  block.col(ch) += cross_.transpose();
}

bool HermiteSimpsonDefect::addDefectHessian(const double* w, const double* p, double h,
                                            const NodeDynamics* f, const double* lambda,
                                            Eigen::Ref<Eigen::MatrixXd> block,
                                            Eigen::VectorXd* node_weights) {
  midpoint(w, h, f, true);
  plant_.dynamicsJacobianAndHessian(c_.data(), um_.data(), p, lambda, mid_.f.data(), mid_.jacobian, hm_);
  if (!mid_.jacobian.allFinite() || !hm_.allFinite()) return false;
  const Eigen::Map<const Eigen::VectorXd> lam(lambda, nx_);
  // lambda^T f(m(w)): J_m^T (lambda^T f'') J_m, plus (f_c^T lambda)^T c''.
  addMidpointCurvature(hm_, block);
  nu_w_.noalias() = mid_.jacobian.leftCols(nx_).transpose() * lam;
  addStateCurvature(nu_w_, h, f, block, node_weights);
  // -lambda^T cdot (3.8): +lambda/4 on both knots' f, and -(3/2h) lambda^T (x1 - x0) in h.
  const int s = nx_ + nu_, ch = jacobianCols() - 1;
  node_weights[0] += 0.25 * lam;
  node_weights[1] += 0.25 * lam;
  const Eigen::Map<const Eigen::VectorXd> X0(w, nx_), X1(w + s, nx_);
  block(ch, ch) -= 3.0 * lam.dot(X1 - X0) / (h * h * h);
  block.row(ch).segment(s, nx_) += (1.5 / (h * h)) * lam.transpose();
  block.col(ch).segment(s, nx_) += (1.5 / (h * h)) * lam;
  block.row(ch).head(nx_) -= (1.5 / (h * h)) * lam.transpose();
  block.col(ch).head(nx_) -= (1.5 / (h * h)) * lam;
  if (bound_midpoints_) {  // mu^T c (3.7) for the midpoint rows' multipliers mu
    mu_ = Eigen::Map<const Eigen::VectorXd>(lambda + nx_, nx_);
    addStateCurvature(mu_, h, f, block, node_weights);
  }
  addMidpointConstraintHessian(p, h, f, lambda + rows() - midpoint_rows_, block, node_weights);
  return block.allFinite();
}

void HermiteSimpsonDefect::addRunningCostHessian(const RunningCost& l, const double* w, double h,
                                                 const NodeDynamics* f,
                                                 const Eigen::VectorXd* node_cost_grad, double sigma,
                                                 Eigen::Ref<Eigen::MatrixXd> block,
                                                 Eigen::VectorXd* node_weights,
                                                 double* node_cost_weights) {
  const int s = nx_ + nu_, ch = jacobianCols() - 1;
  // sigma h/6 (l_0 + l_1): the knots' own l Hessians and their h cross terms.
  for (int j = 0; j < 2; ++j) {
    node_cost_weights[j] += sigma * h / 6.0;
    block.row(ch).segment(j * s, s) += (sigma / 6.0) * node_cost_grad[j].transpose();
    block.col(ch).segment(j * s, s) += (sigma / 6.0) * node_cost_grad[j];
  }
  // sigma (4h/6) l(c, u_mid), chained like the defect's midpoint term.
  midpoint(w, h, f, true);
  formMidpointArgumentJacobian();
  l.gradient(c_.data(), um_.data(), cost_grad_);
  l.hessian(c_.data(), um_.data(), lhess_);
  const double k = sigma * 4.0 * h / 6.0;
  const auto jmc = jm_.topRows(s);
  block.noalias() += k * (jmc.transpose() * lhess_ * jmc);
  nu_w_ = k * cost_grad_.head(nx_);
  addStateCurvature(nu_w_, h, f, block, node_weights);
  // d/dh of the factor 4h/6: (4 sigma/6) dl/d[w p h], once in the row and once in the column.
  cross_.noalias() = (sigma * 4.0 / 6.0) * (cost_grad_.transpose() * jmc);
  block.row(ch) += cross_;
  block.col(ch) += cross_.transpose();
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
  if (bound_midpoints_) g.segment(nx_, nx_) = c_;
  if (jacobian) jacobian->resize(rows(), jacobianCols());  // a no-op when sized already, as PhaseCollocation's is
  evaluateMidpointConstraints(p, g, jacobian);
  if (!jacobian) {
    plant_.dynamics(c_.data(), um_.data(), p, mid_.f.data());
    g.head(nx_) = mid_.f - cdot_;  // (3.9)
    return mid_.f.allFinite() && g.allFinite();
  }
  plant_.dynamicsJacobian(c_.data(), um_.data(), p, mid_.f.data(), mid_.jacobian);
  g.head(nx_) = mid_.f - cdot_;  // (3.9)

  // dg/dw = f_x dc/dw + f_u du_mid/dw + f_p dp/dw - dcdot/dw.
  const int s = nx_ + nu_, cp = 2 * s;
  auto J = jacobian->topRows(nx_);
  J.noalias() = mid_.jacobian.leftCols(nx_) * dc_;
  J -= dcdot_;
  const auto fu = mid_.jacobian.middleCols(nx_, nu_);
  J.middleCols(nx_, nu_) += 0.5 * fu;
  J.middleCols(s + nx_, nu_) += 0.5 * fu;
  J.middleCols(cp, np_) += mid_.jacobian.rightCols(np_);
  if (bound_midpoints_) jacobian->middleRows(nx_, nx_) = dc_;
  return mid_.f.allFinite() && mid_.jacobian.allFinite() && g.allFinite();
}

void HermiteSimpsonDefect::midpointArguments(int k, const double* p, bool with_jacobian) {
  const MidpointConstraint& m = midpoint_constraints_[k];
  const int kx = m.g->numStates(), ku = m.g->numInputs(), kp = m.g->numParams(), na = m.g->numArguments();
  const int s = nx_ + nu_, cp = 2 * s;
  args_.head(kx) = c_.head(kx);
  args_.segment(kx, ku) = um_;
  for (int j = 0; j < kp; ++j) args_(kx + ku + j) = m.alpha_offset >= 0 ? c_(m.alpha_offset + j) : p[j];
  args_(na - 1) = 0.0;  // t: not read (PhaseCollocation checks)
  if (!with_jacobian) return;
  // c is (3.7); u_mid = (u0 + u1)/2; p is a column of its own, or alpha's rows of c.
  auto jy = jy_.topRows(na);
  jy.setZero();
  jy.topRows(kx) = dc_.topRows(kx);
  for (int i = 0; i < ku; ++i) jy(kx + i, nx_ + i) = jy(kx + i, s + nx_ + i) = 0.5;
  for (int j = 0; j < kp; ++j) {
    if (m.alpha_offset >= 0) jy.row(kx + ku + j) = dc_.row(m.alpha_offset + j);
    else jy(kx + ku + j, cp + j) = 1.0;
  }
}

void HermiteSimpsonDefect::evaluateMidpointConstraints(const double* p, Eigen::Ref<Eigen::VectorXd> g,
                                                       Eigen::MatrixXd* jacobian) {
  int row = rows() - midpoint_rows_;
  for (int k = 0; k < static_cast<int>(midpoint_constraints_.size()); ++k) {
    const TermFunction& fn = *midpoint_constraints_[k].g;
    const int m = fn.numOutputs(), na = fn.numArguments();
    midpointArguments(k, p, jacobian != nullptr);
    if (!jacobian) {
      fn.evaluate(args_.data(), g.data() + row);
    } else {
      fn.jacobian(args_.data(), g.data() + row, gjac_.topLeftCorner(m, na));
      jacobian->middleRows(row, m).noalias() = gjac_.topLeftCorner(m, na) * jy_.topRows(na);
    }
    row += m;
  }
}

void HermiteSimpsonDefect::addMidpointConstraintHessian(const double* p, double h, const NodeDynamics* f,
                                                        const double* mu, Eigen::Ref<Eigen::MatrixXd> block,
                                                        Eigen::VectorXd* node_weights) {
  // mu^T g(y(w)), y = [c; u_mid; p]: J_y^T (mu^T g'') J_y, plus (g_y^T mu) through c's own
  // curvature (u_mid and p are linear in [w p h]).
  for (int k = 0; k < static_cast<int>(midpoint_constraints_.size()); mu += midpoint_constraints_[k].g->numOutputs(), ++k) {
    const MidpointConstraint& mc = midpoint_constraints_[k];
    const TermFunction& fn = *mc.g;
    const int m = fn.numOutputs(), na = fn.numArguments(), kx = fn.numStates(), ku = fn.numInputs();
    gweights_.head(m) = Eigen::Map<const Eigen::VectorXd>(mu, m);
    if (gweights_.head(m).isZero(0.0)) continue;
    midpointArguments(k, p, true);
    fn.hessian(args_.data(), gweights_.data(), ghess_.topLeftCorner(na, na));
    fn.jacobian(args_.data(), gout_.data(), gjac_.topLeftCorner(m, na));
    const auto jy = jy_.topRows(na);
    block.noalias() += jy.transpose() * ghess_.topLeftCorner(na, na) * jy;
    gv_.head(na).noalias() = gjac_.topLeftCorner(m, na).transpose() * gweights_.head(m);
    nu_c_.setZero();
    nu_c_.head(kx) = gv_.head(kx);
    if (mc.alpha_offset >= 0) nu_c_.segment(mc.alpha_offset, fn.numParams()) += gv_.segment(kx + ku, fn.numParams());
    addStateCurvature(nu_c_, h, f, block, node_weights);
  }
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
