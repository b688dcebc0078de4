#include "outcome_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace coopt {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // the problem's parameter order, not the alphabet's

// A bound beyond a double's range (an unbounded parameter) is written as null.
Json bound(double b) { return std::isfinite(b) ? Json(b) : Json(nullptr); }

// Each section its own function, so a new one (sensitivities, say) is one more line below.
Json design(const SolutionRecord& r) {
  Json params = Json::object(), bounds = Json::object();
  for (size_t j = 0; j < r.param_names.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    params[r.param_names[j]] = i < r.trajectory.p.size() ? Json(r.trajectory.p(i)) : Json(nullptr);
    if (i < r.param_bounds.lower.size())
      bounds[r.param_names[j]] = {bound(r.param_bounds.lower(i)), bound(r.param_bounds.upper(i))};
  }
  return {{"params", params}, {"param_bounds", bounds}};
}

// dJ*/d(value) in SI objective units per SI unit of each value (coopt/design_sensitivity.h).
Json sensitivities(const SolutionRecord& r) {
  Json all = Json::array();
  for (const ParameterSensitivity& s : r.sensitivities)
    all.push_back({{"name", s.name}, {"kind", s.kind}, {"value", s.value}, {"unit", s.unit}, {"derivative", s.derivative}});
  return all;
}

// max over the nodes of |u| for each input: what a Pareto front's peak:<input> measures.
Json inputPeaks(const SolutionRecord& r) {
  Json peaks = Json::object();
  for (size_t i = 0; i < r.input_names.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    peaks[r.input_names[i]] = r.trajectory.numKnots() > 0 && c < r.trajectory.u.cols()
                                  ? Json(r.trajectory.u.col(c).cwiseAbs().maxCoeff())
                                  : Json(nullptr);
  }
  return peaks;
}

Json outcomeJson(const SolutionRecord& r, int exit_code, const Labels& labels) {
  Json j;
  j["problem"] = r.problem;
  j["status"] = r.status;
  j["exit_code"] = exit_code;
  j["verified"] = r.verified;
  j["objective"] = r.objective;
  j["objective_name"] = r.objective_name;
  j["objective_si_unit"] = r.objective_unit;
  j["objective_display_unit"] = r.objective_display_unit;
  j["objective_display_scale"] = r.objective_display_scale;
  j["final_time"] = r.trajectory.duration();
  j["iterations"] = r.iterations;
  j["wall_time"] = r.wall_time;
  j.update(design(r));
  j["param_unit"] = r.param_unit;
  j["param_display_scale"] = r.param_display_scale;
  j["headline_error"] = r.headline_error;
  j["sensitivities"] = sensitivities(r);
  j["input_peaks"] = inputPeaks(r);
  j["labels"] = Json(labels);
  return j;
}

}  // namespace

void writeOutcomeFile(const SolutionRecord& record, int exit_code, const Labels& labels, const std::string& directory) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw std::runtime_error("cannot create output directory " + directory + ": " + ec.message());
  const fs::path path = fs::path(directory) / "outcome.json";
  const fs::path tmp = fs::path(directory) / (".outcome.json." + std::to_string(::getpid()));
  {
    std::ofstream out(tmp);
    out << outcomeJson(record, exit_code, labels).dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

}  // namespace coopt
