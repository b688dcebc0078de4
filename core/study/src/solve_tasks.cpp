#include "coopt/study/solve_tasks.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "coopt/ipopt_solver.h"
#include "coopt/design_collocation.h"
#include "point_report.h"

namespace coopt::study {
namespace {

/// Ipopt's mumps_pivot_order for AMD.
constexpr int kAmdOrdering = 0;

// A start of this program's size and finite (its multipliers are used when they fit too).
bool fitsProgram(const SharedStart* start, const DesignCollocation& nlp) {
  return start && start->z.size() == nlp.numVariables() && start->z.allFinite();
}

// Link l through the re-simulation: psi(x_l,sim(T_l), x_{l+1}(0), p), outside its bounds.
LinkCheck checkLink(const PhaseLink& link, const SolveReport& before, const SolveReport& after,
                    const Eigen::VectorXd& params) {
  LinkCheck check{link.name, std::numeric_limits<double>::infinity(),
                  std::max(before.problem.headline_tolerance, after.problem.headline_tolerance)};
  const TermFunction& f = *link.function;
  const Eigen::MatrixXd& simulated = before.verification.sample_x;
  if (!before.verification.finite || simulated.rows() == 0 || !after.hasIterate()) return check;
  const int ns = f.numStates();
  std::vector<double> args(f.numArguments(), 0.0), out(f.numOutputs());
  for (int i = 0; i < ns; ++i) {
    args[i] = simulated(simulated.rows() - 1, i);
    args[ns + i] = after.trajectory.x(0, i);
  }
  for (int j = 0; j < f.numParams(); ++j) args[2 * ns + j] = params(j);
  f.evaluate(args.data(), out.data());
  check.residual = 0.0;
  for (int r = 0; r < f.numOutputs(); ++r)
    check.residual = std::max({check.residual, link.lower(r) - out[r], out[r] - link.upper(r)});
  return check;
}

}  // namespace

bool MultiTaskReport::verified() const {
  return !tasks.empty() && std::all_of(tasks.begin(), tasks.end(), [](const TaskReport& t) { return t.report.verified; }) &&
         std::all_of(links.begin(), links.end(), [](const LinkCheck& l) { return l.passed(); }) &&
         std::all_of(chain.begin(), chain.end(), [](const ChainedReplay& c) { return c.passed(); });
}

MultiTaskReport solveTasks(const CoDesignProblem& problem, const SolveOptions& options, const SharedStart* start) {
  std::vector<CollocationOptions> collocation = tasksDefaults(problem);
  if (options.collocation) std::fill(collocation.begin(), collocation.end(), *options.collocation);
  DesignCollocation nlp(problem, collocation);
  nlp.setThreads(options.threads);
  checkStartIsFinite(nlp, problem.name, false);

  // MUMPS's own choice for a shared-design KKT matrix is METIS, which ordered the same
  // matrix differently run to run: the worst case of bat_perch_robust took 71 to 86
  // iterations to optima 1e-13 s apart. AMD gives the same bits every run (71 iterations
  // there). A raw mumps_pivot_order (--ipopt) still wins.
  IpoptOptions ipopt = options.ipopt;
  ipopt.mumps_pivot_order = kAmdOrdering;
  MultiTaskReport r;
  const bool warm = fitsProgram(start, nlp);
  SolverResult result;
  if (warm) {
    nlp.setInitialPoint(start->z);
    const bool duals = start->multipliers.fits(nlp.numVariables(), nlp.numConstraints());
    result = IpoptSolver(fromNearbyOptimum(ipopt, options.warm_mu_init))
                 .solve(nlp, options.stop, duals ? &start->multipliers : nullptr);
    r.start.warm = r.start.near_optimum = true;
    r.start.with_multipliers = duals;
  }
  // Bad options fail the same way from any start, and a stop request is the caller's.
  if (!warm || (!result.converged() && result.status != SolverStatus::kInvalidOption &&
                result.status != SolverStatus::kInterrupted)) {
    if (warm) {
      r.start.fell_back = true;
      r.start.warm_status = result.status;
      r.start.warm_iterations = result.iterations;
      r.start.warm_wall_time = result.wall_time;
      nlp.setInitialPoint(Eigen::VectorXd());
    }
    result = IpoptSolver(ipopt).solve(nlp, options.stop);
  }
  r.name = problem.name;
  r.combination = problem.combination;
  r.solver = result;
  if (result.z.size() == nlp.numVariables()) {
    r.params = nlp.design(result.z.data());
    r.z = result.z;
    r.multipliers = {result.constraint_multipliers, result.lower_bound_multipliers, result.upper_bound_multipliers};
  }
  for (int k = 0; k < nlp.numTasks(); ++k) {
    const Task& spec = problem.tasks[k];
    TaskReport t{spec.name, spec.weight, {}};
    const NlpLayout layout{spec.problem.name, nlp.task(k).numVariables(), nlp.task(k).numConstraints(),
                           nlp.task(k).options()};
    SolveOptions task_options = options;
    task_options.check_derivatives = false;  // the shared NLP's are checked as a whole
    reportPoint(spec.problem, nlp.task(k), taskShare(nlp, result, k), layout, task_options, t.report);
    r.tasks.push_back(std::move(t));
  }
  if (r.params.size())
    for (size_t l = 0; l < problem.links.size(); ++l)
      r.links.push_back(checkLink(problem.links[l], r.tasks[l].report, r.tasks[l + 1].report, r.params));
  if (problem.phased() && r.params.size()) r.chain = replayThroughLinks(problem, r.tasks, r.params, options.verification);
  // The worst case leaves every task but the worst free anywhere below it: each is solved
  // again with the design fixed at the shared one, from its own guess (its share of the
  // point is a slow trajectory, and starting there finds a slow local optimum: the thesis
  // task 305.5 ms where its guess gives 268.35, both before the tasks bounded their midpoints),
  // for its best at that design.
  if (problem.combination == TaskCombination::kWorstCase && result.converged()) {
    for (size_t k = 0; k < r.tasks.size(); ++k) {
      SolveOptions again = options;
      again.collocation = collocation[k];
      SolveReport fixed = solve(withFixedDesign(problem.tasks[k].problem, r.params), again);
      if (fixed.solver.converged() && fixed.solver.objective <= r.tasks[k].report.solver.objective) {
        r.tasks[k].report = std::move(fixed);
        r.tasks[k].resolved_at_design = true;
      }
    }
  }
  return r;
}

TrajectoryProblem withFixedDesign(TrajectoryProblem problem, const Eigen::VectorXd& params) {
  if (params.size() != problem.param_bounds.lower.size())
    throw std::invalid_argument("problem '" + problem.name + "': a design of " + std::to_string(params.size()) +
                                " values for " + std::to_string(problem.param_bounds.lower.size()) + " parameters");
  problem.param_bounds.lower = params;
  problem.param_bounds.upper = params;
  return problem;
}

std::vector<SharingPrice> priceOfSharing(const CoDesignProblem& problem, const MultiTaskReport& shared,
                                         const SolveOptions& options) {
  std::vector<SharingPrice> prices;
  for (size_t k = 0; k < problem.tasks.size(); ++k) {
    const SolveReport alone = solve(problem.tasks[k].problem, options);
    SharingPrice p;
    p.task = problem.tasks[k].name;
    p.shared = k < shared.tasks.size() ? shared.tasks[k].report.solver.objective : 0.0;
    p.own = alone.solver.objective;
    p.own_params = alone.trajectory.p;
    p.own_good = alone.good();
    prices.push_back(std::move(p));
  }
  return prices;
}

}  // namespace coopt::study
