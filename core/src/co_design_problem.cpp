#include "coopt/co_design_problem.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace coopt {

std::string toString(TaskCombination combination) {
  return combination == TaskCombination::kWorstCase ? "worst-case" : "weighted";
}

CoDesignProblem onePhase(const TrajectoryProblem& problem) {
  CoDesignProblem program;
  program.name = problem.name;
  program.description = problem.description;
  program.tasks = {{problem.name, problem, 1.0}};
  return program;
}

const Box& designBounds(const CoDesignProblem& problem) { return problem.tasks.front().problem.param_bounds; }

namespace {

void validateLinks(const CoDesignProblem& problem, const std::string& who) {
  if (!problem.phased()) return;
  if (problem.links.size() + 1 != problem.tasks.size())
    throw std::invalid_argument(who + ": " + std::to_string(problem.links.size()) + " links for " +
                                std::to_string(problem.tasks.size()) + " phases; phases need one link less");
  if (problem.combination == TaskCombination::kWorstCase)
    throw std::invalid_argument(who + ": phases make one trajectory, their objectives add: the worst case is for tasks");
  for (size_t k = 0; k < problem.links.size(); ++k) {
    const PhaseLink& link = problem.links[k];
    const std::string where = who + ", link '" + link.name + "' (" + problem.tasks[k].name + " to " +
                              problem.tasks[k + 1].name + "): ";
    if (!link.function || link.function->arguments() != TermArguments::kBoundary)
      throw std::invalid_argument(where + "needs a boundary function psi(x_minus, x_plus, p, t_f)");
    const int ns = link.function->numStates();
    if (ns > problem.tasks[k].problem.plant->numStates() || ns > problem.tasks[k + 1].problem.plant->numStates())
      throw std::invalid_argument(where + "reads " + std::to_string(ns) + " states, more than a phase has");
    if (link.function->numParams() > problem.tasks[k].problem.plant->numParams())
      throw std::invalid_argument(where + "reads more design parameters than there are");
    const int outputs = link.function->numOutputs();
    if (link.lower.size() != outputs || link.upper.size() != outputs || (link.lower.array() > link.upper.array()).any())
      throw std::invalid_argument(where + "needs " + std::to_string(outputs) + " lower and upper bounds, lower <= upper");
    const DerivativePattern pattern = link.function->pattern();
    if (pattern.jacobian.col(link.function->numArguments() - 1).any())
      throw std::invalid_argument(where + "reads t_f; a link joins states and the design only");
  }
}

void validateConstraints(const CoDesignProblem& problem, const std::string& who) {
  std::set<std::string> names;
  for (const ProgramConstraint& c : problem.constraints) {
    const std::string where = who + ", constraint '" + c.name + "': ";
    if (c.name.empty()) throw std::invalid_argument(who + ": a program constraint has no name");
    if (!names.insert(c.name).second) throw std::invalid_argument(where + "appears twice");
    if (!c.function || c.function->arguments() != TermArguments::kDesign ||
        c.function->numArguments() != static_cast<int>(c.variables.size()))
      throw std::invalid_argument(where + "needs a function of " + std::to_string(c.variables.size()) +
                                  " arguments, one per variable (makeProgramConstraint)");
    const int outputs = c.function->numOutputs();
    if (c.lower.size() != outputs || c.upper.size() != outputs || (c.lower.array() > c.upper.array()).any())
      throw std::invalid_argument(where + "needs " + std::to_string(outputs) + " lower and upper bounds, lower <= upper");
  }
}

}  // namespace

void validate(const CoDesignProblem& problem) {
  const std::string who = "multi-task problem '" + problem.name + "'";
  if (problem.tasks.empty()) throw std::invalid_argument(who + " has no task");
  // A single problem's own messages are not wrapped: it is not a task of anything.
  const bool single = problem.tasks.size() == 1 && problem.links.empty();
  std::set<std::string> names;
  for (const Task& task : problem.tasks) {
    if (task.name.empty()) throw std::invalid_argument(who + ": a task has no name");
    if (!names.insert(task.name).second) throw std::invalid_argument(who + ": task '" + task.name + "' appears twice");
    if (!(std::isfinite(task.weight) && task.weight >= 0.0))
      throw std::invalid_argument(who + ": task '" + task.name + "' has weight " + std::to_string(task.weight) +
                                  "; a weight must be finite and not negative");
    if (std::isnan(task.objective_upper))
      throw std::invalid_argument(who + ": task '" + task.name + "' has a NaN objective bound");
    try {
      validate(task.problem);
    } catch (const std::invalid_argument& e) {
      if (single) throw;
      throw std::invalid_argument(who + ", task '" + task.name + "': " + e.what());
    }
  }
  if (std::all_of(problem.tasks.begin(), problem.tasks.end(), [](const Task& t) { return t.weight == 0.0; }))
    throw std::invalid_argument(who + ": every task has weight 0, so there is nothing to minimise");
  const TrajectoryProblem& first = problem.tasks.front().problem;
  const std::vector<std::string> design = first.plant->paramNames();
  for (size_t k = 1; k < problem.tasks.size(); ++k) {
    const Task& task = problem.tasks[k];
    const std::string where = who + ", task '" + task.name + "': ";
    if (task.problem.plant->paramNames() != design)
      throw std::invalid_argument(where + "its design parameters differ from task '" + problem.tasks.front().name +
                                  "''s; the tasks must share one design");
    if (task.problem.param_bounds.lower != first.param_bounds.lower ||
        task.problem.param_bounds.upper != first.param_bounds.upper)
      throw std::invalid_argument(where + "its design bounds differ from task '" + problem.tasks.front().name +
                                  "''s; the tasks must share one design");
    if (!task.problem.design_constraints.empty())
      throw std::invalid_argument(where + "design constraint '" + task.problem.design_constraints.front().name +
                                  "' belongs to the design: give it to the first task only");
  }
  validateLinks(problem, who);
  validateConstraints(problem, who);
}

}  // namespace coopt
