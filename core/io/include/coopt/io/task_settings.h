// coopt/io/task_settings.h: `--set` for a problem of several tasks sharing a design
// (coopt/co_design_problem.h), as the typed edits of coopt/study/problem_edit.h:
//
//   task.steep.initial.q_y=-1.2   KEY on task steep alone, as --set KEY=VALUE on its problem
//   knots=101                     KEY on every task
//   bounds.alpha_m=0.01:0.04      the shared design's keys (bounds.<param>, param.<param>,
//   param.alpha_m=0.02            constraint.<design constraint>) and ipopt.<option> (one
//   ipopt.max_iter=500            solve for all the tasks): only without the task prefix
//
//   coopt::CoDesignProblem robust = bat_perch_robust::makeProblem();
//   coopt::study::SolveOptions options;
//   coopt::io::applyTaskSettings({{"task.steep.knots", "101"}}, robust, options);
//
// A task's collocation edits (knots, transcription, ...) become its problem's `defaults`:
// study::solve and study::priceOfSharing read each task's there (options.collocation
// left unset), and `coopt describe` shows them.
#pragma once

#include <string>
#include <vector>

#include "coopt/io/settings.h"
#include "coopt/co_design_problem.h"
#include "coopt/study/problem_edit.h"

namespace coopt::io {

/// One setting, typed: the tasks it edits and the edit.
struct TaskEdit {
  std::vector<size_t> tasks;  ///< indices into CoDesignProblem::tasks; empty: the shared solve (ipopt.*)
  study::ProblemEdit edit;
};

/// The settings as edits, each key checked against the tasks it edits. Throws
/// std::invalid_argument naming the --set key: an unknown task (with the closest task names),
/// a design or Ipopt key with the task prefix, anything parseEdit refuses. The problem must
/// be valid (coopt::validate).
std::vector<TaskEdit> parseTaskEdits(const std::vector<Setting>& settings, const CoDesignProblem& problem);

/// Parses and applies the settings in order: the tasks' edits to their problems (collocation
/// edits to their defaults), the Ipopt options to `shared`. The problem and the options are
/// left as they were if any fails; after them the tasks must still share one design.
void applyTaskSettings(const std::vector<Setting>& settings, CoDesignProblem& problem, study::SolveOptions& shared);

/// The keys that only apply to every task at once (no task prefix): the shared design's and
/// ipopt.<option>.
std::vector<std::string> sharedOnlyKeys(const CoDesignProblem& problem);

}  // namespace coopt::io
