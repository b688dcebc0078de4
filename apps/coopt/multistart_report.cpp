#include "multistart_report.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "coopt/io/atomic_file.h"
#include "coopt/io/multistart_file.h"
#include "plot_runner.h"

namespace coopt {
namespace {

using io::RunOutcome;
using study::ClusterTolerance;
using study::Optimum;

namespace fs = std::filesystem;

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string designText(const Eigen::VectorXd& p, double scale) {
  std::string text;
  for (Eigen::Index j = 0; j < p.size(); ++j) text += (j ? ", " : "") + format("%.4f", p(j) * scale);
  return text;
}

void printTable(std::ostream& out, const std::vector<RunOutcome>& starts, const std::vector<Optimum>& optima,
                const io::StartCounts& c, int missing) {
  const study::ProblemIdentity& first = starts.front().run.problem;
  out << "multi-start   " << first.name << ": " << starts.size() + missing << " starts, " << c.solved
      << " solved, " << c.failed << " failed, " << c.unverified << " unverified";
  if (missing) out << ", " << missing << " without an outcome (bad input; see their log.txt)";
  out << "\n  " << optima.size() << " distinct local " << (optima.size() == 1 ? "optimum" : "optima") << ":\n";
  std::string names;
  for (size_t j = 0; j < first.param_names.size(); ++j) names += (j ? ", " : "") + first.param_names[j];
  const std::string unit = first.objective_display_unit.empty() ? "" : " [" + first.objective_display_unit + "]";
  const std::string param_unit = first.param_unit.empty() ? "" : " [" + first.param_unit + "]";
  char header[160];
  std::snprintf(header, sizeof header, "  %-16s %6s %9s  %s%s\n", ("objective" + unit).c_str(), "starts", "verified",
                names.c_str(), param_unit.c_str());
  out << header;
  for (const Optimum& o : optima) {
    char row[64];
    std::snprintf(row, sizeof row, "  %-16s %6zu %9d  ", format("%.7g", o.objective * first.objective_display_scale).c_str(),
                  o.members.size(), o.verified);
    out << row << designText(o.params, first.param_display_scale) << "\n";
  }
}

}  // namespace

int reportMultistart(const std::vector<RunOutcome>& starts, int missing, const std::string& out, std::ostream& table,
                     const ClusterTolerance& tolerance) {
  if (starts.empty()) throw std::runtime_error("no start wrote an outcome.json");
  std::vector<study::RunSummary> runs;
  for (const RunOutcome& s : starts) runs.push_back(s.run);
  const std::vector<Optimum> optima = study::clusterOptima(runs, tolerance);
  const io::StartCounts counts = io::countStarts(starts);
  int best = -1;
  for (const Optimum& o : optima)
    if (o.best_verified >= 0) {
      best = o.best_verified;
      break;
    }
  printTable(table, starts, optima, counts, missing);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw std::runtime_error("cannot create output directory " + out + ": " + ec.message());
  io::writeMultistartFile((fs::path(out) / "multistart.json").string(), starts, optima, counts, missing, tolerance,
                          best);
  table << "wrote         " << out << "/multistart.json\n";
  if (best < 0) {
    std::cerr << "coopt: no start was solved and verified; " << out << "/solution.json left unchanged\n";
  } else {
    for (const char* file : {"solution.json", "trajectory.csv"})
      io::copyFileAtomically((fs::path(starts[best].dir) / file).string(), (fs::path(out) / file).string());
    const RunOutcome& b = starts[best];
    const study::ProblemIdentity& id = b.run.problem;
    table << "best          " << b.dir << " (objective " << format("%.7g", b.run.solver.objective * id.objective_display_scale)
          << (id.objective_display_unit.empty() ? "" : " " + id.objective_display_unit) << "), copied to " << out << "/solution.json, " << out << "/trajectory.csv\n";
  }
  if (runMultistartPlot(out) != 0) {
    std::cerr << "coopt: the multi-start is written, but its figure could not be made\n";
    return best < 0 ? 1 : 4;
  }
  table << "wrote         " << out << "/multistart.png\n";
  return best < 0 ? 1 : 0;
}

}  // namespace coopt
