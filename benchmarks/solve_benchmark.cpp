// coopt_solve_benchmark: whole solves of one problem from its default guess, repeated, with
// the medians of what each costs (benchmarks/README.md). For each formulation, Hessian,
// scaling and mesh asked for: iterations, t_f, set-up time (building the NLP), solve time, and how much
// of the solve is our evaluations rather than Ipopt's own work. With several meshes it fits
// the exponent b of solve time ~ K^b (least squares on the logs). Also writes a CSV.
//
//   coopt_solve_benchmark [--problem bat_perch] [--intervals 80 ...] [--hessian exact ...]
//                         [--formulation shared ...] [--scaling auto ...] [--runs 5] [--threads N] [--csv FILE]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "coopt/phase_collocation.h"
#include "coopt/ipopt_solver.h"
#include "builtin_problems.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Row {
  std::string formulation, hessian, scaling, status;
  int intervals = 0, iterations = 0;
  double objective = 0, setup = 0, solve = 0, evaluations = 0, solve_min = 0, solve_max = 0;
};

Row measure(const coopt::TrajectoryProblem& problem, const std::string& formulation,
            const std::string& hessian, const std::string& scaling, int intervals, int runs, int threads,
            coopt::IpoptOptions ipopt) {
  coopt::CollocationOptions options = problem.defaults;
  options.knots = intervals + 1;
  options.formulation = coopt::parseFormulation(formulation);
  ipopt.hessian_approximation = hessian;
  ipopt.scaling = scaling;
  Row row{formulation, hessian, scaling, "", intervals};
  std::vector<double> setup, solve, evaluations;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    coopt::PhaseCollocation nlp(problem, options);
    nlp.setThreads(threads);
    setup.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const coopt::SolverResult result = coopt::IpoptSolver(ipopt).solve(nlp);
    solve.push_back(result.wall_time);
    evaluations.push_back(result.evaluation_time);
    row.iterations = result.iterations;  // deterministic: the same in every run
    row.objective = result.objective;
    row.status = coopt::statusName(result.status);
  }
  row.setup = median(setup);
  row.solve = median(solve);
  row.evaluations = median(evaluations);
  row.solve_min = *std::min_element(solve.begin(), solve.end());
  row.solve_max = *std::max_element(solve.begin(), solve.end());
  return row;
}

// Least-squares slope of log(solve) against log(K) over the rows given.
double fittedExponent(const std::vector<Row>& rows) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const Row& r : rows) {
    const double x = std::log(r.intervals), y = std::log(r.solve);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double n = static_cast<double>(rows.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coopt_solve_benchmark: whole solves, repeated, with the medians"};
  std::string problem_name = "bat_perch", csv;
  std::vector<int> intervals = {80};
  std::vector<std::string> hessians = {"exact", "limited-memory"}, formulations = {"shared"},
                           scalings = {coopt::IpoptOptions{}.scaling};
  std::vector<std::string> raw_options;
  int runs = 5, threads = 0;
  app.add_option("--problem", problem_name, "a built-in problem")->capture_default_str();
  app.add_option("--intervals", intervals, "meshes K (knots K + 1)")->capture_default_str();
  app.add_option("--hessian", hessians, "exact and/or limited-memory")->capture_default_str();
  app.add_option("--formulation", formulations, "shared and/or augmented")->capture_default_str();
  app.add_option("--scaling", scalings, "auto, gradient-based and/or off")->capture_default_str();
  app.add_option("--runs", runs, "solves per case; medians are reported")->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "evaluation threads, as coopt solve --threads (0: the hardware's)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--csv", csv, "also write the table to this file");
  app.add_option("--ipopt", raw_options, "NAME=VALUE: any Ipopt option, for every case");
  CLI11_PARSE(app, argc, argv);

  try {
    coopt::IpoptOptions ipopt;
    for (const std::string& o : raw_options) ipopt.raw.push_back(coopt::parseRawOption(o));
    const coopt::ProblemEntry* entry = coopt::builtinProblems().find(problem_name);
    if (!entry) throw std::invalid_argument("unknown problem '" + problem_name + "'");
    const coopt::TrajectoryProblem problem = entry->make();
    std::vector<Row> rows;
    std::printf("%-10s %-15s %-14s %5s %6s %12s %10s %10s %16s %8s  %s\n", "params", "hessian", "scaling", "K",
                "iter", "objective", "setup ms", "solve s", "(min-max)", "ours %", "status");
    for (const std::string& f : formulations)
      for (const std::string& h : hessians)
        for (const std::string& s : scalings)
          for (int k : intervals) {
            const Row r = measure(problem, f, h, s, k, runs, threads, ipopt);
            rows.push_back(r);
            std::printf("%-10s %-15s %-14s %5d %6d %12.7g %10.2f %10.3f %7.3f-%-8.3f %8.1f  %s\n", f.c_str(),
                        h.c_str(), s.c_str(), k, r.iterations, r.objective, 1e3 * r.setup, r.solve, r.solve_min,
                        r.solve_max, 100.0 * r.evaluations / r.solve, r.status.c_str());
            std::fflush(stdout);
          }
    if (intervals.size() > 1)
      for (const std::string& f : formulations)
        for (const std::string& h : hessians)
          for (const std::string& s : scalings) {
            std::vector<Row> sel;
            std::copy_if(rows.begin(), rows.end(), std::back_inserter(sel), [&](const Row& r) {
              return r.formulation == f && r.hessian == h && r.scaling == s;
            });
            std::printf("solve time ~ K^%.2f (%s, %s, %s scaling, K = %d to %d)\n", fittedExponent(sel), f.c_str(),
                        h.c_str(), s.c_str(), intervals.front(), intervals.back());
          }
    if (!csv.empty()) {
      std::ofstream out(csv);
      out << "formulation,hessian,scaling,intervals,iterations,objective,setup_s,solve_s,solve_min_s,solve_max_s,"
             "evaluation_s,status\n";
      for (const Row& r : rows)
        out << r.formulation << ',' << r.hessian << ',' << r.scaling << ',' << r.intervals << ',' << r.iterations << ','
            << r.objective << ',' << r.setup << ',' << r.solve << ',' << r.solve_min << ',' << r.solve_max << ','
            << r.evaluations << ',' << r.status << '\n';
      if (!out) throw std::runtime_error("could not write " + csv);
    }
  } catch (const std::exception& e) {
    std::cerr << "coopt_solve_benchmark: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
