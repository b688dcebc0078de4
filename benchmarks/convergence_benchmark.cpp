// coopt_convergence: accuracy versus step count, for every problem and transcription asked
// for (benchmarks/README.md). Writes OUT/convergence.csv (a row per solve) and
// OUT/orders.csv (the observed orders), and prints the orders; plot the CSV with
// benchmarks/plot_convergence.py.
//
//   coopt_convergence [--problems P...] [--transcriptions T...] [--intervals N...] [--out DIR] [--tol X]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "convergence_study.h"
#include "coopt/ipopt_solver.h"
#include "coopt/problem_registry.h"

namespace {

struct Column {
  std::string transcription;
  std::vector<coopt::LadderRung> rungs;
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// "4.00 (10-40)": the order and the meshes it was fitted on; "floor" if too few were
// above the solver's floor.
std::string order(const coopt::OrderFit& f) {
  if (std::isnan(f.order)) return "floor";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f (%d-%d)", f.order, f.from, f.to);
  return buf;
}

bool writeFile(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << text;
    if (!f.flush()) return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coopt_convergence: collocation accuracy versus step count"};
  std::vector<std::string> problems = {"brachistochrone", "mass_rail", "bat_perch"};
  std::vector<std::string> transcriptions = {"trapezoid", "hermite-simpson", "lgl4"};
  std::vector<int> intervals = {10, 20, 40, 80, 160, 320};
  std::string out = "results/convergence";
  coopt::IpoptOptions ipopt;
  double tol = 0.0;  // 0: per problem, see below
  // Ipopt relaxes bounds by 1e-8 relative while iterating, which lets a bang-bang input
  // overshoot its bound and shortens t_f by ~1e-8: a floor that hides the mesh's error.
  std::vector<std::string> raw = {"bound_relax_factor=0"};
  app.add_option("--problems", problems, "problems to study")->capture_default_str();
  app.add_option("--transcriptions", transcriptions, "transcriptions to compare")
      ->check(CLI::IsMember(coopt::transcriptionNames()))->capture_default_str();
  app.add_option("--intervals", intervals, "interval counts N")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--tol", tol,
                 "Ipopt tol (default: 1e-10 where a closed form is the reference, 1e-8 against the finest mesh)")
      ->check(CLI::PositiveNumber);
  app.add_option("--ipopt", raw, "Ipopt options NAME=VALUE (replace the default list)")
      ->allow_extra_args(false)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    for (const std::string& r : raw) ipopt.raw.push_back(coopt::parseRawOption(r));
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt_convergence: " << e.what() << "\n";
    return 2;
  }

  const coopt::ProblemRegistry registry = coopt::builtinProblems();
  for (const std::string& p : problems)
    if (!registry.find(p)) {
      std::cerr << "coopt_convergence: unknown problem '" << p << "'\n";
      return 2;
    }

