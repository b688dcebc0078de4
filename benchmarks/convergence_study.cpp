#include "convergence_study.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "solve_pipeline.h"

namespace coopt {
namespace {

// The largest re-simulation error of any state as a fraction of that state's range.
double scaledResimError(const SolutionRecord& r) {
  const Eigen::VectorXd range = r.trajectory.x.colwise().maxCoeff() - r.trajectory.x.colwise().minCoeff();
  double worst = 0.0;
  for (Eigen::Index j = 0; j < range.size(); ++j) {
    const double e = r.verification.max_state_error(j) / (range(j) > 1e-12 ? range(j) : 1.0);
    if (std::isnan(e)) return std::numeric_limits<double>::quiet_NaN();
    worst = std::max(worst, e);
  }
  return worst;
}

LadderRung solveRung(const TrajectoryProblem& problem, CollocationOptions options, int intervals,
                     const IpoptOptions& ipopt, const Trajectory* warm_start, Trajectory* solution) {
  options.knots = intervals + 1;
  const SolveOutcome o = solveProblem(problem, options, ipopt, VerificationOptions{}, warm_start);
  LadderRung rung;
  rung.intervals = intervals;
  rung.status = o.record.status;
  rung.success = isSuccess(o.solver.status) && o.record.trajectory.numKnots() > 0;
  rung.warm_started = warm_start != nullptr;
  rung.iterations = o.solver.iterations;
  rung.wall_time = o.solver.wall_time;
  rung.objective = o.solver.objective;
  if (o.record.trajectory.numKnots() > 0) {
    rung.nodes = o.record.trajectory.numKnots();
    rung.resim_error = o.record.verification.max_state_error.size() ? scaledResimError(o.record)
                                                                     : std::numeric_limits<double>::quiet_NaN();
    rung.max_defect = o.record.max_defect;
    rung.max_interval_error = o.record.residual.max;
    rung.sum_interval_error = o.record.residual.sum;
  }
  if (rung.success) *solution = o.record.trajectory;
  return rung;
}

}  // namespace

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

  std::vector<Trajectory> solutions(intervals.size());
  const auto solveAt = [&](size_t i, const Trajectory* from) {
    rungs[i] = solveRung(problem, options, intervals[i], ipopt, from, &solutions[i]);
    if (!rungs[i].success && from) rungs[i] = solveRung(problem, options, intervals[i], ipopt, nullptr, &solutions[i]);
  };
  solveAt(anchor, nullptr);
  // Each neighbour's start is the nearest rung towards the anchor that succeeded.
  const Trajectory* last = rungs[anchor].success ? &solutions[anchor] : nullptr;
  for (size_t i = anchor + 1; i < intervals.size(); ++i) {
    solveAt(i, last);
    if (rungs[i].success) last = &solutions[i];
  }
  last = rungs[anchor].success ? &solutions[anchor] : nullptr;
  for (size_t i = anchor; i-- > 0;) {
    solveAt(i, last);
    if (rungs[i].success) last = &solutions[i];
  }
  return rungs;
}

OrderFit observedOrder(const std::vector<int>& intervals, const std::vector<double>& errors,
                       const std::vector<double>& floors, int points) {
  OrderFit fit;
  std::vector<std::pair<double, double>> use;  // (log N, log e), finest first
  for (size_t i = intervals.size(); i-- > 0 && static_cast<int>(use.size()) < points;)
    if (std::isfinite(errors[i]) && errors[i] > floors[i]) {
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

}  // namespace coopt
