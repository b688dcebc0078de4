// study_commands.h: `coopt sweep` and `coopt pareto`: plan the points, check them all,
// solve them in sequence, write the table, plot it. Each returns the exit status (see
// exit_code.h and studyExitCode): bad input (2) is found before anything is written.
#pragma once

#include <optional>
#include <string>

#include "coopt/problem_registry.h"
#include "solve_args.h"
#include "coopt/study/sweep_plan.h"

namespace coopt {

/// DIR/sweep.csv, DIR/sweep.png and DIR/points/NNN/; with emit_jobs, only the job list of
/// independent points (study_jobs.h) in that file. Interrupted (study.stop), the finished
/// points stay in DIR/points and it returns 130; with resume, it continues the sweep in
/// study.out from them (study_resume.h), or refuses another study's folder (2).
int runSweep(const ProblemRegistry& registry, const SolveArgs& study, const study::SweepSpec& spec,
             const std::string& emit_jobs = "", bool resume = false);

struct ParetoSpec {
  std::string objectives;  ///< "F1,F2"
  int points = 0;
  std::optional<double> to;  ///< the last epsilon (SI); default defaultFrontEnd
  std::string emit_jobs;     ///< non-empty: solve point 0 here, write the others as a job list there
  bool resume = false;       ///< continue the interrupted front in the study's --out (as runSweep)
};

/// DIR/pareto.csv, DIR/pareto.png and DIR/points/NNN/.
int runPareto(const ProblemRegistry& registry, const SolveArgs& study, const ParetoSpec& spec);

}  // namespace coopt
