// coopt_time_to_accuracy: the wall time and node count to reach a verified re-simulation
// error (the largest over the states, as a fraction of each state's range: study::
// scaledResimError) of 1e-4, 1e-6 and 1e-8, with mesh refinement and with uniform meshes,
// in one run (benchmarks/README.md, docs/accuracy.md).
//
// Uniform: the mesh ladder (study::runLadder, the convergence benchmark's engine) finds the
// fewest intervals of the list that reach the target; that mesh is then solved again
// cold from the problem's guess and timed, which is what a user who knew N would pay.
// Refinement: study::refineMesh with TOL = target, then target / 10 and target / 100 until
// the result reaches the target; the time is that one refinement's, all passes included.
// Both times are steady-clock seconds around the library call (solve, verification,
// estimate), so they compare like with like.
//
//   coopt_time_to_accuracy [--problems P...] [--targets E...] [--intervals N...] [--out DIR]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "builtin_problems.h"
#include "coopt/io/atomic_file.h"
#include "coopt/study/mesh_ladder.h"
#include "coopt/study/mesh_refinement.h"
#include "coopt/study/solve.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Outcome {
  bool reached = false;
  int intervals = 0, nodes = 0, passes = 0;
  double tolerance = 0.0;  // refinement only
  double error = std::numeric_limits<double>::quiet_NaN(), seconds = 0.0, objective = 0.0;
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

Outcome uniformOutcome(const coopt::TrajectoryProblem& problem, const std::vector<coopt::study::LadderRung>& rungs,
                       double target, const coopt::IpoptOptions& ipopt) {
  Outcome o;
  for (const coopt::study::LadderRung& r : rungs) {
    if (!(r.on_branch && r.resim_error <= target)) continue;
    coopt::study::SolveOptions options;
    coopt::CollocationOptions c = problem.defaults;
    c.knots = r.intervals + 1;
    options.collocation = c;
    options.ipopt = ipopt;
    const Clock::time_point start = Clock::now();
    const coopt::study::SolveReport s = coopt::study::solve(problem, options);
    o.seconds = secondsSince(start);
    o.error = coopt::study::scaledResimError(s);
    o.reached = s.good() && o.error <= target;
    o.intervals = r.intervals;
    o.nodes = s.trajectory.numKnots();
    o.passes = 1;
    o.objective = s.solver.objective;
    if (o.reached) return o;
  }
  return o;
}

Outcome refinedOutcome(const coopt::TrajectoryProblem& problem, double target, const coopt::IpoptOptions& ipopt) {
  Outcome o;
  for (const double tol : {target, target / 10, target / 100}) {
    coopt::study::SolveSetup setup{problem, {}};
    setup.options.ipopt = ipopt;
    coopt::study::RefinementOptions r;
    r.tolerance = tol;
    r.max_intervals = 5000;
    const Clock::time_point start = Clock::now();
    const coopt::study::SolveReport s = coopt::study::refineMesh(setup, r);
    o.seconds = secondsSince(start);
    o.error = coopt::study::scaledResimError(s);
    o.reached = s.good() && o.error <= target;
    o.tolerance = tol;
    o.intervals = s.options.knots - 1;
    o.nodes = s.trajectory.numKnots();
    o.passes = static_cast<int>(s.refinement.size());
    o.objective = s.solver.objective;
    if (o.reached) break;
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coopt_time_to_accuracy: mesh refinement against uniform meshes, to a re-simulation error"};
  std::vector<std::string> problems = {"brachistochrone", "mass_rail", "bat_perch", "brachistochrone_floor"};
  std::vector<double> targets = {1e-4, 1e-6, 1e-8};
  std::vector<int> intervals = {10, 20, 40, 80, 160, 320, 640};
  std::string out = "results/time_to_accuracy";
  app.add_option("--problems", problems, "problems to study")->capture_default_str();
  app.add_option("--targets", targets, "re-simulation errors to reach")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--intervals", intervals, "the uniform ladder's interval counts")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--out", out, "output directory")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const coopt::ProblemRegistry registry = coopt::builtinProblems();
  for (const std::string& p : problems)
    if (!registry.find(p)) {
      std::cerr << "coopt_time_to_accuracy: unknown problem '" << p << "'\n";
      return 2;
    }
  const coopt::IpoptOptions ipopt;  // what a user gets: the defaults, for both
  std::string csv =
      "problem,transcription,target,method,reached,tolerance,intervals,nodes,passes,resim_error,wall_time_s,"
      "objective\n";
  std::printf("%-22s %-8s | %-34s | %-42s | %s\n", "problem", "target", "uniform: N, nodes, error, s",
              "refined: TOL, N, nodes, passes, error, s", "speed-up");
  for (const std::string& name : problems) {
    const coopt::TrajectoryProblem problem = registry.find(name)->make();
    const std::string transcription = coopt::toString(problem.defaults.transcription);
    std::fprintf(stderr, "%s: uniform ladder ...\n", name.c_str());
    const std::vector<coopt::study::LadderRung> rungs =
        coopt::study::runLadder(problem, problem.defaults.transcription, intervals, ipopt);
    for (const double target : targets) {
      std::fprintf(stderr, "%s: target %g ...\n", name.c_str(), target);
      const Outcome u = uniformOutcome(problem, rungs, target, ipopt);
      const Outcome r = refinedOutcome(problem, target, ipopt);
      for (const auto& [method, o] : {std::pair<std::string, const Outcome&>{"uniform", u}, {"refined", r}})
        csv += name + "," + transcription + "," + num(target) + "," + method + "," + (o.reached ? "1" : "0") + "," +
               num(o.tolerance) + "," + std::to_string(o.intervals) + "," + std::to_string(o.nodes) + "," +
               std::to_string(o.passes) + "," + num(o.error) + "," + num(o.seconds) + "," + num(o.objective) + "\n";
      char ubuf[64] = "not reached", rbuf[80] = "not reached", ratio[32] = "-";
      if (u.reached)
        std::snprintf(ubuf, sizeof ubuf, "%5d %6d %9.2e %7.3f", u.intervals, u.nodes, u.error, u.seconds);
      if (r.reached)
        std::snprintf(rbuf, sizeof rbuf, "%7.0e %5d %6d %2d %9.2e %7.3f", r.tolerance, r.intervals, r.nodes, r.passes,
                      r.error, r.seconds);
      if (u.reached && r.reached) std::snprintf(ratio, sizeof ratio, "%.2f", u.seconds / r.seconds);
      std::printf("%-22s %-8.0e | %-34s | %-42s | %s\n", name.c_str(), target, ubuf, rbuf, ratio);
      std::fflush(stdout);
    }
  }
  try {  // whole or not at all (coopt/io/atomic_file.h)
    coopt::io::writeFileAtomically(out + "/time_to_accuracy.csv", csv);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt_time_to_accuracy: " << e.what() << "\n";
    return 1;
  }
  std::cout << "wrote " << out << "/time_to_accuracy.csv\n";
  return 0;
}