  std::string csv =
      "problem,transcription,order,intervals,knots,nodes,status,iterations,wall_time_s,objective,reference,"
      "reference_kind,objective_error,resim_error,max_defect,max_interval_error,sum_interval_error,tol\n";
  std::string orders = "problem,transcription,theory,objective_order,resim_order,residual_order,reference\n";
  const auto field = [](const coopt::OrderFit& f) {
    return std::isnan(f.order) ? std::string("nan") : num(f.order);
  };
  std::printf("%-16s %-16s %6s %-18s %-18s %-18s reference\n", "problem", "transcription", "theory",
              "|J-J*|", "re-simulation", "residual");
  for (const std::string& name : problems) {
    const coopt::TrajectoryProblem problem = registry.find(name)->make();
    // Against a closed form the error is followed down to ~1e-11, so the solver must stop
    // below it. Against the finest mesh the reference itself is only good to its own
    // discretisation error (~1e-6 for the bat), where 1e-10 buys nothing and costs a
    // four times longer run (measured: 5.3 against 1.2 minutes for the bat).
    ipopt.tolerance = tol > 0 ? tol : (std::isnan(problem.exact_objective) ? 1e-8 : 1e-10);
    std::vector<Column> columns;
    for (const std::string& t : transcriptions) {
      std::fprintf(stderr, "%s / %s ...\n", name.c_str(), t.c_str());
      columns.push_back({t, coopt::runLadder(problem, coopt::parseTranscription(t), intervals, ipopt)});
    }
    // The reference: the closed form, or else the finest successful solve of the
    // highest-order transcription asked for.
    double reference = problem.exact_objective;
    std::string kind = "exact", label = problem.exact_objective_source;
    if (std::isnan(reference)) {
      kind = "finest";
      int best_order = -1, best_intervals = -1;
      for (const Column& c : columns) {
        const int o = coopt::theoreticalOrder(coopt::parseTranscription(c.transcription));
        for (const coopt::LadderRung& r : c.rungs)
          if (r.success && (o > best_order || (o == best_order && r.intervals > best_intervals))) {
            best_order = o;
            best_intervals = r.intervals;
            reference = r.objective;
            label = c.transcription + ", " + std::to_string(r.intervals) + " intervals";
          }
      }
    }
    for (const Column& c : columns) {
      const coopt::Transcription t = coopt::parseTranscription(c.transcription);
      std::vector<int> n;
      std::vector<double> ej, er, ei, fj, fr, fi;
      for (const coopt::LadderRung& r : c.rungs) {
        const double err = std::abs(r.objective - reference);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        n.push_back(r.intervals);
        ej.push_back(r.success ? err : nan);
        er.push_back(r.success ? r.resim_error : nan);
        ei.push_back(r.success ? r.max_interval_error : nan);
        // Floors below which the solver, not the mesh, sets the error. Ipopt's tol bounds
        // each row's scaled residual, so the objective's error from it grows with the node
        // count (measured on mass_rail, where lglN is exact: 2e-10 N / 10 at tol 1e-10);
        // the integrator's tolerance is 1e-11.
        fj.push_back(r.nodes * ipopt.tolerance * std::max(1.0, std::abs(reference)));
        fr.push_back(1e-9);
        fi.push_back(1e-8);
        csv += name + "," + c.transcription + "," + std::to_string(coopt::theoreticalOrder(t)) + "," +
               std::to_string(r.intervals) + "," + std::to_string(r.intervals + 1) + "," + std::to_string(r.nodes) +
               "," + r.status + "," + std::to_string(r.iterations) + "," + num(r.wall_time) + "," +
               num(r.objective) + "," + num(reference) + "," + kind + "," + num(err) + "," + num(r.resim_error) +
               "," + num(r.max_defect) + "," + num(r.max_interval_error) + "," + num(r.sum_interval_error) + "," +
               num(ipopt.tolerance) + "\n";
      }
      const coopt::OrderFit pj = coopt::observedOrder(n, ej, fj);
      const coopt::OrderFit pr = coopt::observedOrder(n, er, fr);
      const coopt::OrderFit pi = coopt::observedOrder(n, ei, fi);
      orders += name + "," + c.transcription + "," + std::to_string(coopt::theoreticalOrder(t)) + "," + field(pj) +
                "," + field(pr) + "," + field(pi) + "," + kind + "\n";
      std::printf("%-16s %-16s %6d %-18s %-18s %-18s %s\n", name.c_str(), c.transcription.c_str(),
                  coopt::theoreticalOrder(t), order(pj).c_str(), order(pr).c_str(), order(pi).c_str(),
                  label.c_str());
      std::fflush(stdout);
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !writeFile(out + "/convergence.csv", csv) || !writeFile(out + "/orders.csv", orders)) {
    std::cerr << "coopt_convergence: cannot write into " << out << (ec ? ": " + ec.message() : "") << "\n";
    return 1;
  }
  std::cout << "wrote " << out << "/convergence.csv and " << out << "/orders.csv\n";
  return 0;
}
