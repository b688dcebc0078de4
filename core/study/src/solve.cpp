#include "coopt/study/solve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "coopt/collocated_trajectory.h"
#include "coopt/phase_collocation.h"
#include "coopt/ipopt_solver.h"
#include "coopt/multiplier_places.h"
#include "coopt/phase_collocation.h"
#include "point_report.h"

namespace coopt::study {
namespace {

// The drawing at 61 instants equally spaced over [0, t_f], on the collocated trajectory.
std::vector<DrawingFrame> drawFrames(const Drawing& drawing, const CollocatedTrajectory& c) {
  constexpr int kFrames = 61;
  const int nx = c.plant().numStates(), nu = c.plant().numInputs();
  Eigen::VectorXd x(nx), xdot(nx), u(nu);
  const double tf = c.knotTime(c.numIntervals());
  std::vector<DrawingFrame> frames;
  for (int k = 0; k < kFrames; ++k) {
    const double t = tf * k / (kFrames - 1);
    c.evaluate(c.intervalAt(t), t, x, xdot, u);
    frames.push_back({t, drawing(x, c.nodes().p)});
  }
  return frames;
}

// Multipliers for the Hessian's check where no solver has any yet: fixed, of both signs,
// none zero, so every constraint's second derivatives count.
Eigen::VectorXd checkMultipliers(int m) {
  Eigen::VectorXd lambda(m);
  for (int r = 0; r < m; ++r) lambda(r) = 0.5 + 0.5 * std::sin(1.0 + r) * (r % 2 ? -1.0 : 1.0);
  return lambda;
}

// The bounds of a point: its variables, then the states and inputs between its nodes,
// each relative to the typical magnitude at the first node (a node's variables are
// [x u] of the problem, or [x alpha u] in the augmented formulation).
BoundCheck checkBounds(const TrajectoryProblem& problem, PhaseCollocation& nlp, const double* z,
                       const VerificationReport& verification) {
  BoundCheck check;
  check.returned_point = worstVariableBound(nlp, z);
  const Eigen::VectorXd typical = nlp.typicalMagnitudes();
  const int nx = problem.plant->numStates(), nu = problem.plant->numInputs();
  const int stride = nlp.transcribedPlant().numStates() + nu;
  addSampledBounds(problem, typical.head(nx), typical.segment(stride - nu, nu), verification, check);
  addSampledPathConstraints(problem, nlp.trajectory(z).p, verification, check);
  return check;
}

// The check of a point against the physics and its bounds: defects, residual,
// re-simulation, bounds at and between the nodes.
void verify(const TrajectoryProblem& problem, PhaseCollocation& nlp, const double* z,
            const VerificationOptions& options, SolveReport& r) {
  r.max_defect = nlp.maxDefect(z);
  const CollocatedTrajectory collocated(problem.plant, r.options.transcription, r.trajectory);
  r.residual = integratedResidual(collocated);
  r.verification = verifyOpenLoop(collocated, options);
  if (problem.drawing) r.frames = drawFrames(problem.drawing, collocated);
  r.headline_error = r.verification.max_state_error(problem.headline_state);
  r.bounds = checkBounds(problem, nlp, z, r.verification);
  r.verified = r.resimulationPassed() && r.bounds.passed(problem.bound_tolerance);
}

}  // namespace

Eigen::VectorXd checkStartIsFinite(DesignCollocation& nlp, const std::string& name, bool warm) {
  // A guess the model cannot evaluate is the user's error, not the solver's. Ipopt starts
  // from the guess moved into the bounds, so that is the point checked (a design parameter
  // fixed at a value the dynamics divide by shows up here).
  Eigen::VectorXd z0 = nlp.initialPoint(), lo(nlp.numVariables()), hi(nlp.numVariables());
  nlp.variableBounds(lo, hi);
  z0 = z0.cwiseMax(lo).cwiseMin(hi);
  Eigen::VectorXd g0(nlp.numConstraints());
  if (!z0.allFinite() || !nlp.constraints(z0.data(), g0.data()))
    throw std::invalid_argument("problem '" + name + "': the dynamics are not finite at the " +
                                (warm ? "warm start" : "initial guess") + ", first at " +
                                nlp.firstNonFinite(z0.data()));
  return z0;
}

IpoptOptions fromNearbyOptimum(IpoptOptions ipopt, double mu_init) {
  const bool given = std::any_of(ipopt.raw.begin(), ipopt.raw.end(), [](const auto& kv) { return kv.first == "mu_init"; });
  if (mu_init > 0.0 && !given) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", mu_init);
    ipopt.raw.emplace_back("mu_init", text);
  }
  return ipopt;
}

SolverResult taskShare(DesignCollocation& nlp, const SolverResult& program, int k) {
  if (nlp.numTasks() == 1) return program;  // the phase's own NLP: its result as it is
  SolverResult r;
  static_cast<SolverStats&>(r) = program;
  if (program.z.size() != nlp.numVariables()) return r;
  const PhaseCollocation& task = nlp.task(k);
  r.z = nlp.taskPoint(program.z.data(), k);
  r.objective = nlp.taskObjective(program.z.data(), k);
  r.constraint_multipliers = program.constraint_multipliers.segment(nlp.firstTaskRow(k), task.numConstraints());
  const std::vector<int>& columns = nlp.taskColumns(k);
  r.lower_bound_multipliers.resize(columns.size());
  r.upper_bound_multipliers.resize(columns.size());
  for (size_t c = 0; c < columns.size(); ++c) {
    r.lower_bound_multipliers(c) = program.lower_bound_multipliers(columns[c]);
    r.upper_bound_multipliers(c) = program.upper_bound_multipliers(columns[c]);
  }
  return r;
}

