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
// With bound_midpoints, c itself follows the defects as nx more rows (boundRows()), which
// PhaseCollocation bounds like the states; then each MidpointConstraint's g(c, u_mid, p),
// a row per output, chained through dc/d[w p h] like the defect's midpoint term.
#pragma once

#include <vector>

#include "coopt/interval_defect.h"

namespace coopt {

class HermiteSimpsonDefect final : public IntervalDefect {
 public:
  explicit HermiteSimpsonDefect(const Plant& plant, bool bound_midpoints = false,
                                std::vector<MidpointConstraint> midpoint_constraints = {});
  int boundRows() const override { return rows() - nx_; }
  int midpointConstraintRows() const override { return midpoint_rows_; }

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

  /// lambda^T (3.9): the midpoint's f Hessian chained through d[c; u_mid; p]/d[w p h], the
  /// curvature of c (3.7) through the knots' f, and that of cdot (3.8) in h.
  bool addDefectHessian(const double* w, const double* p, double h, const NodeDynamics* f,
                        const double* lambda, Eigen::Ref<Eigen::MatrixXd> block,
                        Eigen::VectorXd* node_weights) override;
  /// sigma times Simpson's rule: l's Hessian at (c, u_mid) chained like the defect's.
  void addRunningCostHessian(const RunningCost& l, const double* w, double h, const NodeDynamics* f,
                             const Eigen::VectorXd* node_cost_grad, double sigma,
                             Eigen::Ref<Eigen::MatrixXd> block, Eigen::VectorXd* node_weights,
                             double* node_cost_weights) override;

  /// The midpoint state c and input (3.7) without calling the plant; with_jacobian also
  /// forms dc/d[x0 u0 x1 u1 p h]. evaluate() calls this first.
  void midpoint(const double* w, double h, const NodeDynamics* f, bool with_jacobian);
  const Eigen::VectorXd& midpointState() const { return c_; }
  const Eigen::VectorXd& midpointInput() const { return um_; }
  const Eigen::MatrixXd& midpointStateJacobian() const { return dc_; }

 private:
  // dm/d[w p h] for the midpoint's arguments m = [c; u_mid; p], from dc_.
  void formMidpointArgumentJacobian();
  // block += J_m^T H J_m, J_m = d[c; u_mid; p]/d[w p h], H over [c | u_mid | p]; midpoint() first.
  void addMidpointCurvature(const Eigen::MatrixXd& H, Eigen::Ref<Eigen::MatrixXd> block);
  // nu^T c's second derivatives beyond the knots' f Hessians: (h/8) nu on knot 0's f,
  // -(h/8) nu on knot 1's, and the h cross terms (f0' - f1')/8 of (3.7).
  void addStateCurvature(const Eigen::VectorXd& nu, double h, const NodeDynamics* f,
                         Eigen::Ref<Eigen::MatrixXd> block, Eigen::VectorXd* node_weights);
  // Constraint k's arguments [c | u_mid | p | t = 0] into args_, and (with_jacobian) their
  // Jacobian d args / d[w p h] into jy_; midpoint() first.
  void midpointArguments(int k, const double* p, bool with_jacobian);
  // The midpoint constraints' rows of evaluate() and of addDefectHessian().
  void evaluateMidpointConstraints(const double* p, Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* jacobian);
  void addMidpointConstraintHessian(const double* p, double h, const NodeDynamics* f, const double* mu,
                                    Eigen::Ref<Eigen::MatrixXd> block, Eigen::VectorXd* node_weights);

  const Plant& plant_;
  bool bound_midpoints_;
  std::vector<MidpointConstraint> midpoint_constraints_;
  int midpoint_rows_ = 0;
  Eigen::VectorXd args_, gout_, gweights_, gv_, nu_c_;
  Eigen::MatrixXd jy_, gjac_, ghess_;
  Eigen::VectorXd c_, um_, cdot_, cost_grad_, mu_;
  NodeDynamics mid_;
  Eigen::MatrixXd dc_, dcdot_;
  Eigen::MatrixXd jm_, hm_, lhess_, chain_;  // second-derivative workspace (chain_: H J_m)
  // The plant's arguments with curvature (a row of its Hessian pattern not all zero), states
  // first, and how many are states; addMidpointCurvature multiplies out only these.
  std::vector<int> curved_;
  int curved_states_ = 0;
  Eigen::MatrixXd curved_h_, curved_dc_;  // H(curved, curved states), dc_(curved states, :)
  Eigen::VectorXd nu_w_;
  Eigen::RowVectorXd cross_;
};

}  // namespace coopt
