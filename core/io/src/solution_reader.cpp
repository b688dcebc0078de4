#include "coopt/io/solution_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "json_file.h"

namespace coopt::io {
namespace {

using nlohmann::json;
using detail::field;
using detail::refuse;

double number(const json& v, const std::string& what, const std::string& path) {
  if (!v.is_number()) refuse(path, what + " is not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) refuse(path, what + " is not finite");
  return d;
}

Eigen::VectorXd vector(const json& v, Eigen::Index size, const std::string& what, const std::string& path) {
  if (!v.is_array() || (size >= 0 && static_cast<Eigen::Index>(v.size()) != size))
    refuse(path, what + " must be an array" + (size >= 0 ? " of " + std::to_string(size) + " numbers" : ""));
  Eigen::VectorXd out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out(i) = number(v[i], what + "[" + std::to_string(i) + "]", path);
  return out;
}

void expectNames(const json& j, const char* key, const std::vector<std::string>& names, const std::string& path) {
  const json& v = field(j, key, path);
  if (!v.is_array() || v.size() != names.size()) refuse(path, std::string(key) + " do not match the problem's");
  for (size_t i = 0; i < names.size(); ++i)
    if (!v[i].is_string() || v[i].get<std::string>() != names[i])
      refuse(path, std::string(key) + "[" + std::to_string(i) + "] is not \"" + names[i] + "\"");
}

int count(const json& v, const std::string& what, const std::string& path) {
  const double d = number(v, what, path);
  if (d < 0.0 || d > 1e9 || d != std::floor(d)) refuse(path, what + " is not a count");
  return static_cast<int>(d);
}

std::string text(const json& v, const std::string& what, const std::string& path) {
  if (!v.is_string()) refuse(path, what + " is not a string");
  return v.get<std::string>();
}

// The "multipliers" section (solution_files.cpp writes it): the layout, then a multiplier
// per constraint and two per variable.
study::SolutionMultipliers multipliersOf(const json& m, const std::string& path, const TrajectoryProblem& problem) {
  const json& l = field(m, "layout", path);
  study::NlpLayout layout;
  layout.problem = problem.name;
  layout.variables = count(field(l, "variables", path), "multipliers.layout.variables", path);
  layout.constraints = count(field(l, "constraints", path), "multipliers.layout.constraints", path);
  CollocationOptions& c = layout.collocation;
  c.knots = count(field(l, "knots", path), "multipliers.layout.knots", path);
  try {
    c.transcription = parseTranscription(text(field(l, "transcription", path), "multipliers.layout.transcription", path));
    c.formulation = parseFormulation(text(field(l, "formulation", path), "multipliers.layout.formulation", path));
    c.time_steps = parseTimeSteps(text(field(l, "time_steps", path), "multipliers.layout.time_steps", path));
    c.quadrature = parseQuadrature(text(field(l, "quadrature", path), "multipliers.layout.quadrature", path));
  } catch (const std::invalid_argument& e) {
    refuse(path, std::string("multipliers.layout: ") + e.what());
  }
  const json& midpoints = field(l, "bound_midpoints", path);
  if (!midpoints.is_boolean()) refuse(path, "multipliers.layout.bound_midpoints is not true or false");
  c.bound_midpoints = midpoints.get<bool>();
  const Eigen::VectorXd mesh = vector(field(l, "mesh", path), -1, "multipliers.layout.mesh", path);
  c.mesh.assign(mesh.data(), mesh.data() + mesh.size());
  study::SolutionMultipliers out{layout, {}};
  out.values.constraints = vector(field(m, "constraints", path), layout.constraints, "multipliers.constraints", path);
  out.values.lower = vector(field(m, "lower_bounds", path), layout.variables, "multipliers.lower_bounds", path);
  out.values.upper = vector(field(m, "upper_bounds", path), layout.variables, "multipliers.upper_bounds", path);
  return out;
}

Trajectory trajectoryOf(const json& j, const std::string& path, const TrajectoryProblem& problem) {
  const json& name = field(j, "problem", path);
  if (!name.is_string()) refuse(path, "\"problem\" is not a string");
  if (name.get<std::string>() != problem.name)
    refuse(path, "is a solution of '" + name.get<std::string>() + "', not of '" + problem.name + "'");
  const Plant& plant = *problem.plant;
  expectNames(j, "state_names", plant.stateNames(), path);
  expectNames(j, "input_names", plant.inputNames(), path);
  expectNames(j, "param_names", plant.paramNames(), path);

  Trajectory tr;
  tr.t = vector(field(j, "t", path), -1, "t", path);
  const Eigen::Index rows = tr.t.size();
  if (rows < 2) refuse(path, "t needs at least 2 entries");
  for (Eigen::Index k = 1; k < rows; ++k)
    if (tr.t(k) < tr.t(k - 1)) refuse(path, "t decreases at entry " + std::to_string(k));
  if (!(tr.duration() > 0.0)) refuse(path, "t spans no time");
  const json& x = field(j, "x", path);
  const json& u = field(j, "u", path);
  if (!x.is_array() || static_cast<Eigen::Index>(x.size()) != rows) refuse(path, "x needs a row per entry of t");
  if (!u.is_array() || static_cast<Eigen::Index>(u.size()) != rows) refuse(path, "u needs a row per entry of t");
  tr.x.resize(rows, plant.numStates());
  tr.u.resize(rows, plant.numInputs());
  for (Eigen::Index k = 0; k < rows; ++k) {
    const std::string at = "[" + std::to_string(k) + "]";
    tr.x.row(k) = vector(x[k], plant.numStates(), "x" + at, path).transpose();
    tr.u.row(k) = vector(u[k], plant.numInputs(), "u" + at, path).transpose();
  }
  tr.p = vector(field(j, "params", path), plant.numParams(), "params", path);
  return tr;
}

}  // namespace

Trajectory readSolutionTrajectory(const std::string& path, const TrajectoryProblem& problem) {
  return parseSolutionTrajectory(detail::fileText(path), path, problem);
}

Trajectory parseSolutionTrajectory(const std::string& text, const std::string& path,
                                   const TrajectoryProblem& problem) {
  return trajectoryOf(detail::parsedJson(text, path), path, problem);
}

study::WarmPoint readSolution(const std::string& path, const TrajectoryProblem& problem) {
  return parseSolution(detail::fileText(path), path, problem);
}

study::WarmPoint parseSolution(const std::string& text, const std::string& path, const TrajectoryProblem& problem) {
  const json j = detail::parsedJson(text, path);
  study::WarmPoint w{trajectoryOf(j, path, problem), std::nullopt};
  if (j.contains("multipliers")) w.multipliers = multipliersOf(j.at("multipliers"), path, problem);
  return w;
}

}  // namespace coopt::io
