// coopt/hermite_simpson.h: the Hermite-Simpson defect of one interval (thesis eqs. 3.4-3.9),
// in compressed form: only the two knots are decision variables.
//
// On [t_{i-1}, t_i] the state is the cubic that matches x and f at both knots, the input is
// first-order hold, and the defect is the cubic's slope mismatch at the midpoint:
//   c    = (x0 + x1)/2 + h/8 (f0 - f1)                          (3.7)
//   cdot = 3/(2h) (x1 - x0) - (f0 + f1)/4                        (3.8)
//   g    = f(c, (u0 + u1)/2, p) - cdot                           (3.9)
// The knot values f0, f1 and their Jet Jacobians come in precomputed; only the midpoint
// calls the plant. The running cost's own quadrature is Simpson's rule with l at (c, u_mid).
#pragma once

#include "coopt/interval_defect.h"

namespace coopt {

class HermiteSimpsonDefect final : public IntervalDefect {
 public:
  explicit HermiteSimpsonDefect(const Plant& plant);

  /// w = [x0 u0 x1 u1]; Jacobian columns [x0 u0 x1 u1 | p | h].
  bool evaluate(const double* w, const double* p, double h, const NodeDynamics* f,
                Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* jacobian) override;
  /// The Hermite cubic of eqs. 3.5-3.6 and the first-order hold.
  void interpolate(const double* w, double h, const NodeDynamics* f, double tau,
                   Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xdot,
                   Eigen::Ref<Eigen::VectorXd> u) const override;
  /// (l_0 + 4 l(c, u_mid) + l_1) h / 6.
  double runningCost(const RunningCost& l, const double* w, double h, const NodeDynamics* f,
                     const double* node_cost, const Eigen::VectorXd* node_cost_grad,
                     Eigen::RowVectorXd* gradient) override;

  /// The midpoint state c and input (3.7) without calling the plant; with_jacobian also
  /// forms dc/d[x0 u0 x1 u1 p h]. evaluate() calls this first.
  void midpoint(const double* w, double h, const NodeDynamics* f, bool with_jacobian);
  const Eigen::VectorXd& midpointState() const { return c_; }
  const Eigen::VectorXd& midpointInput() const { return um_; }
  const Eigen::MatrixXd& midpointStateJacobian() const { return dc_; }

 private:
  const Plant& plant_;
  Eigen::VectorXd c_, um_, cdot_, cost_grad_;
  NodeDynamics mid_;
  Eigen::MatrixXd dc_, dcdot_;
};

}  // namespace coopt
