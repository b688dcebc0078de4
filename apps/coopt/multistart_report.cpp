#include "multistart_report.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "coopt/io/atomic_file.h"
#include "plot_runner.h"

namespace coopt {
namespace {

using io::RunOutcome;
using study::ClusterTolerance;
using study::Optimum;

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

struct StatusCounts {
  int solved = 0, failed = 0, unverified = 0;
};

StatusCounts countStatuses(const std::vector<RunOutcome>& starts) {
  StatusCounts c;
  for (const RunOutcome& s : starts) {
    if (s.exit_code == 0) ++c.solved;
    else if (s.exit_code == 3) ++c.unverified;
    else ++c.failed;
  }
  return c;
}

std::string designText(const Eigen::VectorXd& p, double scale) {
  std::string text;
  for (Eigen::Index j = 0; j < p.size(); ++j) text += (j ? ", " : "") + format("%.4f", p(j) * scale);
  return text;
}

void printTable(std::ostream& out, const std::vector<RunOutcome>& starts, const std::vector<Optimum>& optima,
                const StatusCounts& c, int missing) {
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

Json toJson(const std::vector<RunOutcome>& starts, const std::vector<Optimum>& optima, const StatusCounts& c,
            int missing, const ClusterTolerance& tol, int best) {
  const study::ProblemIdentity& first = starts.front().run.problem;
  std::vector<int> optimum_of(starts.size(), -1);
  Json list = Json::array();
  for (size_t k = 0; k < optima.size(); ++k) {
    Json members = Json::array();
    for (const int i : optima[k].members) {
      optimum_of[i] = static_cast<int>(k);
      members.push_back(i);
    }
    const Eigen::VectorXd& p = optima[k].params;
    list.push_back({{"objective", optima[k].objective},
                    {"params", std::vector<double>(p.data(), p.data() + p.size())},
                    {"starts", members},
                    {"verified", optima[k].verified},
                    {"best_verified_start", optima[k].best_verified >= 0 ? Json(optima[k].best_verified) : Json()}});
  }
  Json runs = Json::array();
  for (size_t i = 0; i < starts.size(); ++i) {
    const RunOutcome& s = starts[i];
    const study::RunSummary& r = s.run;
    runs.push_back({{"dir", s.dir}, {"labels", Json(s.labels)}, {"status", statusName(r.solver.status)},
                    {"exit_code", s.exit_code}, {"verified", r.verified}, {"objective", r.solver.objective},
                    {"final_time", r.final_time}, {"iterations", r.solver.iterations}, {"wall_time", r.solver.wall_time},
                    {"params", std::vector<double>(r.params.data(), r.params.data() + r.params.size())},
                    {"optimum", optimum_of[i] >= 0 ? Json(optimum_of[i]) : Json()}});
  }
  Json j;
  j["study"] = "multistart";
  j["problem"] = first.name;
  j["objective_display_unit"] = first.objective_display_unit;
  j["objective_display_scale"] = first.objective_display_scale;
  j["param_names"] = first.param_names;
  j["param_unit"] = first.param_unit;
  j["param_display_scale"] = first.param_display_scale;
  j["tolerance"] = {{"objective", tol.objective}, {"design", tol.design}};
  j["status_counts"] = {{"solved", c.solved}, {"failed", c.failed}, {"unverified", c.unverified}, {"without_outcome", missing}};
  j["best_start"] = best >= 0 ? Json(best) : Json();
  j["optima"] = list;
  j["starts"] = runs;
  return j;
}

}  // namespace

int reportMultistart(const std::vector<RunOutcome>& starts, int missing, const std::string& out, std::ostream& table,
                     const ClusterTolerance& tolerance) {
  if (starts.empty()) throw std::runtime_error("no start wrote an outcome.json");
  std::vector<study::RunSummary> runs;
  for (const RunOutcome& s : starts) runs.push_back(s.run);
  const std::vector<Optimum> optima = study::clusterOptima(runs, tolerance);
  const StatusCounts counts = countStatuses(starts);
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
  io::writeFileAtomically((fs::path(out) / "multistart.json").string(),
                          toJson(starts, optima, counts, missing, tolerance, best).dump(2) + "\n");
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
