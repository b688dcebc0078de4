#include "coopt/study/task_front.h"

#include <stdexcept>

#include "coopt/study/price_of_sharing.h"

namespace coopt::study {
namespace {

// The others' weighted objective from a shared solve's reports.
double othersOf(const CoDesignProblem& problem, const ProgramReport& r, size_t constrained) {
  double sum = 0.0;
  for (size_t k = 0; k < r.tasks.size(); ++k)
    if (k != constrained) sum += problem.tasks[k].weight * r.tasks[k].report.solver.objective;
  return sum;
}

// B solved alone at the design of `r` (its report there is then B's best at that design).
void resolveAtDesign(const CoDesignProblem& problem, size_t b, const SolveOptions& options, TaskFrontPoint& point) {
  if (!point.report.params.size()) return;
  SolveReport alone = solve(withFixedDesign(problem.tasks[b].problem, point.report.params), options);
  point.report.tasks[b].report = std::move(alone);
  point.report.tasks[b].resolved_at_design = true;
}

}  // namespace

TaskFront taskFront(const CoDesignProblem& problem, const std::string& task, int points, const SolveOptions& options,
                    bool continuation) {
  validate(problem);
  if (problem.phased()) throw std::invalid_argument("a front of one task against the others needs tasks, not phases");
  if (problem.tasks.size() < 2) throw std::invalid_argument("a front needs at least two tasks");
  if (points < 2) throw std::invalid_argument("a front needs at least 2 points, got " + std::to_string(points));
  size_t b = problem.tasks.size();
  for (size_t k = 0; k < problem.tasks.size(); ++k)
    if (problem.tasks[k].name == task) b = k;
  if (b == problem.tasks.size()) throw std::invalid_argument(problem.name + " has no task '" + task + "'");

  CoDesignProblem others = problem;
  others.combination = TaskCombination::kWeightedSum;
  others.tasks[b].weight = 0.0;
  TaskFront front{task, {}};
  // The first end: the others' best, B free.
  TaskFrontPoint first;
  first.report = solve(others, options);
  resolveAtDesign(problem, b, options, first);
  // The last end: B's own best design, the others at it.
  const SolveReport own = solve(problem.tasks[b].problem, options);
  TaskFrontPoint last;
  last.epsilon = own.solver.objective;
  if (own.hasIterate()) {
    CoDesignProblem fixed = others;
    for (Task& t : fixed.tasks) t.problem = withFixedDesign(t.problem, own.trajectory.p);
    last.report = solve(fixed, options);
    resolveAtDesign(problem, b, options, last);
  }
  const double hi = first.report.tasks[b].report.solver.objective, lo = own.solver.objective;
  const Eigen::VectorXd first_z = first.report.solver.converged() ? first.report.z : Eigen::VectorXd();
  front.points.push_back(std::move(first));
  // The points between the ends are one program with another eps: each starts from the last
  // converged one with its multipliers, the first from the first end's point alone (that
  // program has no eps row). From the guesses bat_perch_robust's front (backspin against the
  // others, 5 points) found slow local optima between the ends: the others at 0.576 s where
  // the end with the smaller eps has 0.515 s; from the first end they run 0.5107, 0.5114,
  // 0.5123 s, in order.
  ProgramStart previous;
  if (continuation) previous.z = first_z;
  for (int i = 1; i + 1 < points; ++i) {
    TaskFrontPoint p;
    p.epsilon = hi + (lo - hi) * i / (points - 1.0);
    CoDesignProblem bounded = others;
    bounded.tasks[b].objective_upper = p.epsilon;
    p.report = solve(bounded, options, continuation && previous.z.size() ? &previous : nullptr);
    if (p.report.solver.converged() && p.report.z.size()) previous = {p.report.z, p.report.multipliers};
    front.points.push_back(std::move(p));
  }
  front.points.push_back(std::move(last));
  for (TaskFrontPoint& p : front.points) {
    if (p.report.tasks.size() != problem.tasks.size()) continue;
    p.constrained = p.report.tasks[b].report.solver.objective;
    p.others = othersOf(problem, p.report, b);
  }
  return front;
}

}  // namespace coopt::study
