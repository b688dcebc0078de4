// run_outcome.h: DIR/outcome.json (outcome_file.h) read back, for the studies that gather
// many runs (multi-start, and later sweeps and Pareto fronts) and for `coopt merge`.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "outcome_file.h"

namespace coopt {

struct RunOutcome {
  std::string dir;  ///< the folder holding outcome.json, absolute
  std::string problem, status;
  int exit_code = 0;
  bool verified = false;
  double objective = 0.0, final_time = 0.0, wall_time = 0.0, headline_error = 0.0;
  int iterations = 0;
  std::string objective_display_unit, param_unit;
  double objective_display_scale = 1.0, param_display_scale = 1.0;
  std::vector<std::string> param_names;
  Eigen::VectorXd params, param_lower, param_upper;  ///< SI; an unbounded side is +-infinity
  Labels labels;
  std::string objective_name;                      ///< empty in files that predate it
  std::vector<ParameterSensitivity> sensitivities;  ///< empty unless the solve succeeded
  std::map<std::string, double> input_peaks;        ///< max |u| of each input; NaN before a first iterate

  /// The solver converged (exit 0 solved and verified, or 3 solved but not verified).
  bool converged() const { return exit_code == 0 || exit_code == 3; }
};

/// Reads DIR/outcome.json; throws std::invalid_argument naming the file and what is
/// missing or malformed.
RunOutcome readOutcomeFile(const std::string& directory);

/// The outcomes of each folder: those of its starts/* (or points/*) subfolders if it has them (a study's
/// output folder), else its own outcome.json (a job's). Throws std::invalid_argument for a folder with
/// neither. missing counts the starts/* subfolders without one (a start that ended in bad
/// input writes none). Sorted by folder.
std::vector<RunOutcome> collectOutcomes(const std::vector<std::string>& directories, int& missing);

}  // namespace coopt
