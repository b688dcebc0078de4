#include "coopt/io/solution_files.h"

#include "coopt/io/atomic_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace coopt::io {
namespace {

using study::DrawingFrame;
using study::SolveReport;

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
// The three bound checks of coopt/bound_check.h, each its worst crossing (null: none).
json boundCheckJson(const BoundCheck& b, double sampled_tolerance) {
  const auto one = [](const BoundViolation& v, double tolerance) {
    if (!v.any()) return json{{"worst", nullptr}, {"tolerance", tolerance}};
    return json{{"worst", {{"what", v.what}, {"amount", v.amount}, {"relative", v.relative}}}, {"tolerance", tolerance}};
  };
  return {{"at_nodes", one(b.returned_point, BoundCheck::kVariableTolerance)},
          {"between_nodes", one(b.collocation, sampled_tolerance)},
          {"resimulated", one(b.resimulation, sampled_tolerance)},
          {"relative_to", "each quantity's typical magnitude"},
          {"passed", b.passed(sampled_tolerance)}};
}

json sensitivitiesJson(const SolveReport& s) {
  json out = json::array();
  for (const ParameterSensitivity& p : s.sensitivities)
    out.push_back({{"name", p.name},
                   {"kind", p.kind},
                   {"value", p.value},
                   {"unit", p.unit},
                   {"derivative", p.derivative},
                   {"derivative_unit", (s.problem.objective_unit.empty() ? "1" : s.problem.objective_unit) + "/" +
                                           (p.unit.empty() ? "1" : p.unit)}});
  return out;
}

// A term's bound; 1e20 or more (none, coopt::kInf) is null.
json termBound(double b) { return std::abs(b) < 1e19 ? json(b) : json(nullptr); }

// "kg", or "(1/kg)": a unit that can follow a "/" unambiguously.
std::string perUnit(const std::string& unit) {
  if (unit.empty()) return "1";
  return unit.find_first_of("/ *") == std::string::npos ? unit : "(" + unit + ")";
}

// Each named constraint's value, activity and dJ*/d(bound) (coopt/design_sensitivity.h,
// ConstraintSensitivity), one entry per output; empty unless the solve converged.
json constraintsJson(const SolveReport& s) {
  json out = json::array();
  const std::string objective = s.problem.objective_unit.empty() ? "1" : s.problem.objective_unit;
  for (const ConstraintSensitivity& c : s.constraints)
    out.push_back({{"name", c.name},
                   {"kind", c.kind},
                   {"output", c.output},
                   {"value", c.value},
                   {"lower", termBound(c.lower)},
                   {"upper", termBound(c.upper)},
                   {"active", c.active},
                   {"active_nodes", c.active_nodes},
                   {"unit", c.unit},
                   {"derivative", c.derivative},
                   {"derivative_unit", objective + "/" + perUnit(c.unit)}});
  return out;
}

// Each cost (Mayer) term's weight and unweighted value (null unless the solve converged).
json costTermsJson(const SolveReport& s) {
  json out = json::array();
  for (size_t i = 0; i < s.problem.cost_terms.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const study::CostTermIdentity& t = s.problem.cost_terms[i];
    out.push_back({{"name", t.name},
                   {"weight", t.weight},
                   {"value", k < s.mayer_values.size() ? json(s.mayer_values(k)) : json(nullptr)},
                   {"description", t.description}});
  }
  return out;
}

// Ipopt's multipliers at the returned point and the layout they index
// (coopt/study/multipliers.h), to warm-start a solve of the same layout (--init).
json multipliersJson(const study::SolutionMultipliers& m) {
  const CollocationOptions& c = m.layout.collocation;
  return {{"layout",
           {{"variables", m.layout.variables},
            {"constraints", m.layout.constraints},
            {"knots", c.knots},
            {"transcription", toString(c.transcription)},
            {"formulation", toString(c.formulation)},
            {"time_steps", toString(c.time_steps)},
            {"quadrature", toString(c.quadrature)},
            {"bound_midpoints", c.bound_midpoints},
            {"mesh", c.mesh}}},
          {"convention", "the NLP's order and units, unscaled: grad F + J^T constraints - lower_bounds + "
                         "upper_bounds = 0, lower_bounds and upper_bounds >= 0"},
          {"constraints", vec(m.values.constraints)},
          {"lower_bounds", vec(m.values.lower)},
          {"upper_bounds", vec(m.values.upper)}};
}

json toJson(const SolveReport& s) {
  json j;
  j["problem"] = s.problem.name;
  j["status"] = statusName(s.solver.status);
  j["final_time"] = s.trajectory.duration();
  j["objective"] = s.solver.objective;
  j["state_names"] = s.problem.state_names;
  j["input_names"] = s.problem.input_names;
  j["param_names"] = s.problem.param_names;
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
                      {"quadrature", toString(s.options.quadrature)},
                      {"bound_midpoints", s.options.bound_midpoints}};
  if (!s.options.mesh.empty()) j["collocation"]["mesh"] = s.options.mesh;  // the knots' fractions of t_f
  if (!s.refinement.empty()) {
    json passes = json::array();
    for (const study::RefinementPass& p : s.refinement) {
      json switches = json::array();
      for (const study::InputSwitch& w : p.switches)
        switches.push_back({{"input", s.problem.input_names.at(w.input)}, {"time", w.time}, {"from", w.from},
                            {"to", w.to}, {"ramp", {w.ramp_start, w.ramp_end}}});
      json junctions = json::array();
      for (const study::ConstraintJunction& c : p.junctions)
        junctions.push_back({{"what", c.what}, {"entering", c.entering}, {"time", c.time},
                             {"bracket", {c.bracket_start, c.bracket_end}}});
      passes.push_back({{"intervals", p.intervals}, {"tolerance", p.tolerance}, {"worst_estimate", p.worst},
                        {"summed_estimate", p.sum}, {"resimulation_error", p.headline_error},
                        {"objective", p.objective}, {"iterations", p.iterations}, {"wall_time", p.wall_time},
                        {"status", statusName(p.status)}, {"warm_started", p.warm_started},
                        {"restarted", p.restarted}, {"switches", switches},
                        {"junctions", junctions}});
    }
    j["refinement"] = passes;
  }
  j["start"] = {{"warm", s.start.warm},
                {"near_optimum", s.start.near_optimum},
                {"with_multipliers", s.start.with_multipliers},
                {"multipliers_mapped", s.start.multipliers_mapped},
                {"moved", s.start.moved},
                {"multipliers_unused", s.start.multipliers_unused},
                {"fell_back", s.start.fell_back}};
  if (s.start.fell_back)
    j["start"].update({{"warm_status", statusName(s.start.warm_status)},
                       {"warm_iterations", s.start.warm_iterations},
                       {"warm_wall_time", s.start.warm_wall_time}});
  j["solver"] = {{"iterations", s.solver.iterations},
                 {"objective_evaluations", s.solver.objective_evaluations},
                 {"gradient_evaluations", s.solver.gradient_evaluations},
                 {"constraint_evaluations", s.solver.constraint_evaluations},
                 {"jacobian_evaluations", s.solver.jacobian_evaluations},
                 {"hessian_evaluations", s.solver.hessian_evaluations},
                 {"hessian_approximation", s.solver.hessian},
                 {"scaling", s.solver.scaling}};
  // The one field that differs between two runs of the same command; everything else is
  // reproducible to the bit (tests/apps/cli_test.cmake checks it).
  j["timing"] = {{"wall_time", s.solver.wall_time}};
  j["max_defect"] = s.max_defect;
  j["residual_error"] = {{"per_interval", s.residual.per_interval},
                         {"max", s.residual.max},
                         {"sum", s.residual.sum},
                         {"definition", "max over states of the integral of |x' - f(x, u, alpha)| over the "
                                        "interval, divided by the state's range over the nodes"}};
  j["bounds"] = {{"state_lower", vec(s.problem.state_bounds.lower)}, {"state_upper", vec(s.problem.state_bounds.upper)},
                 {"input_lower", vec(s.problem.input_bounds.lower)}, {"input_upper", vec(s.problem.input_bounds.upper)},
                 {"param_lower", vec(s.problem.param_bounds.lower)}, {"param_upper", vec(s.problem.param_bounds.upper)}};
  j["units"] = {{"states", s.problem.state_units}, {"inputs", s.problem.input_units}, {"params", s.problem.param_units}};
  j["display"] = {{"param_unit", s.problem.param_unit}, {"param_scale", s.problem.param_display_scale},
                  {"headline_unit", s.problem.headline_unit}};
  j["objective_units"] = {{"name", s.problem.objective_name}, {"unit", s.problem.objective_unit},
                          {"display_unit", s.problem.objective_display_unit}, {"display_scale", s.problem.objective_display_scale}};
  j["sensitivities"] = sensitivitiesJson(s);
  j["constraints"] = constraintsJson(s);
  j["cost_terms"] = costTermsJson(s);
  if (s.problem.reference.kind != ReferenceKind::kNone)
    j["reference"] = {{"objective", s.problem.reference.value},
                      {"kind", toString(s.problem.reference.kind)},
                      {"uncertainty", s.problem.reference.uncertainty},
                      {"source", s.problem.reference.source},
                      {"error", study::referenceError(s)}};
  if (s.verification.sample_t.size() > 0)
    j["resimulation"] = {{"t", vec(s.verification.sample_t)},
                         {"x", rows(s.verification.sample_x)},
                         {"x_collocation", rows(s.verification.sample_x_collocation)},
                         {"u", rows(s.verification.sample_u)}};
  if (s.multipliers) j["multipliers"] = multipliersJson(*s.multipliers);
  if (!s.frames.empty()) j["drawing"] = {{"frames", frames(s.frames)}};
  if (!s.violations.empty() || !s.first_non_finite.empty()) {
    json v = json::array();
    for (const Violation& x : s.violations) v.push_back({{"what", x.what}, {"amount", x.amount}});
    j["failure"] = {{"largest_violations", v}, {"first_non_finite", s.first_non_finite}};
  }
  j["verification"] = {{"headline_state", s.problem.headline_state},
                       {"headline_error", s.headline_error},
                       {"tolerance", s.problem.headline_tolerance},
                       {"passed", s.verified},
                       {"max_state_error", vec(s.verification.max_state_error)},
                       {"final_state_error", vec(s.verification.final_state_error)},
                       {"bounds", boundCheckJson(s.bounds, s.problem.bound_tolerance)}};
  return j;
}

std::string toCsv(const SolveReport& s) {
  std::ostringstream out;
  out << std::setprecision(17) << "t";
  for (const auto& n : s.problem.state_names) out << ',' << n;
  for (const auto& n : s.problem.input_names) out << ',' << n;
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

}  // namespace

std::string solutionDocument(const SolveReport& report) { return toJson(report).dump(1) + "\n"; }

void writeSolutionFiles(const SolveReport& record, const std::string& directory) {
  makeOutputDirectory(directory);
  writeFileAtomically((fs::path(directory) / "solution.json").string(), solutionDocument(record));
  writeFileAtomically((fs::path(directory) / "trajectory.csv").string(), toCsv(record));
}

void writeFailedSolution(const SolveReport& record, const std::string& directory) {
  makeOutputDirectory(directory);
  writeFileAtomically((fs::path(directory) / "failed.json").string(), solutionDocument(record));
}

}  // namespace coopt::io
