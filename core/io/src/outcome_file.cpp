#include "coopt/io/outcome_file.h"

#include "coopt/io/atomic_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace coopt::io {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // the problem's parameter order, not the alphabet's

// A bound beyond a double's range (an unbounded parameter) is written as null.
Json bound(double b) { return std::isfinite(b) ? Json(b) : Json(nullptr); }

// NaN (no value) is null.
Json number(double v) { return std::isnan(v) ? Json(nullptr) : Json(v); }

// Each section its own function, so a new one is one more line below.
Json design(const study::RunSummary& r) {
  Json params = Json::object(), bounds = Json::object();
  const study::ProblemIdentity& id = r.problem;
  for (size_t j = 0; j < id.param_names.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    params[id.param_names[j]] = i < r.params.size() && !std::isnan(r.params(i)) ? Json(r.params(i)) : Json(nullptr);
    if (i < id.param_bounds.lower.size())
      bounds[id.param_names[j]] = {bound(id.param_bounds.lower(i)), bound(id.param_bounds.upper(i))};
  }
  return {{"params", params}, {"param_bounds", bounds}};
}

// dJ*/d(value) in SI objective units per SI unit of each value (coopt/design_sensitivity.h).
Json sensitivities(const study::RunSummary& r) {
  Json all = Json::array();
  for (const ParameterSensitivity& s : r.sensitivities)
    all.push_back({{"name", s.name}, {"kind", s.kind}, {"value", s.value}, {"unit", s.unit}, {"derivative", s.derivative}});
  return all;
}

// Each named constraint's figure (coopt/design_sensitivity.h, ConstraintSensitivity); a
// bound of 1e20 or more (none) is null.
Json termBound(double b) { return std::abs(b) < 1e19 ? Json(b) : Json(nullptr); }

Json constraints(const study::RunSummary& r) {
  Json all = Json::array();
  for (const ConstraintSensitivity& c : r.constraints)
    all.push_back({{"name", c.name}, {"kind", c.kind}, {"output", c.output}, {"value", c.value},
                   {"lower", termBound(c.lower)}, {"upper", termBound(c.upper)}, {"active", c.active},
                   {"active_nodes", c.active_nodes}, {"derivative", c.derivative}, {"unit", c.unit}});
  return all;
}

// Each cost term's weight and unweighted value (null before convergence).
Json costTerms(const study::RunSummary& r) {
  Json all = Json::array();
  const auto& terms = r.problem.cost_terms;
  for (size_t i = 0; i < terms.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    all.push_back({{"name", terms[i].name}, {"weight", terms[i].weight},
                   {"value", k < r.cost_values.size() ? number(r.cost_values(k)) : Json(nullptr)}});
  }
  return all;
}

// max over the nodes of |u| for each input, in the problem's input order: what a Pareto
// front's peak:<input> measures.
Json inputPeaks(const study::RunSummary& r) {
  Json peaks = Json::object();
  for (const std::string& name : r.problem.input_names) {
    const auto it = r.input_peaks.find(name);
    peaks[name] = it != r.input_peaks.end() && !std::isnan(it->second) ? Json(it->second) : Json(nullptr);
  }
  return peaks;
}

Json outcomeJson(const study::RunSummary& r, int exit_code, const Labels& labels) {
  const study::ProblemIdentity& id = r.problem;
  Json j;
  j["problem"] = id.name;
  j["status"] = statusName(r.solver.status);
  j["exit_code"] = exit_code;
  j["verified"] = r.verified;
  j["objective"] = number(r.solver.objective);
  j["objective_name"] = id.objective_name;
  j["objective_si_unit"] = id.objective_unit;
  j["objective_display_unit"] = id.objective_display_unit;
  j["objective_display_scale"] = id.objective_display_scale;
  j["final_time"] = number(r.final_time);
  j["iterations"] = r.solver.iterations;
  j["wall_time"] = r.solver.wall_time;
  j.update(design(r));
  j["param_unit"] = id.param_unit;
  j["param_display_scale"] = id.param_display_scale;
  j["headline_error"] = number(r.headline_error);
  j["sensitivities"] = sensitivities(r);
  j["input_peaks"] = inputPeaks(r);
  j["constraints"] = constraints(r);
  j["cost_terms"] = costTerms(r);
  j["labels"] = Json(labels);
  return j;
}

}  // namespace

void writeOutcomeFile(const study::RunSummary& run, int exit_code, const Labels& labels, const std::string& directory) {
  makeOutputDirectory(directory);
  writeFileAtomically((fs::path(directory) / "outcome.json").string(), outcomeJson(run, exit_code, labels).dump(2) + "\n");
}

int solveExitCode(const study::SolveReport& r) {
  if (r.solver.status == SolverStatus::kInterrupted) return 130;
  const auto wrong = [](const std::optional<DerivativeCheck>& check) { return check && !check->passed(); };
  if (wrong(r.derivatives_at_start) || wrong(r.derivatives_at_solution) || !r.solver.converged()) return 1;
  return r.verified ? 0 : 3;
}

}  // namespace coopt::io
