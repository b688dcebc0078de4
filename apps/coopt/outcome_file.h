// outcome_file.h: DIR/outcome.json, the run log of one `coopt solve` that reached the
// solver, whatever came of it: what was solved, how it ended, the objective, the design and
// the labels its command carried (--label study=multistart, ...). Multi-start, sweeps and
// `coopt merge` read these, never solution.json, which exists only for a verified solve.
// A later run into the same DIR overwrites it: it says how the last run ended.
#pragma once

#include <map>
#include <string>

#include "coopt/solution_files.h"

namespace coopt {

using Labels = std::map<std::string, std::string>;

/// Writes DIR/outcome.json through a temporary file and a rename (creating DIR): problem,
/// status, exit_code, verified, objective (with objective_display_unit and objective_display_scale),
/// final_time, iterations, wall_time, params {name: SI value}, param_bounds {name: [lo, hi]},
/// param_unit, param_display_scale, headline_error and labels. Throws std::runtime_error
/// naming the path that failed.
void writeOutcomeFile(const SolutionRecord& record, int exit_code, const Labels& labels, const std::string& directory);

}  // namespace coopt
