// coopt_convergence: accuracy versus step count, for every problem and transcription asked
// for (benchmarks/README.md). Writes OUT/convergence.csv (a row per solve) and
// OUT/orders.csv (the observed orders), and prints the orders; plot the CSV with
// benchmarks/plot_convergence.py.
//
//   coopt_convergence [--problems P...] [--transcriptions T...] [--intervals N...] [--out DIR] [--tol X]
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "coopt/io/atomic_file.h"
#include "coopt/study/mesh_ladder.h"
#include "coopt/ipopt_solver.h"
#include "builtin_problems.h"

namespace {

struct Column {
  std::string transcription;
  std::vector<coopt::study::LadderRung> rungs;
};

struct Reference {
  double objective;
  std::string kind, label;  // "exact" or "finest"; where it comes from
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// "4.00 (10-40)": the order and the meshes it was fitted on; "floor" if too few were
// above the solver's floor.
std::string order(const coopt::study::OrderFit& f) {
  if (std::isnan(f.order)) return "floor";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f (%d-%d)", f.order, f.from, f.to);
  return buf;
}

// The closed form, or else the finest solve on the branch of the highest-order transcription.
Reference findReference(const coopt::TrajectoryProblem& problem, const std::vector<Column>& columns) {
  if (problem.reference.kind == coopt::ReferenceKind::kExact)
    return {problem.reference.value, "exact", problem.reference.source};
  Reference ref{std::numeric_limits<double>::quiet_NaN(), "finest", "no solve succeeded"};
  int best_order = -1, best_intervals = -1;
  for (const Column& c : columns) {
    const int o = coopt::theoreticalOrder(coopt::parseTranscription(c.transcription));
    for (const coopt::study::LadderRung& r : c.rungs)
      if (r.on_branch && (o > best_order || (o == best_order && r.intervals > best_intervals))) {
        best_order = o;
        best_intervals = r.intervals;
        ref.objective = r.objective;
        ref.label = c.transcription + ", " + std::to_string(r.intervals) + " intervals";
      }
  }
  return ref;
}

struct Fits {
  coopt::study::OrderFit objective, resim, residual;
};

// Orders of the three errors of one column. Below the floors the solver, not the mesh,
// sets the error: Ipopt's tol bounds each row's scaled residual, so the objective's share
// can grow with the node count (on mass_rail, where lglN is exact, 2e-11 per interval at
// tol 1e-10: about nodes x tol / 10); re-simulation and residual errors stall between
// 1e-10 and 1e-8 (the integrator's rtol is 1e-11, but the free node inputs of lglN are
// only as exact as the solver leaves them), so both are fitted above 1e-8.
Fits fitOrders(const Column& c, const Reference& ref, double tol) {
  std::vector<int> n;
  std::vector<double> ej, er, ei, fj;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const coopt::study::LadderRung& r : c.rungs) {
    n.push_back(r.intervals);
    ej.push_back(r.on_branch ? std::abs(r.objective - ref.objective) : nan);
    er.push_back(r.on_branch ? r.resim_error : nan);
    ei.push_back(r.on_branch ? r.max_interval_error : nan);
    fj.push_back(0.1 * r.nodes * tol * std::max(1.0, std::abs(ref.objective)));
  }
  return {coopt::study::observedOrder(n, ej, fj), coopt::study::observedOrder(n, er, std::vector<double>(n.size(), 1e-8)),
          coopt::study::observedOrder(n, ei, std::vector<double>(n.size(), 1e-8))};
}

std::string csvRows(const std::string& problem, const Column& c, const Reference& ref, double tol) {
  const int theory = coopt::theoreticalOrder(coopt::parseTranscription(c.transcription));
  std::string rows;
  for (const coopt::study::LadderRung& r : c.rungs)
    rows += problem + "," + c.transcription + "," + std::to_string(theory) + "," + std::to_string(r.intervals) + "," +
            std::to_string(r.intervals + 1) + "," + std::to_string(r.nodes) + "," + r.status + "," +
            std::to_string(r.iterations) + "," + num(r.wall_time) + "," + num(r.objective) + "," +
            num(ref.objective) + "," + ref.kind + "," + num(std::abs(r.objective - ref.objective)) + "," +
            num(r.resim_error) + "," + num(r.max_defect) + "," + num(r.max_interval_error) + "," +
            num(r.sum_interval_error) + "," + num(tol) + "," + (r.on_branch ? "1" : "0") + "," +
            (r.warm_started ? "1" : "0") + "\n";
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coopt_convergence: collocation accuracy versus step count"};
  std::vector<std::string> problems = {"brachistochrone", "mass_rail", "bat_perch"};
  // lgl5 is left out by default: on the bat at 320 intervals it alone takes 4 to 8 minutes.
  std::vector<std::string> transcriptions = {"trapezoid", "hermite-simpson", "lgl3", "lgl4"};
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
      "reference_kind,objective_error,resim_error,max_defect,max_interval_error,sum_interval_error,tol,on_branch,"
      "warm_started\n";
  std::string orders = "problem,transcription,theory,objective_order,resim_order,residual_order,reference\n";
  const auto field = [](const coopt::study::OrderFit& f) {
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
    ipopt.tolerance = tol > 0 ? tol : (problem.reference.kind != coopt::ReferenceKind::kExact ? 1e-8 : 1e-10);
    std::vector<Column> columns;
    for (const std::string& t : transcriptions) {
      std::fprintf(stderr, "%s / %s ...\n", name.c_str(), t.c_str());
      columns.push_back({t, coopt::study::runLadder(problem, coopt::parseTranscription(t), intervals, ipopt)});
    }
    const Reference ref = findReference(problem, columns);
    for (const Column& c : columns) {
      const Fits f = fitOrders(c, ref, ipopt.tolerance);
      csv += csvRows(name, c, ref, ipopt.tolerance);
      const std::string theory = std::to_string(coopt::theoreticalOrder(coopt::parseTranscription(c.transcription)));
      orders += name + "," + c.transcription + "," + theory + "," + field(f.objective) + "," + field(f.resim) + "," +
                field(f.residual) + "," + ref.kind + "\n";
      std::printf("%-16s %-16s %6s %-18s %-18s %-18s %s\n", name.c_str(), c.transcription.c_str(), theory.c_str(),
                  order(f.objective).c_str(), order(f.resim).c_str(), order(f.residual).c_str(), ref.label.c_str());
      std::fflush(stdout);
    }
  }
  try {  // each file whole or not at all (coopt/io/atomic_file.h)
    coopt::io::writeFileAtomically(out + "/convergence.csv", csv);
    coopt::io::writeFileAtomically(out + "/orders.csv", orders);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt_convergence: " << e.what() << "\n";
    return 1;
  }
  std::cout << "wrote " << out << "/convergence.csv and " << out << "/orders.csv\n";
  return 0;
}
