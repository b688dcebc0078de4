#include "coopt/io/task_settings.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace coopt::io {
namespace {

const std::string kPrefix = "task.";

[[noreturn]] void bad(const std::string& key, const std::string& what) {
  throw std::invalid_argument("--set " + key + ": " + what);
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<std::string> designConstraintNames(const CoDesignProblem& problem) {
  std::vector<std::string> names;
  for (const DesignConstraint& c : problem.tasks.front().problem.design_constraints) names.push_back(c.name);
  return names;
}

// What a prefixed key may not change, or "": the design is one for all tasks (validate
// refuses tasks whose designs differ), and one Ipopt solves them all.
std::string sharedOnly(const study::ProblemEdit& e, const CoDesignProblem& problem) {
  const std::vector<std::string> params = problem.tasks.front().problem.plant->paramNames();
  if (const auto* b = std::get_if<study::edit::Bounds>(&e); b && contains(params, b->name))
    return b->name + " is a design parameter, which the tasks share";
  if (std::holds_alternative<study::edit::FixParameter>(e)) return "the design parameters are the tasks' shared ones";
  if (const auto* c = std::get_if<study::edit::ConstraintBounds>(&e); c && contains(designConstraintNames(problem), c->name))
    return c->name + " constrains the design, which the tasks share";
  if (std::holds_alternative<study::edit::IpoptOption>(e)) return "one Ipopt solve solves the tasks together";
  return "";
}

// parseEdit on task k's problem, its messages naming the whole key and pointing at the
// multi-task problem's description (the task's problem is not in the registry).
study::ProblemEdit parseOn(const Setting& s, const std::string& whole_key, const CoDesignProblem& problem, size_t k) {
  TrajectoryProblem named = problem.tasks[k].problem;
  named.name = problem.name;
  try {
    return parseEdit(s, named);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what(), head = "--set " + s.first + ": ";
    std::string rest = what.rfind(head, 0) == 0 ? what.substr(head.size()) : what;
    if (whole_key == s.first && k > 0) rest += " (task " + problem.tasks[k].name + ")";
    bad(whole_key, rest);
  }
}

TaskEdit parseTaskEdit(const Setting& s, const CoDesignProblem& problem) {
  const std::string& key = s.first;
  if (key.rfind(kPrefix, 0) != 0) {  // every task
    const study::ProblemEdit e = parseOn(s, key, problem, 0);
    if (std::holds_alternative<study::edit::IpoptOption>(e)) return {{}, e};
    // A design constraint is the first task's alone (validate).
    if (const auto* c = std::get_if<study::edit::ConstraintBounds>(&e); c && contains(designConstraintNames(problem), c->name))
      return {{0}, e};
    TaskEdit all{std::vector<size_t>(problem.tasks.size()), e};
    std::iota(all.tasks.begin(), all.tasks.end(), size_t{0});
    for (size_t k = 1; k < problem.tasks.size(); ++k) parseOn(s, key, problem, k);  // each task has the name
    return all;
  }
  const std::string rest = key.substr(kPrefix.size());
  const size_t dot = rest.find('.');
  if (dot == 0 || dot == std::string::npos || dot + 1 == rest.size()) bad(key, "expected task.NAME.KEY");
  const std::string name = rest.substr(0, dot);
  std::vector<std::string> names;
  for (const Task& t : problem.tasks) names.push_back(t.name);
  const auto at = std::find(names.begin(), names.end(), name);
  if (at == names.end()) {
    std::string closest;
    for (const std::string& n : study::closestNames(name, names)) closest += (closest.empty() ? "" : ", ") + n;
    bad(key, problem.name + " has no task '" + name + "' (closest: " + closest + ")");
  }
  const size_t k = static_cast<size_t>(at - names.begin());
  const Setting own{rest.substr(dot + 1), s.second};
  const study::ProblemEdit e = parseOn(own, key, problem, k);
  if (const std::string why = sharedOnly(e, problem); !why.empty())
    bad(key, why + ": set " + own.first + " without the task prefix" +
                 (std::holds_alternative<study::edit::IpoptOption>(e) ? "" : ", for every task"));
  return {{k}, e};
}

}  // namespace

std::vector<TaskEdit> parseTaskEdits(const std::vector<Setting>& settings, const CoDesignProblem& problem) {
  std::vector<TaskEdit> edits;
  for (const Setting& s : settings) edits.push_back(parseTaskEdit(s, problem));
  return edits;
}

void applyTaskSettings(const std::vector<Setting>& settings, CoDesignProblem& problem, study::SolveOptions& shared) {
  const std::vector<TaskEdit> edits = parseTaskEdits(settings, problem);
  // Each task as a single problem's setup: its defaults are its collocation options.
  std::vector<study::SolveSetup> setups;
  for (const Task& t : problem.tasks) setups.push_back({t.problem, {}});
  study::SolveOptions edited_shared = shared;
  for (size_t i = 0; i < edits.size(); ++i) {
    if (const auto* o = std::get_if<study::edit::IpoptOption>(&edits[i].edit)) {
      edited_shared.ipopt.raw.emplace_back(o->name, o->value);
      continue;
    }
    for (size_t k : edits[i].tasks) {
      try {
        study::apply(edits[i].edit, setups[k]);
      } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        const size_t colon = what.find(": ");
        bad(settings[i].first, (colon == std::string::npos ? what : what.substr(colon + 2)) + " (task " +
                                   problem.tasks[k].name + ")");
      }
    }
  }
  CoDesignProblem edited = problem;
  for (size_t k = 0; k < setups.size(); ++k) {
    try {
      validate(setups[k].problem);
      study::checkBoundaryValues(setups[k].problem);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--set: task " + problem.tasks[k].name + ": " + e.what());
    }
    edited.tasks[k].problem = std::move(setups[k].problem);
    if (setups[k].options.collocation) edited.tasks[k].problem.defaults = *setups[k].options.collocation;
  }
  validate(edited);  // the tasks still share one design (no prefixed key can change it)
  problem = std::move(edited);
  shared = std::move(edited_shared);
}

std::vector<std::string> sharedOnlyKeys(const CoDesignProblem& problem) {
  std::vector<std::string> keys;
  const std::vector<std::string> params = problem.tasks.front().problem.plant->paramNames();
  for (const std::string& p : params) keys.push_back("bounds." + p);
  for (const std::string& p : params) keys.push_back("param." + p);
  for (const std::string& c : designConstraintNames(problem)) keys.push_back("constraint." + c);
  keys.push_back("ipopt.<option>");
  return keys;
}

}  // namespace coopt::io
