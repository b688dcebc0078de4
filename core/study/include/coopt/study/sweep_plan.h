// coopt/study/sweep_plan.h: a design sweep as a list of study points: parameter P at K
// values from A to B, each either fixed there (edit::FixParameter) or with one of its bounds
// moved there (edit::Bounds LO:V or V:HI, the other bound kept), each point starting from
// the one before.
#pragma once

#include <string>
#include <vector>

#include "coopt/design_sensitivity.h"
#include "coopt/trajectory_problem.h"
#include "coopt/study/study_point.h"

namespace coopt::study {

enum class SweepMode { kFix, kUpper, kLower };

struct SweepSpec {
  std::string param;
  double from = 0.0, to = 0.0;  ///< SI, as the settings
  int steps = 0;
  SweepMode mode = SweepMode::kFix;
};

SweepMode parseSweepMode(const std::string& text);  ///< "fix", "upper" or "lower"
std::string toString(SweepMode mode);

/// The points of the sweep on `problem` (the problem with the study's own settings). Throws
/// std::invalid_argument naming what is wrong: an unknown parameter (with those that
/// exist), steps < 1, from == to with steps > 1, or a value outside the parameter's bounds.
std::vector<StudyPoint> sweepPoints(const TrajectoryProblem& problem, const SweepSpec& spec);

/// Whether each point's constraint is looser than the one before it (an upper bound moving
/// up, a lower bound moving down): then the earlier solution is feasible for the later
/// point, and its optimum can only be as good or better.
bool eachPointLooser(const SweepSpec& spec);

/// dJ*/d(value) of the swept parameter from a solve's sensitivity report: with `fix` its
/// derivative as a fixed parameter; with `upper` (`lower`) that bound's multiplier when the
/// parameter is at it, else 0 (an inactive bound costs nothing). NaN if the report lacks it.
double sweptSensitivity(const SweepSpec& spec, const std::vector<ParameterSensitivity>& report);

/// The index of parameter `name` in the problem's plant, or -1.
int paramIndex(const TrajectoryProblem& problem, const std::string& name);

}  // namespace coopt::study
