// coopt_speed: where the time of the bat's solve and of its studies goes, in one run
// (benchmarks/README.md, docs/performance.md).
//
//   1. The bat perch solved from its guess on 1 and 2 threads (--threads): Ipopt's own
//      time (the solve's wall time less our evaluations) against our evaluations, each kind
//      of call with its count and milliseconds a call. Wall times: threads share the work.
//   2. The studies a user waits on, each solved cold (every point from the problem's
//      guess) and warm (from its neighbour's optimum, as coopt sweep and coopt pareto do):
//      the 9-point sweep of alpha_m from 30 to 10 g, the 9-point Pareto front of t_f
//      against the peak of u_m, and the 161-knot solve from the 81-knot optimum. For each:
//      wall time, its ratio to one cold solve measured here, and the iterations.
//
//   coopt_speed [--threads 2] [--repeats 3]
//
// Times are medians of --repeats runs of each part, on this machine as it is: compare ratios
// from one run, not numbers across runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "builtin_problems.h"
#include "coopt/phase_collocation.h"
#include "coopt/ipopt_solver.h"
#include "coopt/study/pareto.h"
#include "coopt/study/solve.h"
#include "coopt/study/study_point.h"
#include "coopt/study/sweep.h"
#include "timed_nlp.h"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One bat solve on `threads`, its evaluations timed by kind.
struct SolveSplit {
  int iterations = 0;
  double objective = 0.0, wall = 0.0;
  double adapter = 0.0;  // the evaluations as the solver adapter times them, its unscaling included
  coopt::benchmarks::EvaluationTimes evaluations;
};

SolveSplit solveSplit(const coopt::TrajectoryProblem& problem, int threads) {
  coopt::PhaseCollocation nlp(problem);
  nlp.setThreads(threads);
  coopt::benchmarks::TimedNlp timed(nlp);
  const coopt::SolverResult r = coopt::IpoptSolver(coopt::IpoptOptions()).solve(timed);
  return {r.iterations, r.objective, r.wall_time, r.evaluation_time, timed.times()};
}

void printSplit(int threads, const std::vector<SolveSplit>& runs) {
  // The median run by wall time stands for all.
  std::vector<SolveSplit> sorted = runs;
  std::sort(sorted.begin(), sorted.end(), [](const SolveSplit& a, const SolveSplit& b) { return a.wall < b.wall; });
  const SolveSplit& s = sorted[sorted.size() / 2];
  // Ours: the adapter's time in the evaluations, with its scaling of z, G, J and the Hessian
  // (what Ipopt's print_timing_statistics counts as function evaluations).
  const double ours = s.adapter, ipopt = s.wall - ours;
  std::printf("bat_perch on %d thread%s: %d iterations, t_f = %.6f ms, %.3f s: Ipopt's own %.3f s, "
              "our evaluations %.3f s (%.2f of Ipopt's own; %.3f s in the NLP itself, by call:)\n",
              threads, threads == 1 ? "" : "s", s.iterations, 1e3 * s.objective, s.wall, ipopt, ours, ours / ipopt,
              s.evaluations.total());
  for (const coopt::benchmarks::CallTime& c : s.evaluations.calls)
    std::printf("  %-22s %4ld calls %8.3f s %8.3f ms a call\n", c.name, c.count, c.seconds,
                c.count ? 1e3 * c.seconds / static_cast<double>(c.count) : 0.0);
}

// A study's cost: wall seconds, and each point's iterations.
struct StudyCost {
  double wall = 0.0;
  std::vector<int> iterations;
  std::vector<double> objectives;
};

std::string iterationList(const std::vector<int>& it) {
  std::string s;
  for (size_t k = 0; k < it.size(); ++k) s += (k ? "," : "") + std::to_string(it[k]);
  return s;
}

int medianAfterFirst(std::vector<int> it) {
  if (it.size() < 2) return it.empty() ? 0 : it.front();
  it.erase(it.begin());
  std::sort(it.begin(), it.end());
  return it[it.size() / 2];
}

class Silent final : public coopt::study::ContinuationObserver {};

StudyCost coldPoints(const coopt::study::SolveSetup& study, const std::vector<coopt::study::StudyPoint>& points) {
  StudyCost c;
  const auto start = Clock::now();
  for (const coopt::study::StudyPoint& p : points) {
    const coopt::study::SolveReport r = coopt::study::solve(coopt::study::pointSetup(study, p, nullptr));
    c.iterations.push_back(r.solver.iterations);
    c.objectives.push_back(r.solver.objective);
  }
  c.wall = secondsSince(start);
  return c;
}

StudyCost fromRows(double wall, const std::vector<coopt::study::PointResult>& rows) {
  StudyCost c{wall, {}, {}};
  for (const coopt::study::PointResult& r : rows) {
    c.iterations.push_back(r.run.solver.iterations);
    c.objectives.push_back(r.run.solver.objective);
  }
  return c;
}

// The largest relative difference between the cold and warm optima, point by point.
double largestDifference(const StudyCost& cold, const StudyCost& warm) {
  double worst = 0.0;
  for (size_t k = 0; k < std::min(cold.objectives.size(), warm.objectives.size()); ++k)
    worst = std::max(worst, std::abs(warm.objectives[k] - cold.objectives[k]) / std::abs(cold.objectives[k]));
  return worst;
}

