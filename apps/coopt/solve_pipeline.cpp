#include "solve_pipeline.h"

#include <stdexcept>

#include "coopt/collocated_trajectory.h"
#include "coopt/constraint_violations.h"
#include "coopt/design_collocation.h"
#include "coopt/residual_error.h"

namespace coopt {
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

}  // namespace

SolveOutcome solveProblem(const TrajectoryProblem& problem, const CollocationOptions& collocation,
                          const IpoptOptions& ipopt, const VerificationOptions& verification,
                          const Trajectory* warm_start) {
  DesignCollocation nlp(problem, collocation);
  if (warm_start) nlp.setInitialGuess(*warm_start);
  const IpoptSolver solver(ipopt);

  // A guess the model cannot evaluate is the user's error, not the solver's. Ipopt starts
  // from the guess moved into the bounds, so that is the point checked (a design
  // parameter fixed at a value the dynamics divide by shows up here).
  Eigen::VectorXd z0 = nlp.initialPoint(), lo(nlp.numVariables()), hi(nlp.numVariables());
  nlp.variableBounds(lo, hi);
  z0 = z0.cwiseMax(lo).cwiseMin(hi);
  Eigen::VectorXd g0(nlp.numConstraints());
  if (!z0.allFinite() || !nlp.constraints(z0.data(), g0.data()))
    throw std::invalid_argument("problem '" + problem.name + "': the dynamics are not finite at the " +
                                (warm_start ? "warm start" : "initial guess") + ", first at " +
                                nlp.firstNonFinite(z0.data()));

  SolveOutcome out;
  out.solver = solver.solve(nlp);
  SolutionRecord& r = out.record;
  r.problem = problem.name;
  r.status = statusName(out.solver.status);
  r.state_names = problem.plant->stateNames();
  r.input_names = problem.plant->inputNames();
  r.param_names = problem.plant->paramNames();
  r.options = nlp.options();
  r.objective = out.solver.objective;
  r.iterations = out.solver.iterations;
  r.wall_time = out.solver.wall_time;
  r.objective_evaluations = out.solver.objective_evaluations;
  r.gradient_evaluations = out.solver.gradient_evaluations;
  r.constraint_evaluations = out.solver.constraint_evaluations;
  r.jacobian_evaluations = out.solver.jacobian_evaluations;
  r.hessian_evaluations = out.solver.hessian_evaluations;
  r.hessian_approximation = out.solver.hessian;
  r.scaling = out.solver.scaling;
  r.state_units = problem.state_units;
  r.input_units = problem.input_units;
  r.param_units = problem.param_units;
  r.state_bounds = problem.state_bounds;
  r.input_bounds = problem.input_bounds;
  r.param_bounds = problem.param_bounds;
  r.param_unit = problem.param_unit;
  r.headline_unit = problem.headline_unit;
  r.param_display_scale = problem.param_display_scale;
  r.objective_unit = problem.objective_unit;
  r.objective_display_scale = problem.objective_display_scale;
  r.headline_state = r.state_names[problem.headline_state];
  r.headline_tolerance = problem.headline_tolerance;
  if (out.solver.z.size() != nlp.numVariables()) return out;  // Ipopt stopped before iterating

  r.trajectory = nlp.trajectory(out.solver.z.data());
  r.param_spread = nlp.paramSpread(out.solver.z.data());
  if (!isSuccess(out.solver.status)) {  // say what is infeasible, and where
    r.violations = largestViolations(nlp, out.solver.z.data());
    r.first_non_finite = nlp.firstNonFinite(out.solver.z.data());
  }
  // Verify failed solves too: how far an unconverged point is from the physics is worth
  // reporting, though it is never written as a result.
  if (!r.trajectory.x.allFinite() || !r.trajectory.u.allFinite()) return out;
  r.max_defect = nlp.maxDefect(out.solver.z.data());
  const CollocatedTrajectory collocated(problem.plant, r.options.transcription, r.trajectory);
  r.residual = integratedResidual(collocated);
  r.verification = verifyOpenLoop(collocated, verification);
  if (problem.drawing) r.frames = drawFrames(problem.drawing, collocated);
  r.headline_error = r.verification.max_state_error(problem.headline_state);
  r.verified = r.verification.finite && r.headline_error <= problem.headline_tolerance;
  return out;
}

}  // namespace coopt
