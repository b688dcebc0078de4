#include "coopt/solution_files.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace coopt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json rows(const Eigen::MatrixXd& m) {
  json out = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(row);
  }
  return out;
}

json vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

json frames(const std::vector<DrawingFrame>& frames) {
  json out = json::array();
  for (const DrawingFrame& f : frames) {
    json bodies = json::array();
    for (const Body& b : f.bodies) {
      json points = json::array();
      for (const Eigen::Vector2d& q : b.points) points.push_back({q(0), q(1)});
      bodies.push_back({{"name", b.name}, {"filled", b.filled}, {"points", points}});
    }
    out.push_back({{"t", f.t}, {"bodies", bodies}});
  }
  return out;
}

// Each figure with the unit it is in, e.g. "s/kg" (coopt/design_sensitivity.h).
json sensitivitiesJson(const SolutionRecord& s) {
  json out = json::array();
  for (const ParameterSensitivity& p : s.sensitivities)
    out.push_back({{"name", p.name},
                   {"kind", p.kind},
                   {"value", p.value},
                   {"unit", p.unit},
                   {"derivative", p.derivative},
                   {"derivative_unit", (s.objective_unit.empty() ? "1" : s.objective_unit) + "/" +
                                           (p.unit.empty() ? "1" : p.unit)}});
  return out;
}

json toJson(const SolutionRecord& s) {
  json j;
  j["problem"] = s.problem;
  j["status"] = s.status;
  j["final_time"] = s.trajectory.duration();
  j["objective"] = s.objective;
  j["state_names"] = s.state_names;
  j["input_names"] = s.input_names;
  j["param_names"] = s.param_names;
  j["params"] = vec(s.trajectory.p);
  j["param_spread"] = vec(s.param_spread);
  j["t"] = vec(s.trajectory.t);
  j["x"] = rows(s.trajectory.x);
  j["u"] = rows(s.trajectory.u);
  j["collocation"] = {{"knots", s.options.knots},
                      {"nodes", s.trajectory.numKnots()},
                      {"transcription", toString(s.options.transcription)},
                      {"formulation", toString(s.options.formulation)},
                      {"time_steps", toString(s.options.time_steps)},
                      {"quadrature", toString(s.options.quadrature)}};
  j["solver"] = {{"iterations", s.iterations},
                 {"objective_evaluations", s.objective_evaluations},
                 {"gradient_evaluations", s.gradient_evaluations},
                 {"constraint_evaluations", s.constraint_evaluations},
                 {"jacobian_evaluations", s.jacobian_evaluations},
                 {"hessian_evaluations", s.hessian_evaluations},
                 {"hessian_approximation", s.hessian_approximation},
                 {"scaling", s.scaling}};
  // The one field that differs between two runs of the same command; everything else is
  // reproducible to the bit (tests/apps/cli_test.cmake checks it).
  j["timing"] = {{"wall_time", s.wall_time}};
  j["max_defect"] = s.max_defect;
  j["residual_error"] = {{"per_interval", s.residual.per_interval},
                         {"max", s.residual.max},
                         {"sum", s.residual.sum},
                         {"definition", "max over states of the integral of |x' - f(x, u, alpha)| over the "
                                        "interval, divided by the state's range over the nodes"}};
  j["bounds"] = {{"state_lower", vec(s.state_bounds.lower)}, {"state_upper", vec(s.state_bounds.upper)},
                 {"input_lower", vec(s.input_bounds.lower)}, {"input_upper", vec(s.input_bounds.upper)},
                 {"param_lower", vec(s.param_bounds.lower)}, {"param_upper", vec(s.param_bounds.upper)}};
  j["units"] = {{"states", s.state_units}, {"inputs", s.input_units}, {"params", s.param_units}};
  j["display"] = {{"param_unit", s.param_unit}, {"param_scale", s.param_display_scale},
                  {"headline_unit", s.headline_unit}};
  j["objective_units"] = {{"name", s.objective_name}, {"unit", s.objective_unit},
                          {"display_unit", s.objective_display_unit}, {"display_scale", s.objective_display_scale}};
  j["sensitivities"] = sensitivitiesJson(s);
  if (s.verification.sample_t.size() > 0)
    j["resimulation"] = {{"t", vec(s.verification.sample_t)},
                         {"x", rows(s.verification.sample_x)},
                         {"x_collocation", rows(s.verification.sample_x_collocation)}};
  if (!s.frames.empty()) j["drawing"] = {{"frames", frames(s.frames)}};
  if (!s.violations.empty() || !s.first_non_finite.empty()) {
    json v = json::array();
    for (const Violation& x : s.violations) v.push_back({{"what", x.what}, {"amount", x.amount}});
    j["failure"] = {{"largest_violations", v}, {"first_non_finite", s.first_non_finite}};
  }
  j["verification"] = {{"headline_state", s.headline_state},
                       {"headline_error", s.headline_error},
                       {"tolerance", s.headline_tolerance},
                       {"passed", s.verified},
                       {"max_state_error", vec(s.verification.max_state_error)},
                       {"final_state_error", vec(s.verification.final_state_error)}};
  return j;
}

std::string toCsv(const SolutionRecord& s) {
  std::ostringstream out;
  out << std::setprecision(17) << "t";
  for (const auto& n : s.state_names) out << ',' << n;
  for (const auto& n : s.input_names) out << ',' << n;
  out << '\n';
  const Trajectory& tr = s.trajectory;
  for (int k = 0; k < tr.numKnots(); ++k) {
    out << tr.t(k);
    for (Eigen::Index i = 0; i < tr.x.cols(); ++i) out << ',' << tr.x(k, i);
    for (Eigen::Index i = 0; i < tr.u.cols(); ++i) out << ',' << tr.u(k, i);
    out << '\n';
  }
  return out.str();
}

void writeAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp" +
                                             std::to_string(::getpid()));
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot replace " + path.string() + ": " + ec.message());
  }
}

}  // namespace

namespace {

fs::path outputDirectory(const std::string& directory) {
  const fs::path dir(directory);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error("cannot create output directory " + dir.string() +
                             (ec ? ": " + ec.message() : ""));
  return dir;
}

}  // namespace

void writeSolutionFiles(const SolutionRecord& record, const std::string& directory) {
  const fs::path dir = outputDirectory(directory);
  writeAtomically(dir / "solution.json", toJson(record).dump(1) + "\n");
  writeAtomically(dir / "trajectory.csv", toCsv(record));
}

void writeFailedSolution(const SolutionRecord& record, const std::string& directory) {
  writeAtomically(outputDirectory(directory) / "failed.json", toJson(record).dump(1) + "\n");
}

}  // namespace coopt
