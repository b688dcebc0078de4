// The report of one phase of a solved program, and what the solve of every program shares
// (point_report.h).
#include "point_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "coopt/collocated_trajectory.h"
#include "coopt/ipopt_solver.h"
#include "coopt/phase_collocation.h"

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

void reportPoint(const TrajectoryProblem& problem, PhaseCollocation& nlp, const SolverResult& result,
                 const NlpLayout& layout, const SolveOptions& options, SolveReport& r) {
  r.problem = identityOf(problem);
  r.options = nlp.options();
  r.solver = result;  // the statistics only
  if (result.z.size() != nlp.numVariables()) return;  // Ipopt stopped before iterating

  const double* z = result.z.data();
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

}  // namespace coopt::study
