// study_point.h: one point of a study (a design sweep or a Pareto front) as a small value:
// its index, the settings that make it, and which point it starts from. The same value
// runs in process here (continuation, each point warm-started from its neighbour), and
// could equally become a job: `coopt solve <pointSolveArguments> --label study=<study>
// --label index=<i> --out DIR/points/NNN` (the job runner and merge are another branch's).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "coopt/problem_registry.h"
#include "coopt/trajectory.h"
#include "solve_args.h"
#include "solve_pipeline.h"

namespace coopt {

struct StudyPoint {
  int index = 0;
  double value = 0.0;                 ///< the swept value, or the epsilon of a Pareto point (SI)
  std::vector<std::string> settings;  ///< KEY=VALUE, applied after the study's own --set
  int warm_from = -1;                 ///< the point whose solution it starts from; -1: the guess (or --init)
};

/// What a solved point contributes to the study's table: read from its record here, or,
/// after a job list, from the point's solution.json (by a merge).
struct PointResult {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int index = 0;
  double value = kNaN;   ///< as StudyPoint::value
  std::string status;    ///< the solver's status name, or Not_Solved
  bool converged = false;  ///< the solver succeeded (whether or not the re-simulation agrees)
  bool verified = false;
  double objective = kNaN, final_time = kNaN;
  std::vector<double> params;  ///< every design parameter's optimal value (SI)
  int iterations = 0;
  double wall_time = 0.0;
  int warm_from = -1;          ///< the point it actually started from (after any fallback)
  double sensitivity = kNaN;   ///< dJ*/d(value) as the solver reports it; NaN until it does
};

/// DIR/points/NNN (three digits, more when needed).
std::string pointDirectory(const std::string& study_directory, int index);

/// The study's solve options with the point's settings appended and its folder as --out;
/// a point that starts from another gets that point's solution.json as --init. As
/// arguments: solveArguments(pointSolveArgs(...)).
SolveArgs pointSolveArgs(const SolveArgs& study, const StudyPoint& point, const std::string& study_directory);

/// Prepares the point (throws std::invalid_argument for a setting that does not apply)
/// and solves it from `warm_start`, or from the study's guess (or --init) when null.
SolveOutcome solvePoint(const ProblemRegistry& registry, const SolveArgs& study, const StudyPoint& point,
                        const Trajectory* warm_start);

/// The table row of a point from its outcome (the sensitivity is left to the study, which
/// knows the parameter it varies).
PointResult pointResult(const StudyPoint& point, const SolveOutcome& outcome, int warm_from);

/// "KEY=VALUE" with the value written so that it reads back to the same double.
std::string settingText(const std::string& key, double value);
std::string rangeSettingText(const std::string& key, double lo, double hi);

}  // namespace coopt
