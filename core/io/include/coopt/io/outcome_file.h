// coopt/io/outcome_file.h: DIR/outcome.json, the run log of one solve that reached the
// solver, whatever came of it: what was solved, how it ended, the objective, the design, the
// sensitivities and the labels its command carried (--label study=multistart, ...).
// Multi-start, sweeps and merges read these, never solution.json, which exists only for a
// verified solve. A later run into the same DIR overwrites it: it says how the last run ended.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "coopt/study/solve_report.h"

namespace coopt::io {

using Labels = std::map<std::string, std::string>;

/// One outcome.json read back.
struct RunOutcome {
  std::string dir;    ///< the folder holding outcome.json, absolute
  int exit_code = 0;  ///< the command's exit status (0 solved and verified, 1 failed, 3 unverified, ...)
  Labels labels;
  study::RunSummary run;
};

/// The exit status `coopt solve` ends with for this report, which outcome.json records: 0
/// converged and verified, 1 the solver failed or the NLP's derivatives disagree with finite
/// differences, 3 converged but not verified, 130 interrupted.
int solveExitCode(const study::SolveReport& report);

/// Writes DIR/outcome.json atomically (creating DIR): problem, status, exit_code, verified,
/// objective (with its name, SI and display units and scale), final_time, iterations,
/// wall_time, params {name: SI value}, param_bounds {name: [lo, hi]}, param_unit,
/// param_display_scale, headline_error, sensitivities, input_peaks and labels. Throws
/// std::runtime_error naming the path that failed.
void writeOutcomeFile(const study::RunSummary& run, int exit_code, const Labels& labels, const std::string& directory);

/// Reads DIR/outcome.json; throws std::invalid_argument naming the file and what is
/// missing or malformed.
RunOutcome readOutcomeFile(const std::string& directory);

/// The outcomes of each folder: those of its starts/* (or points/*) subfolders if it has
/// them (a study's output folder), else its own outcome.json (a job's). Throws
/// std::invalid_argument for a folder with neither. missing counts the subfolders without
/// one (a start that ended in bad input writes none). Sorted by folder.
std::vector<RunOutcome> collectOutcomes(const std::vector<std::string>& directories, int& missing);

}  // namespace coopt::io
