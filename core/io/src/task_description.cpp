// describeTasks: a problem of several tasks, readable at a glance. The tasks are usually
// one problem from different starts, so the first is printed in full and the others by
// the sections of their description that differ from its.
#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "coopt/io/problem_description.h"
#include "coopt/io/settings.h"
#include "coopt/io/task_settings.h"

namespace coopt::io {
namespace {

// describeProblem's text cut into its sections, each a heading line ("initial conditions:")
// and its indented lines, keyed by the heading up to its colon.
using Sections = std::vector<std::pair<std::string, std::string>>;

Sections sections(const TrajectoryProblem& p) {
  std::ostringstream text;
  describeProblem(text, p);
  std::istringstream in(text.str());
  Sections out;
  std::string line;
  while (std::getline(in, line)) {
    if (out.empty() || line.rfind("  ", 0) != 0) out.emplace_back(line.substr(0, line.find(':')), "");
    out.back().second += line + "\n";
  }
  return out;
}

const std::string* find(const Sections& s, const std::string& key) {
  for (const auto& [k, text] : s)
    if (k == key) return &text;
  return nullptr;
}

std::string indented(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) out += "  " + line + "\n";
  return out;
}

// Printed once for all tasks (the name line and the shared design above, the settings below).
bool sharedSection(size_t index, const std::string& key) {
  return index == 0 || key == "design parameters" || key.rfind("settings", 0) == 0;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

std::string sizesLine(const CoDesignProblem& problem) {
  return std::to_string(problem.tasks.size()) + (problem.phased() ? " phases, " : " tasks, ") +
         std::to_string(problem.tasks.front().problem.plant->numParams()) + " design parameters";
}

void describeTasks(std::ostream& out, const CoDesignProblem& problem) {
  const Task& first = problem.tasks.front();
  out << problem.name << ": " << problem.description << "\n" << sizesLine(problem) << "\n";
  if (problem.phased()) {  // one trajectory: the phases in time order, joined by their links
    out << "phases of one trajectory, their objectives summed; joined by:\n";
    for (size_t l = 0; l < problem.links.size(); ++l)
      out << "  link " << problem.links[l].name << " (" << problem.tasks[l].name << " to " << problem.tasks[l + 1].name
          << "): " << problem.links[l].description << "\n";
  } else {
    out << "combination: " << toString(problem.combination) << " ("
        << (problem.combination == TaskCombination::kWorstCase ? "max" : "sum") << "_k w_k J_k; coopt solve finds "
        << "the design by the weighted sum and by the worst case, and each task's own best)\n";
  }
  const Sections base = sections(first.problem);
  if (const std::string* design = find(base, "design parameters")) {
    out << "shared " << *design;
  }
  out << (problem.phased() ? "phases" : "tasks") << " (weight, description):\n";
  size_t width = 0;
  for (const Task& t : problem.tasks) width = std::max(width, t.name.size());
  for (const Task& t : problem.tasks)
    out << "  " << t.name << std::string(width - t.name.size() + 2, ' ') << number(t.weight) << "  "
        << t.problem.description << "\n";
  const char* const kind = problem.phased() ? "phase " : "task ";  // --set still says task.NAME
  out << kind << first.name << " (" << first.problem.name << "), in full:\n";
  for (size_t i = 0; i < base.size(); ++i)
    if (!sharedSection(i, base[i].first)) out << indented(base[i].second);
  for (size_t k = 1; k < problem.tasks.size(); ++k) {
    const Task& t = problem.tasks[k];
    const Sections own = sections(t.problem);
    out << kind << t.name << " (" << t.problem.name << "), as " << first.name << " but:\n";
    for (size_t i = 0; i < own.size(); ++i) {
      const std::string* theirs = find(base, own[i].first);
      if (!sharedSection(i, own[i].first) && (!theirs || *theirs != own[i].second)) out << indented(own[i].second);
    }
    for (size_t i = 0; i < base.size(); ++i)
      if (!sharedSection(i, base[i].first) && !find(own, base[i].first)) out << "  " << base[i].first << ": none\n";
  }
  out << "settings (--set KEY=VALUE on every task, --set task.NAME.KEY=VALUE on task NAME alone; "
      << "e.g. --set task." << problem.tasks.back().name << ".knots=101):\n"
      << "  " << joined(settingKeys(first.problem)) << "\n"
      << "  on every task only (the tasks share the design and one solve): " << joined(sharedOnlyKeys(problem)) << "\n";
  for (size_t k = 1; k < problem.tasks.size(); ++k)
    if (settingKeys(problem.tasks[k].problem) != settingKeys(first.problem))
      out << "  task " << problem.tasks[k].name << "'s: " << joined(settingKeys(problem.tasks[k].problem)) << "\n";
}

}  // namespace coopt::io
