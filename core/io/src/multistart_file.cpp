#include "coopt/io/multistart_file.h"

#include <nlohmann/json.hpp>

#include "coopt/io/atomic_file.h"

namespace coopt::io {
namespace {

using Json = nlohmann::ordered_json;
using study::ClusterTolerance;
using study::Optimum;

Json toJson(const std::vector<RunOutcome>& starts, const std::vector<Optimum>& optima, const StartCounts& c,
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

StartCounts countStarts(const std::vector<RunOutcome>& starts) {
  StartCounts c;
  for (const RunOutcome& s : starts) {
    if (s.exit_code == 0) ++c.solved;
    else if (s.exit_code == 3) ++c.unverified;
    else ++c.failed;
  }
  return c;
}

void writeMultistartFile(const std::string& path, const std::vector<RunOutcome>& starts,
                         const std::vector<Optimum>& optima, const StartCounts& counts, int missing,
                         const ClusterTolerance& tolerance, int best) {
  if (starts.empty()) throw std::runtime_error("no start to write to " + path);
  writeFileAtomically(path, toJson(starts, optima, counts, missing, tolerance, best).dump(2) + "\n");
}

}  // namespace coopt::io
