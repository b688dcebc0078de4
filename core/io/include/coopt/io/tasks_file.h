// coopt/io/tasks_file.h: a problem of several tasks or phases as one DIR/solution.json, a
// section per task or phase (in the problem's order, a phase's being time order), each
// section the document a single problem's solve writes (coopt/io/solution_files.h) with its
// "name", "weight" and "resolved_at_design", beside the shared design and what joins them:
//
//   phases: {"problem", "kind": "phases", "status", "iterations", "objective", "design",
//            "links": [{"name", "residual", "tolerance", "passed", "multipliers"}], "phases": [{"name", ...}]}
//   tasks:  {"problem", "kind": "tasks", "combinations": {"weighted" | "worst-case": {"status",
//            "iterations", "objective", "design", "tasks": [{"name", ...}]}},
//            "price_of_sharing": {NAME: {"own", "own_design", "own_verified", "shared"}}}
//
// With program constraints (coopt/program_constraint.h), each solve also holds
// "program_constraints": {NAME: {"value": [...], "multipliers": [...]}}.
//
// Written like solution.json (atomic_file.h): only when every solve is good; otherwise as
// DIR/failed.json, so that an earlier good file stays.
#pragma once

#include <string>
#include <vector>

#include "coopt/study/price_of_sharing.h"
#include "coopt/study/solve.h"
#include "coopt/study/task_front.h"

namespace coopt::io {

/// The phases' document (report of a phased problem).
std::string phasesDocument(const study::ProgramReport& report);

/// The tasks' document: each combination solved, and the price of sharing against the first.
std::string tasksDocument(const std::vector<study::ProgramReport>& combinations,
                          const std::vector<study::SharingPrice>& prices);

/// A task front (coopt/study/task_front.h) as CSV, a row per point: epsilon (empty: none), the
/// constrained task's objective, the others' weighted sum, each task's objective, the design,
/// converged and verified.
std::string taskFrontTable(const CoDesignProblem& problem, const study::TaskFront& front);

/// Writes `text` as DIR/solution.json if `good`, else as DIR/failed.json; throws
/// std::runtime_error naming the path that failed.
void writeMultiTaskFile(const std::string& text, bool good, const std::string& directory);

}  // namespace coopt::io
