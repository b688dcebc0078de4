// coopt/io/program_solution_reader.h: a saved DIR/solution.json of a problem of several tasks
// or phases (coopt/io/tasks_file.h) read back as the start of another solve of it
// (`coopt solve NAME --init DIR/solution.json`): each task's trajectory and multipliers, and
// each link's multipliers, so that the program starts at its own optimum.
//
// Pitfalls:
//  1. The file must be this problem's: the same name, the same kind (phases or tasks), its
//     tasks by name in the problem's order, each section a solution of its task
//     (coopt/io/solution_reader.h). Anything else is refused by name, not reinterpreted.
//  2. Tasks are solved in two combinations and saved so: the section read is that of the
//     problem's combination (CoDesignProblem::combination).
//  3. Multipliers that do not index this program's layout (another mesh, say) are not used:
//     the trajectories still start it (study::ProgramStart).
#pragma once

#include <string>

#include "coopt/co_design_problem.h"
#include "coopt/study/program_report.h"

namespace coopt::io {

/// The start in `path` for `problem`. Throws std::invalid_argument naming the file and what
/// is wrong: unreadable, not JSON, another problem or kind, a task missing or out of order, a
/// malformed section or link.
study::ProgramStart readProgramSolution(const std::string& path, const CoDesignProblem& problem);
/// The same from the file's text; `source` names it in messages.
study::ProgramStart parseProgramSolution(const std::string& text, const std::string& source,
                                         const CoDesignProblem& problem);

}  // namespace coopt::io
