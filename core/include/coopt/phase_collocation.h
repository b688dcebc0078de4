// coopt/phase_collocation.h: one phase's direct collocation with the design parameters as
// decision variables (thesis ch. 3), for any plant plus parameter vector. A solve transcribes
// a co-design program (coopt/design_collocation.h), which stacks one of these per phase or
// task; a single problem's program is exactly this NLP. Use it alone to look inside a phase
// (its trajectory, its rows' labels, its mesh's multiplier places).
//
//   coopt::PhaseCollocation nlp(problem, options);
//   coopt::IpoptSolver solver(ipopt_options);
//   coopt::SolverResult r = solver.solve(nlp);
//   coopt::Trajectory best = nlp.trajectory(r.z);
//
// Decision variables z = [x_0 u_0 | x_1 u_1 | ... | x_M u_M | p | h]: one [x u] per node in
// time order, h one step (equal steps, t_f = N h) or N steps (free). On a given mesh
// (CollocationOptions::mesh, knots at fractions tau_k of t_f) equal steps become h_i = c_i h
// with c_i = N (tau_{i+1} - tau_i), still one variable h: each interval's derivatives in h
// carry the factor c_i (c_i^2 on the Hessian's diagonal). With s nodes per
// interval (coopt/interval_defect.h; s = 2 for trapezoid and hermite-simpson) there are
// M + 1 = N (s - 1) + 1 nodes, and knot k is node k (s - 1). In the augmented formulation
// the plant is AugmentedPlant, x carries alpha and the p block is empty. Constraints: each
// interval's defects (for hermite-simpson eq. 3.9), the boundary rows A_0 x_0 = b_0 and
// A_N x_N = b_N, and with free steps one row t_min <= sum h_i <= t_max.
//
// Pitfalls:
//  1. Each evaluation at a new z first evaluates every node once (values, or values and
//     Jet Jacobians); the objective, defects and Jacobian at that z all reuse it.
//  2. Evaluation is not thread-safe: the object owns its workspace. It may use threads of
//     its own (setThreads()): the nodes' and intervals' Jacobians and Hessians are split
//     among them, each written by one thread and summed in a fixed order, so the values
//     are bit-identical for any number of threads.
//  3. An explicit CollocationOptions is taken as given (only knots = 0 falls back to the
//     problem's); to solve as the problem intends, use the one-argument constructor or
//     start from problem.defaults.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "coopt/collocation_options.h"
#include "coopt/interval_defect.h"
#include "coopt/multiplier_places.h"
#include "coopt/nlp.h"
#include "coopt/trajectory_problem.h"
#include "coopt/worker_pool.h"

namespace coopt {
namespace detail {
class TermRows;
}

class PhaseCollocation final : public Nlp {
 public:
  /// Validates the problem and the options; throws std::invalid_argument naming what is wrong.
  PhaseCollocation(const TrajectoryProblem& problem, const CollocationOptions& options);
  /// With the problem's own defaults (knots, formulation, steps, quadrature).
  explicit PhaseCollocation(const TrajectoryProblem& problem)
      : PhaseCollocation(problem, problem.defaults) {}
  /// Without the Hessian's pattern, most of the construction: for the constraints and their
  /// Jacobian alone (the model constants' sensitivities, coopt/design_sensitivity.h).
  /// hasHessian() is false and hessianValues() fails.
  struct WithoutHessian {};
  PhaseCollocation(const TrajectoryProblem& problem, const CollocationOptions& options, WithoutHessian);
  ~PhaseCollocation() override;
  PhaseCollocation(const PhaseCollocation&) = delete;
  PhaseCollocation& operator=(const PhaseCollocation&) = delete;

  int numKnots() const { return knots_; }
  int numIntervals() const { return knots_ - 1; }
  /// Nodes: the knots plus each interval's interior collocation nodes.
  int numNodes() const { return nodes_; }
  const CollocationOptions& options() const { return options_; }
  /// The plant the defects use: the problem's, or its AugmentedPlant.
  const Plant& transcribedPlant() const { return *plant_; }

