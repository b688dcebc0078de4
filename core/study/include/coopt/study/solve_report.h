// coopt/study/solve_report.h: what one solve returns, and the summary of it that studies
// keep. Each part is defined once and composed: the problem's identity (names, units,
// bounds, how to display them), the solver's statistics (coopt/solver_stats.h), the
// trajectory, the verification and the sensitivities.
//
//   coopt::study::SolveReport r = coopt::study::solve(problem, options);
//   if (r.solver.converged() && r.verified) use(r.trajectory);
//   coopt::study::RunSummary s = coopt::study::summarize(r);  // what a table row needs
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopt/bound_check.h"
#include "coopt/collocation_options.h"
#include "coopt/constraint_violations.h"
#include "coopt/derivative_check.h"
#include "coopt/design_sensitivity.h"
#include "coopt/drawing.h"
#include "coopt/open_loop_verification.h"
#include "coopt/residual_error.h"
#include "coopt/solver_stats.h"
#include "coopt/study/constraint_junctions.h"
#include "coopt/study/input_switches.h"
#include "coopt/study/multipliers.h"
#include "coopt/trajectory.h"
#include "coopt/trajectory_problem.h"

namespace coopt::study {

/// A named cost (Mayer) term of the objective (coopt/problem_terms.h): weight * phi.
struct CostTermIdentity {
  std::string name;
  double weight = 0.0;  ///< as solved; settable as cost.NAME_weight
  std::string description;
};

/// What a problem is called and how its numbers read, taken once from the TrajectoryProblem.
struct ProblemIdentity {
  std::string name;
  std::vector<std::string> state_names, input_names, param_names;
  std::vector<std::string> state_units, input_units, param_units;  ///< SI; empty if not given
  Box state_bounds, input_bounds, param_bounds;
  std::string param_unit;            ///< display unit of the parameters, e.g. "g"
  double param_display_scale = 1.0;  ///< SI value times this is shown in param_unit
  std::string objective_name = "J";  ///< e.g. "t_f"
  std::string objective_unit;        ///< SI, e.g. "s"
  std::string objective_display_unit;  ///< e.g. "ms"
  double objective_display_scale = 1.0;
  std::string headline_state, headline_unit;  ///< the state the verification reports, e.g. "q_y", "rad"
  double headline_tolerance = 0.0;
  double bound_tolerance = 0.0;  ///< TrajectoryProblem::bound_tolerance
  ReferenceObjective reference;  ///< the optimum known from elsewhere, if any
  std::vector<CostTermIdentity> cost_terms;  ///< TrajectoryProblem::mayer_terms, in order
};

/// The identity of `problem` (which must be valid: coopt::validate).
ProblemIdentity identityOf(const TrajectoryProblem& problem);

/// The robot's bodies at one instant (coopt/drawing.h).
struct DrawingFrame {
  double t = 0.0;
  std::vector<Body> bodies;
};

/// One solve of a mesh refinement (coopt/study/mesh_refinement.h).
struct RefinementPass {
  int intervals = 0;
  double tolerance = 0.0;         ///< what the refinement asks of every interval's estimate
  double worst = 0.0, sum = 0.0;  ///< the residual error estimate's largest and summed interval
  double headline_error = 0.0;    ///< the re-simulated headline state's deviation
  double objective = 0.0;         ///< SI
  int iterations = 0;             ///< of the solve kept (the restart's, if restarted)
  double wall_time = 0.0;         ///< seconds in the solver, a restart included
  SolverStatus status = SolverStatus::kNotSolved;
  bool warm_started = false;  ///< started from the pass before (all but the first)
  bool restarted = false;     ///< the warm start failed or left the branch: solved again from the guess
  std::vector<InputSwitch> switches;  ///< bang-bang switches found in this pass's solution
  std::vector<ConstraintJunction> junctions;  ///< junctions of constrained arcs found in it
};

/// How a solve started (SolveOptions::warm_start, coopt/study/solve.h).
struct StartRecord {
  bool warm = false;          ///< from the given warm start (else the problem's guess)
  bool near_optimum = false;  ///< as a nearby optimum: Ipopt's barrier started small
  /// The nearby optimum's multipliers started Ipopt's duals too (the failed attempt's, if
  /// fell_back: the solve again from the guess has none).
  bool with_multipliers = false;
  /// with_multipliers, carried from another mesh of the same transcription
  /// (coopt/multiplier_places.h).
  bool multipliers_mapped = false;
  /// with_multipliers, at a point that violates this problem's constraints (a nearby
  /// problem's optimum, not this one's): Ipopt began it with larger pushes off the bounds
  /// and its adaptive barrier (coopt/ipopt_options.h, IpoptWarmStart).
  bool moved = false;
  /// Multipliers were given but not used: of another layout (another mesh, say), or with a
  /// start that is no nearby optimum. The duals started as Ipopt starts them.
  bool multipliers_unused = false;
  /// The nearby start failed and this is the solve again from the problem's guess; the
  /// failed attempt's status, iterations and seconds follow.
  bool fell_back = false;
  SolverStatus warm_status = SolverStatus::kNotSolved;
  int warm_iterations = 0;
  double warm_wall_time = 0.0;
};

struct SolveReport {
  ProblemIdentity problem;
  CollocationOptions options;  ///< as solved (knots resolved)
  SolverStats solver;
  StartRecord start;
  Trajectory trajectory;         ///< SI; t from 0; a row per node; empty if the solver stopped before iterating
  Eigen::VectorXd param_spread;  ///< max - min of each alpha copy over the knots (augmented formulation)
  /// Ipopt's multipliers at the returned point, with the layout they index (to warm-start
  /// a solve of the same layout: SolveOptions::warm_multipliers); none before an iterate.
  std::optional<SolutionMultipliers> multipliers;
  /// What each design bound and model constant is worth at the optimum
  /// (coopt/design_sensitivity.h); empty unless the solve converged.
  std::vector<ParameterSensitivity> sensitivities;
  /// Each named constraint's value, activity and dJ*/d(bound) (coopt/problem_terms.h,
  /// constraintSensitivities()); empty unless the solve converged.
  std::vector<ConstraintSensitivity> constraints;
  /// Each Mayer term's value, unweighted (TrajectoryProblem::mayer_terms order); empty unless converged.
  Eigen::VectorXd mayer_values;
  // The check of the returned point against the physics.
  double max_defect = 0.0;          ///< largest |defect|
  ResidualErrors residual;          ///< the per-interval error estimate (coopt/residual_error.h)
  VerificationReport verification;  ///< the open-loop re-simulation
  double headline_error = 0.0;      ///< verification.max_state_error of the headline state
  BoundCheck bounds;                ///< the returned point's and the trajectories' bound violations
  /// Finite, headline_error within the problem's tolerance, and bounds.passed(the problem's
  /// bound tolerance).
  bool verified = false;
  // After a failed solve: what is violated, and where values stop being finite.
  std::vector<Violation> violations;
  std::string first_non_finite;
  std::vector<DrawingFrame> frames;  ///< the problem's drawing along the trajectory; empty if none
  /// With SolveOptions::check_derivatives: the check where the solve started (random
  /// multipliers) and where it ended (the solver's multipliers).
  std::optional<DerivativeCheck> derivatives_at_start, derivatives_at_solution;
  /// The passes of a mesh refinement that ended here (refineMesh); empty for one solve.
  std::vector<RefinementPass> refinement;