void printStudy(const char* name, const StudyCost& cold, const StudyCost& warm, double one_solve) {
  for (const auto& [kind, c] : {std::pair<const char*, const StudyCost&>{"cold", cold}, {"warm", warm}})
    std::printf("  %-28s %s: %6.2f s = %5.2f cold solves; iterations %s (median after the first %d)\n", name, kind,
                c.wall, c.wall / one_solve, iterationList(c.iterations).c_str(), medianAfterFirst(c.iterations));
  std::printf("  %-28s optima: warm against cold within %.1e relative\n", name, largestDifference(cold, warm));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coopt_speed: the bat's solve split and its studies' times, cold and warm"};
  int threads = coopt::WorkerPool::hardwareThreads(), repeats = 3;
  app.add_option("--threads", threads, "threads of the multi-threaded solve and of the studies")->capture_default_str();
  app.add_option("--repeats", repeats, "runs of each part; medians are printed")->capture_default_str()->check(CLI::PositiveNumber);
  bool split_only = false;
  app.add_flag("--split-only", split_only, "the solve split alone, no studies");
  CLI11_PARSE(app, argc, argv);

  const coopt::TrajectoryProblem bat = coopt::builtinProblems().find("bat_perch")->make();
  for (int t : {1, threads}) {
    std::vector<SolveSplit> runs;
    for (int r = 0; r < repeats; ++r) runs.push_back(solveSplit(bat, t));
    printSplit(t, runs);
    if (threads == 1) break;
  }
  if (split_only) return 0;

  coopt::study::SolveSetup setup{bat, {}};
  setup.options.threads = threads;
  std::vector<double> one;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    coopt::study::solve(setup);
    one.push_back(secondsSince(start));
  }
  const double one_solve = median(one);
  std::printf("studies on %d thread%s, against one cold solve (verification included) of %.3f s:\n", threads,
              threads == 1 ? "" : "s", one_solve);

  // Each study's median run by wall time.
  const auto medianRun = [&](auto run) {
    std::vector<StudyCost> runs;
    for (int r = 0; r < repeats; ++r) runs.push_back(run());
    std::sort(runs.begin(), runs.end(), [](const StudyCost& a, const StudyCost& b) { return a.wall < b.wall; });
    return runs[runs.size() / 2];
  };

  const coopt::study::SweepSpec spec{"alpha_m", 0.030, 0.010, 9};
  const std::vector<coopt::study::StudyPoint> sweep_points = coopt::study::sweepPoints(setup.problem, spec);
  const StudyCost sweep_cold = medianRun([&] { return coldPoints(setup, sweep_points); });
  const StudyCost sweep_warm = medianRun([&] {
    Silent silent;
    const auto start = Clock::now();
    const coopt::study::SweepResult s = coopt::study::sweep(setup, spec, silent);
    return fromRows(secondsSince(start), s.results);
  });
  printStudy("sweep alpha_m 30 -> 10 g", sweep_cold, sweep_warm, one_solve);

  const coopt::study::ParetoMeasure measure = coopt::study::parseMeasure(setup.problem, "peak:u_m");
  std::vector<coopt::study::StudyPoint> front_points;
  const StudyCost front_warm = medianRun([&] {
    Silent silent;
    const auto start = Clock::now();
    const coopt::study::ParetoAnchor anchor = coopt::study::solveParetoAnchor(setup, measure);
    const double end = coopt::study::frontEnd(measure, setup.problem, anchor.start, std::nullopt, "--to");
    front_points = coopt::study::paretoPoints(setup.problem, measure, anchor.start, end, 9);
    const std::vector<coopt::study::ParetoRow> rows =
        coopt::study::solveParetoFront(setup, measure, anchor, front_points, silent);
    std::vector<coopt::study::PointResult> results;
    for (const coopt::study::ParetoRow& row : rows) results.push_back(row.result);
    return fromRows(secondsSince(start), results);
  });
  const StudyCost front_cold = medianRun([&] { return coldPoints(setup, front_points); });
  printStudy("Pareto t_f, peak:u_m", front_cold, front_warm, one_solve);

  coopt::study::SolveSetup coarse = setup;
  coarse.options.collocation = bat.defaults;
  coarse.options.collocation->knots = 81;
  const coopt::study::SolveReport solved81 = coopt::study::solve(coarse);
  coopt::study::SolveSetup fine = setup;
  fine.options.collocation = bat.defaults;
  fine.options.collocation->knots = 161;
  const StudyCost fine_cold = medianRun([&] { return coldPoints(fine, {coopt::study::StudyPoint{}}); });
  const StudyCost fine_warm = medianRun([&] {
    coopt::study::SolveSetup warm = fine;
    warm.options.warm_start = solved81.trajectory;  // with its multipliers, carried to 161 knots (as --init)
    warm.options.warm_multipliers = solved81.multipliers;
    warm.options.warm_start_kind = coopt::study::WarmStartKind::kNearbyOptimum;
    const auto start = Clock::now();
    const coopt::study::SolveReport r = coopt::study::solve(warm);
    return StudyCost{secondsSince(start), {r.solver.iterations}, {r.solver.objective}};
  });
  printStudy("161 knots from 81", fine_cold, fine_warm, one_solve);
  return 0;
}