  int numVariables() const override { return num_vars_; }
  int numConstraints() const override { return num_cons_; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  Eigen::VectorXd initialPoint() const override;
  const std::vector<int>& jacobianRows() const override { return jac_rows_; }
  const std::vector<int>& jacobianCols() const override { return jac_cols_; }

  bool objective(const double* z, double& value) override;
  bool objectiveGradient(const double* z, double* gradient) override;
  bool constraints(const double* z, double* values) override;
  bool jacobianValues(const double* z, double* values) override;

  /// The exact Hessian of the Lagrangian: per interval, the lower triangle over its nodes,
  /// p and its step, without the entries that are structurally zero (derived at construction
  /// from the plant's and costs' traced patterns, phase_collocation_patterns.cpp); the plant's weighted Hessian is evaluated once per node,
  /// with the weights of every term that touches it.
  bool hasHessian() const override { return with_hessian_; }
  const std::vector<int>& hessianRows() const override { return hess_rows_; }
  const std::vector<int>& hessianCols() const override { return hess_cols_; }
  bool hessianValues(const double* z, double sigma, const double* lambda, double* values) override;

  /// Scale factors from the bounds and the initial point, physics-free: each state, input,
  /// parameter and step by 1 / its typicalMagnitude() (coopt/typical_magnitude.h), each
  /// defect row like its state per typical step, each boundary row by 1 / |A| times the
  /// typical magnitudes, the objective by 1 (core/src/phase_collocation_scaling.cpp).
  bool scaleFactors(double& objective, Eigen::Ref<Eigen::VectorXd> variables,
                    Eigen::Ref<Eigen::VectorXd> constraints) const override;

  /// Each variable's typical magnitude, the reciprocal of scaleFactors()' variables: the
  /// unit the solver's tolerances and bound relaxation are relative to (coopt/bound_check.h).
  Eigen::VectorXd typicalMagnitudes() const;

  /// z packed from a trajectory with a row per node (times are read only at the knots: t_f
  /// and, with free steps, the step lengths).
  Eigen::VectorXd pack(const Trajectory& trajectory) const;
  /// z from a trajectory sampled anywhere (the problem's guess on its knots, or another
  /// mesh's solution): each node takes the linear interpolant at its time, scaled to the
  /// same duration. The warm start of a mesh refinement.
  Eigen::VectorXd packResampled(const Trajectory& trajectory) const;
  /// Start the solver from this trajectory (resampled onto this mesh, see packResampled)
  /// instead of the problem's guess: a warm start from another mesh or an earlier solve.
  void setInitialGuess(const Trajectory& trajectory) { warm_start_ = packResampled(trajectory); }
  /// The trajectory in the problem's own terms, a row per node; alpha is the node average
  /// in the augmented formulation (as in thesis section 4.3).
  Trajectory trajectory(const double* z) const;
  /// Largest absolute defect (the dynamics rows of constraints()) at z.
  double maxDefect(const double* z);

  /// What constraint row `row` is, in the problem's terms: "defect of qd_fl, interval 12
  /// (t = 0.039 to 0.043 s), node 1 of 2", "final condition q_y = -3.14159", "duration".
  std::string constraintLabel(int row, const double* z) const;
  /// What variable `index` is: "u_fl at node 40 (t = 0.133 s)", "alpha_m", "step 3".
  std::string variableLabel(int index, const double* z) const;
  /// The first non-finite quantity at z in time order: a non-finite entry of z itself or
  /// of a node's dynamics, e.g. "f(qd_y) at node 3 (t = 0.012 s)"; empty if all are finite.
  std::string firstNonFinite(const double* z) const;
  /// Largest spread (max - min over knots) of each alpha copy; zeros when shared.
  Eigen::VectorXd paramSpread(const double* z) const;

  /// The entry of z holding state `state` at knot `knot` (0 .. numKnots() - 1).
  int knotStateColumn(int knot, int state) const { return knotOffset(knot) + state; }
  /// The entry of z holding input `input` at knot `knot`.
  int knotInputColumn(int knot, int input) const { return knotOffset(knot) + nx_ + input; }
  /// t_f as sum of coefficient * z[column] over these (column, coefficient) pairs: the step
  /// times the mesh's total, or the sum of the free steps.
  std::vector<std::pair<int, double>> durationTerms() const { return finalTime(); }
  /// The entries of z holding design parameter j: one in the shared formulation, one per
  /// node in the augmented (where alpha is part of every node's state).
  std::vector<int> parameterColumns(int j) const;
  /// The rows of constraints(): each interval's defects come first, numDefectBlocks() blocks
  /// of transcribedPlant().numStates() rows each; the boundary and duration rows follow.
  int numDefectRows() const { return defect_rows_; }
  /// Whether row r < numDefectRows() is a defect, rather than a bounded midpoint state
  /// (CollocationOptions::bound_midpoints), which follows an interval's defects.
  bool isDefectRow(int r) const { return r % defect_->rows() < defect_->rows() - defect_->boundRows(); }
  int numDefectBlocks() const { return (defect_->rows() - defect_->midpointConstraintRows()) / nx_; }
  /// Row k of interval i's path constraints at the midpoint (PathConstraint::at_midpoints), and
  /// which constraint and output row k of each interval is.
  int midpointConstraintRow(int interval, int k) const {
    return (interval + 1) * defect_->rows() - defect_->midpointConstraintRows() + k;
  }
  int numMidpointConstraintRows() const { return defect_->midpointConstraintRows(); }
  std::pair<const PathConstraint*, int> midpointConstraint(int k) const;
  int defectRow(int interval, int block, int state) const {
    return interval * defect_->rows() + block * nx_ + state;
  }

  /// The rows of the problem language's constraints (coopt/problem_terms.h) follow every
  /// other row: path constraints node by node, then boundary, then design constraints.
  int firstTermRow() const { return term_row0_; }
  /// What a term row is: its constraint's kind ("path", "boundary", "integral", "design"),
  /// name, output, and node (-1 unless a path constraint).
  struct TermRow {
    const char* kind;
    const NamedConstraint* constraint;
    int output, node;
  };
  TermRow termRow(int row) const;
  /// Where each variable and row sits on the mesh: what carries this NLP's multipliers to
  /// another mesh of the same problem and transcription (coopt/multiplier_places.h).
  MultiplierPlaces multiplierPlaces() const;
  /// The value of each Mayer term (coopt/problem_terms.h), unweighted, at z.
  Eigen::VectorXd mayerValues(const double* z) const;

  /// Evaluate the Jacobian and Hessian with this many threads, the caller's included
  /// (0 = the hardware's; 1, the default, = the caller's only). Same values for any count.
  void setThreads(int threads);
  int threads() const { return pool_->size(); }

  /// Number of node dynamics evaluations with a Jacobian since construction (for tests and
  /// benchmarks).
  long nodeJacobianEvaluations() const { return node_jacobian_evals_; }

 private:
  int stride() const { return nx_ + nu_; }
  int nodeOffset(int n) const { return n * stride(); }
  int firstNode(int interval) const { return interval * (s_ - 1); }
  int knotOffset(int k) const { return nodeOffset(firstNode(k)); }
  int paramOffset() const { return nodes_ * stride(); }
  int stepOffset() const { return paramOffset() + np_; }
  double step(const double* z, int interval) const;
  // dh_i/d(its step variable): the mesh's c_i with equal steps, 1 with free ones.
  double stepFactor(int interval) const;
  int stepColumn(int interval) const { return stepOffset() + (num_steps_ > 1 ? interval : 0); }
  const double* params(const double* z) const { return z + paramOffset(); }
  bool updateNodes(const double* z, bool with_jacobian);
  double intervalCost(const double* z, int interval, Eigen::RowVectorXd* gradient);
  void buildJacobianPattern();
  // The problem language's rows and costs (phase_collocation_terms.cpp).
  void addTerms();
  std::vector<std::pair<int, double>> nodeTime(int n) const;
  std::vector<std::pair<int, double>> finalTime() const;
  int paramColumn(int n, int j) const;
  // Everything but the Jacobian and Hessian patterns: the public constructor derives them,
  // the stand-in derivePatterns() evaluates takes them dense.
  struct PatternsLater {};
  PhaseCollocation(const TrajectoryProblem& problem, const CollocationOptions& options, PatternsLater);
  // The pattern of each interval's lower triangle, keeping the entries `keep` marks
  // non-zero (all of them when keep is empty); see phase_collocation_patterns.cpp.
  void buildHessianPattern(const std::vector<Eigen::MatrixXd>& keep);
  // Both patterns without the structural zeros, from the plant's and costs' patterns
  // (Plant::dynamicsPattern, RunningCost::pattern, FinalCost::pattern); dense if that fails.
  void derivePatterns();  // the Hessian's too unless built WithoutHessian
  // The stand-ins' analysis derivePatterns() uses, done once per structure in a process.
  struct StandInPatterns;
  std::shared_ptr<const StandInPatterns> analyseStandIn() const;
  // The trapezoid cost quadrature's second derivatives (CostQuadrature::kTrapezoid).
  void addTrapezoidCostHessian(int interval, double sigma, double h, Eigen::Ref<Eigen::MatrixXd> block,
                               double* cost_weights);
  // What one thread evaluates with: its own defect (which owns workspace) and scratch.
  struct Worker {
    std::unique_ptr<IntervalDefect> defect;
    Eigen::MatrixXd interval_jacobian, node_hessian, cost_hessian;
    Eigen::VectorXd interval_defect;
  };
  Worker makeWorker() const;
  // Interval i's own Hessian terms into its block; its nodes' weights into its own slots.
  bool addIntervalHessian(const double* z, int i, double sigma, const double* lambda, Worker& worker);
  // Adds node n's f and l Hessians, with the weights gathered, to its interval's block.
  void addNodeHessian(const double* z, int n, Worker& worker);
  // The weights of node n's f and l Hessians: its intervals' slots, summed in time order.
  void gatherNodeWeights(int n);

  TrajectoryProblem problem_;  // in transcribed (possibly augmented) terms
  TrajectoryProblem original_;
  CollocationOptions options_;
  std::shared_ptr<const Plant> plant_;
  std::unique_ptr<IntervalDefect> defect_;
  int knots_, s_, nodes_, nx_, nu_, np_, base_nx_, num_steps_, num_vars_, num_cons_;
  int defect_rows_, initial_rows_, final_rows_;
  bool with_hessian_ = true;  // false: built WithoutHessian
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<std::pair<int, int>> interval_jacobian_entries_;  // (row, col), row by row
  std::vector<int> hess_rows_, hess_cols_;
  std::vector<std::vector<int>> hess_index_;  // per interval: its lower triangle's entries, or -1
  // The same map read the other way, for a scatter every thread can share: entry e of the
  // Hessian's values sums hess_sources_[hess_source_start_[e] .. [e + 1]), each an
  // (interval, place in its block's column-major data), in interval order (the order of a
  // single thread's sum, so the bits do not depend on the threads).
  std::vector<int> hess_source_start_;
  std::vector<std::pair<int, int>> hess_sources_;

  // Workspace, reused across evaluations.
  std::vector<NodeDynamics> node_;
  std::vector<double> node_cost_;
  std::vector<Eigen::VectorXd> node_cost_grad_;
  Eigen::MatrixXd interval_jacobian_;
  Eigen::VectorXd interval_defect_, final_grad_;
  Eigen::RowVectorXd interval_cost_row_;  // d(interval cost)/d[w p h]
  std::vector<Eigen::MatrixXd> hess_block_;     // per interval, over [w p h]
  std::vector<Eigen::VectorXd> node_weight_;    // weights of each node's f Hessian
  std::vector<double> node_cost_weight_;        // weight of each node's l Hessian
  // The same, as each interval adds them: slot i s + j for interval i's node j.
  std::vector<Eigen::VectorXd> slot_weight_;
  std::vector<double> slot_cost_weight_;
  Eigen::MatrixXd final_hessian_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<Worker> workers_;  // one per thread of pool_
  std::vector<char> chunk_ok_;   // per thread of pool_: its chunk evaluated (no allocation per call)
  bool allChunksOk() const;
  // The running cost's pattern: no curvature (no Hessian terms), or constant (l's gradient
  // zero too: the objective's gradient is d/dh only, the bat's t_f).
  bool cost_curved_ = true, cost_constant_ = false;
  Eigen::VectorXd cost_gradient_;  // a constant l's objective gradient, once known
  Eigen::VectorXd warm_start_;  // empty: start from the problem's guess
  std::vector<double> step_scale_;  // c_i = N (tau_{i+1} - tau_i): h_i = c_i h with equal steps
  std::vector<double> cached_z_;
  bool cached_values_ = false, cached_jacobians_ = false, nodes_finite_ = false;
  long node_jacobian_evals_ = 0;
  std::unique_ptr<detail::TermRows> terms_;
  std::vector<TermRow> term_rows_;  // one per term row
  int term_row0_ = 0;
};

}  // namespace coopt
