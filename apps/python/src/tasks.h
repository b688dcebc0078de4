// tasks.h: a problem of several tasks sharing a design (or of phases joined by links) solved
// from Python as `coopt solve NAME` solves it (apps/coopt/tasks_command.cpp): the registry's
// problem, --set's settings through io::applyTaskSettings, Ipopt's options for the one shared
// solve. Each task's SolveReport becomes a NativeResult, read by coopt.Result as any solve's.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "coopt/io/solve_request.h"
#include "coopt/co_design_problem.h"
#include "coopt/study/solve.h"
#include "native_result.h"

namespace coopt::python {

/// One shared solve, with the problem and options it was solved with: the price of sharing
/// solves each task alone with the same edits.
class NativeTasks {
 public:
  NativeTasks(CoDesignProblem problem, study::SolveOptions options, study::ProgramReport report);

  const study::ProgramReport& report() const { return *report_; }
  const CoDesignProblem& problem() const { return problem_; }
  const study::SolveOptions& options() const { return options_; }
  /// The tasks' results, in the report's order; they share the report (no copies).
  const std::vector<std::shared_ptr<NativeResult>>& results() const { return results_; }
  std::vector<std::string> paramNames() const;

 private:
  CoDesignProblem problem_;
  study::SolveOptions options_;
  std::shared_ptr<const study::ProgramReport> report_;
  std::vector<std::shared_ptr<NativeResult>> results_;
};

/// The problem `request.problem` (a multi-task entry) with `request.set` applied, solved
/// with `combination` ("weighted" or "worst-case"). Only the settings, threads and Ipopt's
/// options of the request are read. Bad input throws std::invalid_argument.
std::shared_ptr<NativeTasks> solve(const io::SolveRequest& request, const std::string& combination,
                                        const StopToken& stop);

/// One point of a front of tasks (coopt/study/task_front.h): J_B's bound, J_B, the others'
/// weighted sum, and the point's shared solve.
struct NativeFrontPoint {
  double epsilon, constrained, others;
  std::shared_ptr<NativeTasks> result;
};

/// `points` points of task B's front against the others (study::taskFront) of the problem
/// `request.problem` with `request.set` applied, as study::solve reads the request; each
/// point after the first between the ends from the one before when `continuation`. Bad
/// input (an unknown task, fewer than 2 points, a phased problem) throws std::invalid_argument.
std::vector<NativeFrontPoint> taskFront(const io::SolveRequest& request, const std::string& task, int points,
                                        bool continuation, const StopToken& stop);

/// coopt._coopt's multi-task functions and the class NativeTasks (tasks_module.cpp).
void bindTasks(pybind11::module_& m);

}  // namespace coopt::python