  bool hasIterate() const { return trajectory.numKnots() > 0; }
  /// The re-simulation's own check: finite, and headline_error within the problem's tolerance.
  bool resimulationPassed() const { return verification.finite && headline_error <= problem.headline_tolerance; }
  /// Converged and verified: a result to keep.
  bool good() const { return solver.converged() && verified; }
};

/// What a study keeps of one run: enough for a table row, clustering and a merge, and
/// what outcome.json holds (coopt/io/outcome_file.h reads it back into this).
struct RunSummary {
  ProblemIdentity problem;
  SolverStats solver;
  bool verified = false;
  double headline_error = std::numeric_limits<double>::quiet_NaN();
  double final_time = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd params;  ///< SI; NaN where the solver stopped before iterating
  std::vector<ParameterSensitivity> sensitivities;
  std::map<std::string, double> input_peaks;  ///< max |u| over the nodes, by input; NaN before an iterate
  /// Each named constraint's figure (SolveReport::constraints); empty unless converged.
  std::vector<ConstraintSensitivity> constraints;
  /// Each cost term's value, unweighted (problem.cost_terms order); empty unless converged.
  Eigen::VectorXd cost_values;

  bool good() const { return solver.converged() && verified; }
};

RunSummary summarize(const SolveReport& report);

/// J - reference of a report with an iterate (SI); NaN when the problem has no reference.
double referenceError(const SolveReport& report);

}  // namespace coopt::study
