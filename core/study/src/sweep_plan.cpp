#include "coopt/study/sweep_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace coopt::study {

SweepMode parseSweepMode(const std::string& text) {
  if (text == "fix") return SweepMode::kFix;
  if (text == "upper") return SweepMode::kUpper;
  if (text == "lower") return SweepMode::kLower;
  throw std::invalid_argument("sweep mode '" + text + "' is not one of: fix, upper, lower");
}

std::string toString(SweepMode mode) {
  switch (mode) {
    case SweepMode::kFix: return "fix";
    case SweepMode::kUpper: return "upper";
    case SweepMode::kLower: return "lower";
  }
  return "fix";
}

bool eachPointLooser(const SweepSpec& spec) {
  return (spec.mode == SweepMode::kUpper && spec.to > spec.from) ||
         (spec.mode == SweepMode::kLower && spec.to < spec.from);
}

double sweptSensitivity(const SweepSpec& spec, const std::vector<ParameterSensitivity>& report) {
  for (const ParameterSensitivity& s : report) {
    if (s.name != spec.param || s.kind == "model constant") continue;
    if (s.kind == "fixed") return s.derivative;  // lo = hi: moving the one bound moves the value
    if (spec.mode == SweepMode::kUpper) return s.kind == "upper bound" ? s.derivative : 0.0;
    if (spec.mode == SweepMode::kLower) return s.kind == "lower bound" ? s.derivative : 0.0;
    return std::numeric_limits<double>::quiet_NaN();  // fix mode, yet not fixed: not this sweep's solve
  }
  return std::numeric_limits<double>::quiet_NaN();
}

int paramIndex(const TrajectoryProblem& problem, const std::string& name) {
  const std::vector<std::string> names = problem.plant->paramNames();
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::vector<StudyPoint> sweepPoints(const TrajectoryProblem& problem, const SweepSpec& spec) {
  const int p = paramIndex(problem, spec.param);
  if (p < 0) {
    std::string names;
    for (const std::string& n : problem.plant->paramNames()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--param " + spec.param + ": " + problem.name + " has no such parameter (it has: " +
                                names + ")");
  }
  if (spec.steps < 1) throw std::invalid_argument("--steps " + std::to_string(spec.steps) + ": at least 1");
  if (!std::isfinite(spec.from) || !std::isfinite(spec.to))
    throw std::invalid_argument("--from and --to must be finite numbers");
  if (spec.from == spec.to && spec.steps > 1)
    throw std::invalid_argument("--from equals --to: " + std::to_string(spec.steps) +
                                " steps would solve the same point again and again");
  const double lo = problem.param_bounds.lower(p), hi = problem.param_bounds.upper(p);
  for (const double v : {spec.from, spec.to})
    if (v < lo || v > hi) {
      std::ostringstream m;
      m.precision(10);
      m << "--param " << spec.param << ": " << v << " lies outside its bounds [" << lo << ", " << hi
        << "] (SI; widen them with --set bounds." << spec.param << "=LO:HI)";
      throw std::invalid_argument(m.str());
    }
  std::vector<StudyPoint> points;
  for (int k = 0; k < spec.steps; ++k) {
    StudyPoint point;
    point.index = k;
    // The ends exactly as given, not as from + (to - from) * 1, so the last point is on a bound if asked.
    point.value = k == 0 ? spec.from
                         : k == spec.steps - 1 ? spec.to : spec.from + (spec.to - spec.from) * k / (spec.steps - 1);
    if (spec.mode == SweepMode::kFix) point.edits = {edit::FixParameter{spec.param, point.value}};
    if (spec.mode == SweepMode::kUpper) point.edits = {edit::Bounds{spec.param, lo, point.value}};
    if (spec.mode == SweepMode::kLower) point.edits = {edit::Bounds{spec.param, point.value, hi}};
    point.warm_from = k - 1;
    points.push_back(point);
  }
  return points;
}

}  // namespace coopt::study
