#include "coopt/io/tasks_file.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "coopt/io/atomic_file.h"
#include "coopt/io/solution_files.h"

namespace coopt::io {
namespace {

using nlohmann::json;

// The shared design by name (SI), from the first task's parameter names.
json designOf(const study::ProgramReport& r) {
  json design = json::object();
  if (r.tasks.empty() || !r.params.size()) return design;
  const std::vector<std::string>& names = r.tasks.front().report.problem.param_names;
  for (Eigen::Index j = 0; j < r.params.size() && j < static_cast<Eigen::Index>(names.size()); ++j)
    design[names[j]] = r.params(j);
  return design;
}

// What the shared solve says, and each task's own document as its section.
json solveOf(const study::ProgramReport& r, const char* section) {
  json out{{"status", r.solver.message}, {"converged", r.solver.converged()}, {"verified", r.verified()},
           {"iterations", r.solver.iterations}, {"objective", r.solver.objective}, {"design", designOf(r)}};
  json tasks = json::array();  // in the problem's order (a phase's is time order)
  for (const study::TaskReport& t : r.tasks) {
    json section_doc = t.report.hasIterate() ? json::parse(solutionDocument(t.report)) : json::object();
    section_doc["name"] = t.name;
    section_doc["weight"] = t.weight;
    section_doc["resolved_at_design"] = t.resolved_at_design;
    tasks.push_back(std::move(section_doc));
  }
  out[section] = std::move(tasks);
  if (!r.program_constraints.empty()) {  // by name: each output's value and multiplier
    json constraints = json::object();
    for (const study::ProgramConstraintReport& c : r.program_constraints)
      constraints[c.name] = {{"value", std::vector<double>(c.value.data(), c.value.data() + c.value.size())},
                             {"multipliers", std::vector<double>(c.multipliers.data(), c.multipliers.data() + c.multipliers.size())}};
    out["program_constraints"] = std::move(constraints);
  }
  return out;
}

}  // namespace

std::string phasesDocument(const study::ProgramReport& report) {
  json doc = solveOf(report, "phases");
  doc["problem"] = report.name;
  doc["kind"] = "phases";
  json links = json::array();
  for (const study::LinkCheck& l : report.links)
    links.push_back({{"name", l.name},
                     {"residual", l.residual},
                     {"tolerance", l.tolerance},
                     {"passed", l.passed()},
                     {"multipliers", std::vector<double>(l.multipliers.data(), l.multipliers.data() + l.multipliers.size())}});
  doc["links"] = std::move(links);
  json chain = json::array();
  for (const study::ChainedReplay& c : report.chain)
    chain.push_back({{"phase", c.phase}, {"deviation", c.deviation}, {"tolerance", c.tolerance},
                     {"start_change", c.start_change}, {"link_residual", c.link_residual}, {"passed", c.passed()}});
  doc["chain"] = std::move(chain);
  return doc.dump(1) + "\n";
}

std::string tasksDocument(const std::vector<study::ProgramReport>& combinations,
                          const std::vector<study::SharingPrice>& prices) {
  json doc{{"problem", combinations.empty() ? "" : combinations.front().name}, {"kind", "tasks"}};
  json solves = json::object();
  for (const study::ProgramReport& r : combinations) solves[toString(r.combination)] = solveOf(r, "tasks");
  doc["combinations"] = std::move(solves);
  json price = json::object();
  for (const study::SharingPrice& p : prices) {
    json own_design = json::array();
    for (Eigen::Index j = 0; j < p.own_params.size(); ++j) own_design.push_back(p.own_params(j));
    price[p.task] = {{"own", p.own}, {"own_design", own_design}, {"own_verified", p.own_good}, {"shared", p.shared}};
  }
  doc["price_of_sharing"] = std::move(price);
  return doc.dump(1) + "\n";
}

std::string taskFrontTable(const CoDesignProblem& problem, const study::TaskFront& front) {
  auto number = [](double v) { return json(v).dump(); };  // the shortest text that reads back the same
  std::string csv = "epsilon," + front.task + ",others";
  for (const Task& t : problem.tasks) csv += ",J_" + t.name;
  for (const std::string& name : problem.tasks.front().problem.plant->paramNames()) csv += "," + name;
  csv += ",converged,verified\n";
  for (const study::TaskFrontPoint& p : front.points) {
    csv += (std::isfinite(p.epsilon) ? number(p.epsilon) : "") + "," + number(p.constrained) + "," + number(p.others);
    for (size_t k = 0; k < problem.tasks.size(); ++k)
      csv += "," + (k < p.report.tasks.size() ? number(p.report.tasks[k].report.solver.objective) : std::string());
    for (Eigen::Index j = 0; j < p.report.params.size(); ++j) csv += "," + number(p.report.params(j));
    csv += std::string(",") + (p.report.solver.converged() ? "yes" : "no") + "," + (p.report.verified() ? "yes" : "no") + "\n";
  }
  return csv;
}

void writeMultiTaskFile(const std::string& text, bool good, const std::string& directory) {
  makeOutputDirectory(directory);
  writeFileAtomically(directory + (good ? "/solution.json" : "/failed.json"), text);
}

}  // namespace coopt::io
