#include "coopt/study/mesh_ladder.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "coopt/study/solve.h"

namespace coopt::study {
namespace {

LadderRung solveRung(const TrajectoryProblem& problem, CollocationOptions options, int intervals,
                     const IpoptOptions& ipopt, const Trajectory* warm_start, Trajectory* solution) {
  options.knots = intervals + 1;
  SolveOptions solve_options;
  solve_options.collocation = options;
  solve_options.ipopt = ipopt;
  if (warm_start) solve_options.warm_start = *warm_start;
  const SolveReport o = solve(problem, solve_options);
  LadderRung rung;
  rung.intervals = intervals;
  rung.status = statusName(o.solver.status);
  rung.success = isSuccess(o.solver.status) && o.trajectory.numKnots() > 0;
  rung.warm_started = warm_start != nullptr;
  rung.iterations = o.solver.iterations;
  rung.wall_time = o.solver.wall_time;
  rung.objective = o.solver.objective;
  if (o.trajectory.numKnots() > 0) {
    rung.nodes = o.trajectory.numKnots();
    rung.resim_error = scaledResimError(o);
    rung.max_defect = o.max_defect;
    rung.max_interval_error = o.residual.max;
    rung.sum_interval_error = o.residual.sum;
  }
  if (rung.success) *solution = o.trajectory;
  return rung;
}

}  // namespace

double scaledResimError(const SolveReport& r) {
  if (r.verification.max_state_error.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd range = r.trajectory.x.colwise().maxCoeff() - r.trajectory.x.colwise().minCoeff();
  double worst = 0.0;
  for (Eigen::Index j = 0; j < range.size(); ++j) {
    const double e = r.verification.max_state_error(j) / (range(j) > 1e-12 ? range(j) : 1.0);
    if (std::isnan(e)) return std::numeric_limits<double>::quiet_NaN();
    worst = std::max(worst, e);
  }
  return worst;
}

std::vector<LadderRung> runLadder(const TrajectoryProblem& problem, Transcription transcription,
                                  std::vector<int> intervals, const IpoptOptions& ipopt) {
  std::sort(intervals.begin(), intervals.end());
  std::vector<LadderRung> rungs(intervals.size());
  if (intervals.empty()) return rungs;
  CollocationOptions options = problem.defaults;
  options.transcription = transcription;
  const int home = problem.defaults.knots - 1;
  size_t anchor = 0;
  for (size_t i = 1; i < intervals.size(); ++i)
    if (std::abs(intervals[i] - home) < std::abs(intervals[anchor] - home)) anchor = i;

  // A rung is on the branch of the rung it started from when its objective moved by at
  // most 1%, or by at most 8 times what that rung's own objective moved (a second-order
  // transcription's change grows 4 times per halving; on coarse meshes it exceeds 1%).
  constexpr double kBranch = 1e-2, kGrowth = 8.0;
  std::vector<Trajectory> solutions(intervals.size());
  std::vector<double> moved(intervals.size(), 0.0);  // |J_i - J_from|
  // from: the rung whose solution starts this one (none: the problem's guess).
  const auto solveAt = [&](size_t i, const size_t* from) {
    const auto near = [&](const LadderRung& r) {
      if (!from) return r.success;
      const double change = std::abs(r.objective - rungs[*from].objective);
      return r.success && change <= std::max(kBranch * std::abs(rungs[*from].objective), kGrowth * moved[*from]);
    };
    rungs[i] = solveRung(problem, options, intervals[i], ipopt, from ? &solutions[*from] : nullptr, &solutions[i]);
    if (from && !near(rungs[i])) {
      Trajectory cold_solution;
      const LadderRung cold = solveRung(problem, options, intervals[i], ipopt, nullptr, &cold_solution);
      if (cold.success && (!rungs[i].success || cold.objective < rungs[i].objective)) {
        rungs[i] = cold;
        solutions[i] = cold_solution;
      }
    }
    rungs[i].on_branch = near(rungs[i]);
    if (from) moved[i] = std::abs(rungs[i].objective - rungs[*from].objective);
  };
  solveAt(anchor, nullptr);
  // Each rung starts from the nearest rung towards the anchor that is on the branch.
  for (const int step : {+1, -1}) {
    size_t from = anchor;
    for (size_t i = anchor + step; i < intervals.size(); i += step) {  // size_t wraps below 0
      solveAt(i, rungs[from].on_branch ? &from : nullptr);
      if (rungs[i].on_branch) from = i;
    }
  }
  return rungs;
}

OrderFit observedOrder(const std::vector<int>& intervals, const std::vector<double>& errors,
                       const std::vector<double>& floors, int points) {
  OrderFit fit;
  // The asymptotic stretch: from the coarsest mesh above its floor, each finer mesh must
  // cut the error by at least sqrt(N_i / N_{i-1}) (order 1/2); it ends where one does not,
  // or where the error reaches its floor.
  std::vector<size_t> stretch;
  for (size_t i = 0; i < intervals.size(); ++i) {
    if (!std::isfinite(errors[i])) continue;  // a failed solve
    const bool above = errors[i] > floors[i];
    if (!stretch.empty()) {
      const size_t j = stretch.back();
      const double ratio = static_cast<double>(intervals[i]) / intervals[j];
      if (!above || errors[j] / errors[i] < std::sqrt(ratio)) break;
    }
    if (above) stretch.push_back(i);
  }
  std::vector<std::pair<double, double>> use;  // (log N, log e), finest first
  for (size_t k = stretch.size(); k-- > 0 && static_cast<int>(use.size()) < points;) {
    const size_t i = stretch[k];
    use.emplace_back(std::log(static_cast<double>(intervals[i])), std::log(errors[i]));
    fit.from = intervals[i];
    if (fit.to == 0) fit.to = intervals[i];
  }
  if (use.size() < 2) {
    fit.order = std::numeric_limits<double>::quiet_NaN();
    return fit;
  }
  double mx = 0, my = 0;
  for (const auto& [x, y] : use) mx += x, my += y;
  mx /= use.size();
  my /= use.size();
  double sxy = 0, sxx = 0;
  for (const auto& [x, y] : use) sxy += (x - mx) * (y - my), sxx += (x - mx) * (x - mx);
  fit.order = -sxy / sxx;
  return fit;
}

}  // namespace coopt::study
