// coopt/interval_defect.h: how one interval's dynamics become defect constraints, the part
// of a transcription that PhaseCollocation delegates to (coopt/collocation_options.h
// lists them: trapezoid, hermite-simpson, lgl3, lgl4, lgl5).
//
// An interval [t_i, t_i + h] carries s nodes at t_i + tau_j h, 0 = tau_0 < ... < tau_{s-1} = 1.
// The first and last are the knots it shares with its neighbours; the others are its own
// decision variables. Node values arrive as one contiguous block w = [x_0 u_0 | ... |
// x_{s-1} u_{s-1}], the plant already evaluated at each node (each node once, shared by
// the intervals that touch it). Interval Jacobians have the columns [w | p | h] and are the
// chain rule through those node Jacobians: nothing here differentiates physics by hand.
// Second derivatives come the same way: each interval adds what its formulas contribute
// and names the weight each node's f Hessian takes, and PhaseCollocation evaluates every
// node's weighted Hessian (Plant::dynamicsHessian) once for all the terms that touch it.
//
// Pitfalls:
//  1. An IntervalDefect owns workspace: one per PhaseCollocation, not shared across threads.
//  2. interpolate() is the transcription's own polynomial; it satisfies the dynamics only
//     at the collocation points, and only where the defects vanish.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "coopt/collocation_options.h"
#include "coopt/cost.h"
#include "coopt/plant.h"
#include "coopt/term_function.h"

namespace coopt {

/// f(x, u, p) and its Jacobian [f_x f_u f_p] at one node.
struct NodeDynamics {
  Eigen::VectorXd f;
  Eigen::MatrixXd jacobian;
  void resize(const Plant& plant);
};

/// A path constraint also enforced at each interval's midpoint (PathConstraint::at_midpoints):
/// g reads the first numStates() entries of the transcription's midpoint state, its midpoint
/// input, and p: the parameters, or in the augmented formulation the midpoint state's
/// entries from alpha_offset on. It never reads t (PhaseCollocation checks).
struct MidpointConstraint {
  const TermFunction* g = nullptr;
  int alpha_offset = -1;
};

class IntervalDefect {
 public:
  /// tau: the node positions in [0, 1], first 0 and last 1; rows: defect rows per interval.
  IntervalDefect(const Plant& plant, Eigen::VectorXd tau, int rows);
  virtual ~IntervalDefect() = default;

  const Eigen::VectorXd& nodes() const { return tau_; }
  int numNodes() const { return static_cast<int>(tau_.size()); }
  int rows() const { return rows_; }
  /// The last boundRows() of rows() are no defects but values the state bounds apply to
  /// (HermiteSimpsonDefect's midpoint states); the dynamics rows come first.
  virtual int boundRows() const { return 0; }
  /// The last midpointConstraintRows() of the boundRows() are MidpointConstraint outputs, in
  /// order; the bounded states come before them.
  virtual int midpointConstraintRows() const { return 0; }
  /// Columns of an interval Jacobian: [x_0 u_0 ... x_{s-1} u_{s-1} | p | h].
  int jacobianCols() const { return numNodes() * (nx_ + nu_) + np_ + 1; }

  /// g (size rows()). With jacobian non-null, also dg/d[w p h] (rows() x jacobianCols()).
  /// Returns false if any dynamics it evaluates are not finite.
  virtual bool evaluate(const double* w, const double* p, double h, const NodeDynamics* f,
                        Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* jacobian) = 0;

  /// The transcription's state polynomial, its time derivative and the input at tau in [0, 1].
  virtual void interpolate(const double* w, double h, const NodeDynamics* f, double tau,
                           Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xdot,
                           Eigen::Ref<Eigen::VectorXd> u) const = 0;

  /// The integral of l over the interval by the transcription's own quadrature
  /// (CostQuadrature::kCollocation). node_cost[j] and node_cost_grad[j] (= [l_x l_u]) are l
  /// at node j. With gradient non-null, also d/d[w p h] (size jacobianCols()). This default
  /// uses quadratureWeights() on the nodes.
  virtual double runningCost(const RunningCost& l, const double* w, double h, const NodeDynamics* f,
                             const double* node_cost, const Eigen::VectorXd* node_cost_grad,
                             Eigen::RowVectorXd* gradient);

  /// Second derivatives of lambda^T g (lambda: rows() weights) with respect to [w p h],
  /// except those through f's own second derivatives at the nodes, added to `block`
  /// (jacobianCols() square, symmetric). The weights of those node terms, sum_i omega_i
  /// d^2 f_i at node j, are added to node_weights[j] (nx each). f must carry Jacobians.
  /// Returns false if any dynamics it evaluates are not finite.
  virtual bool addDefectHessian(const double* w, const double* p, double h, const NodeDynamics* f,
                                const double* lambda, Eigen::Ref<Eigen::MatrixXd> block,
                                Eigen::VectorXd* node_weights) = 0;

  /// The same for sigma * runningCost(): also the weight of l's Hessian at node j is added
  /// to node_cost_weights[j]. This default is that of the node quadrature.
  virtual void addRunningCostHessian(const RunningCost& l, const double* w, double h,
                                     const NodeDynamics* f, const Eigen::VectorXd* node_cost_grad,
                                     double sigma, Eigen::Ref<Eigen::MatrixXd> block,
                                     Eigen::VectorXd* node_weights, double* node_cost_weights);

  /// Weights b_j of the node quadrature on [0, 1] (they sum to 1).
  const Eigen::VectorXd& quadratureWeights() const { return weights_; }

 protected:
  int nx_, nu_, np_;
  Eigen::VectorXd tau_, weights_;

 private:
  int rows_;
};

/// The defect of the given transcription for this plant.
/// bound_midpoints: CollocationOptions::bound_midpoints (Hermite-Simpson only).
/// midpoint_constraints: path constraints at the midpoints (Hermite-Simpson only; the others ignore them).
std::unique_ptr<IntervalDefect> makeIntervalDefect(Transcription transcription, const Plant& plant,
                                                   bool bound_midpoints = false,
                                                   std::vector<MidpointConstraint> midpoint_constraints = {});

}  // namespace coopt