CollocationOptions collocationOf(const TrajectoryProblem& problem, const SolveOptions& options) {
  return options.collocation ? *options.collocation : problem.defaults;
}

void reportPoint(const TrajectoryProblem& problem, PhaseCollocation& nlp, const SolverResult& result,
                 const NlpLayout& layout, const SolveOptions& options, SolveReport& r) {
  r.problem = identityOf(problem);
  r.options = nlp.options();
  r.solver = result;  // the statistics only
  if (result.z.size() != nlp.numVariables()) return;  // Ipopt stopped before iterating

  const double* z = result.z.data();
  if (options.check_derivatives)
    r.derivatives_at_solution =
        checkDerivatives(nlp, result.z, 1.0, result.constraint_multipliers, options.derivative_check);
  r.trajectory = nlp.trajectory(z);
  r.param_spread = nlp.paramSpread(z);
  r.multipliers = SolutionMultipliers{
      layout, {result.constraint_multipliers, result.lower_bound_multipliers, result.upper_bound_multipliers}};
  if (result.converged()) {
    r.sensitivities = designSensitivities(
        problem, nlp, z, {result.constraint_multipliers, result.lower_bound_multipliers, result.upper_bound_multipliers});
    r.constraints = constraintSensitivities(nlp, z, result.constraint_multipliers);
    r.mayer_values = nlp.mayerValues(z);
  } else {  // say what is infeasible, and where
    r.violations = largestViolations(nlp, z);
    r.first_non_finite = nlp.firstNonFinite(z);
  }
  // Failed solves are verified too: how far an unconverged point is from the physics is
  // worth reporting, though it is never kept as a result.
  if (r.trajectory.x.allFinite() && r.trajectory.u.allFinite()) verify(problem, nlp, z, options.verification, r);
}

namespace {

SolveReport solveOnce(const TrajectoryProblem& problem, const SolveOptions& options) {
  // The one-phase program: the same NLP as the phase's own transcription, to the bit.
  DesignCollocation nlp(problem, collocationOf(problem, options));
  PhaseCollocation& phase = nlp.task(0);
  nlp.setThreads(options.threads);
  if (options.warm_start) phase.setInitialGuess(*options.warm_start);
  const Eigen::VectorXd z0 = checkStartIsFinite(nlp, problem.name, options.warm_start.has_value());
  SolveReport r;
  const NlpLayout layout{problem.name, nlp.numVariables(), nlp.numConstraints(), phase.options()};
  // Duals belong with their optimum's point, on its own rows and columns or carried to
  // this mesh's from another mesh of the same transcription.
  const NlpMultipliers* duals = nullptr;
  std::optional<NlpMultipliers> mapped;
  if (options.warm_multipliers) {
    const SolutionMultipliers& given = *options.warm_multipliers;
    const bool near = options.warm_start && options.warm_start_kind == WarmStartKind::kNearbyOptimum;
    if (near && sameLayout(given.layout, layout) && given.values.fits(layout.variables, layout.constraints)) {
      duals = &given.values;
    } else if (near && sameTranscription(given.layout, layout)) {
      try {  // the layout they index (a saved file's: it may not be this problem's at all)
        const PhaseCollocation from(problem, given.layout.collocation);
        if (from.numVariables() == given.layout.variables && from.numConstraints() == given.layout.constraints)
          mapped = mapMultipliers(from.multiplierPlaces(), given.values, phase.multiplierPlaces());
      } catch (const std::exception&) {  // no such layout here: the duals start as Ipopt's own
      }
      if (mapped) duals = &*mapped;
      r.start.multipliers_mapped = mapped.has_value();
    }
    r.start.with_multipliers = duals != nullptr;
    r.start.multipliers_unused = duals == nullptr;
  }
  if (options.check_derivatives)
    r.derivatives_at_start = checkDerivatives(nlp, z0, 1.0, checkMultipliers(nlp.numConstraints()), options.derivative_check);

  const SolverResult result = IpoptSolver(options.ipopt).solve(nlp, options.stop, duals);
  r.start.moved = result.dual_start == DualStart::kMoved;
  reportPoint(problem, phase, taskShare(nlp, result, 0), layout, options, r);
  return r;
}

}  // namespace

SolveReport solve(const TrajectoryProblem& problem, const SolveOptions& options) {
  if (!options.warm_start || options.warm_start_kind != WarmStartKind::kNearbyOptimum) {
    SolveReport r = solveOnce(problem, options);
    r.start.warm = options.warm_start.has_value();
    return r;
  }
  SolveOptions near = options;
  near.ipopt = fromNearbyOptimum(options.ipopt, options.warm_mu_init);
  SolveReport r = solveOnce(problem, near);
  r.start.warm = r.start.near_optimum = true;
  // Bad options fail the same way from any start, and a stop request is the caller's.
  if (r.solver.converged() || r.solver.status == SolverStatus::kInvalidOption ||
      r.solver.status == SolverStatus::kInterrupted)
    return r;
  SolveOptions cold = options;
  cold.warm_start.reset();
  cold.warm_multipliers.reset();
  SolveReport again = solveOnce(problem, cold);
  again.start.fell_back = true;
  again.start.with_multipliers = r.start.with_multipliers;
  again.start.multipliers_unused = r.start.multipliers_unused;
  again.start.multipliers_mapped = r.start.multipliers_mapped;
  again.start.moved = r.start.moved;
  again.start.warm_status = r.solver.status;
  again.start.warm_iterations = r.solver.iterations;
  again.start.warm_wall_time = r.solver.wall_time;
  return again;
}

}  // namespace coopt::study
