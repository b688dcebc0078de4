#include "coopt/study/pareto_measure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>


namespace coopt::study {
namespace {

constexpr double kPeakFraction = 0.1;  // a tenth of the unconstrained peak: far along, usually still feasible

int indexIn(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string unitOf(const std::vector<std::string>& units, int i) {
  return i < static_cast<int>(units.size()) ? units[i] : "";
}

}  // namespace

std::vector<std::string> measureNames(const TrajectoryProblem& problem) {
  std::vector<std::string> names;
  for (const std::string& u : problem.plant->inputNames()) names.push_back("peak:" + u);
  for (const std::string& p : problem.plant->paramNames()) names.push_back(p);
  return names;
}

ParetoMeasure parseMeasure(const TrajectoryProblem& problem, const std::string& text) {
  ParetoMeasure m;
  m.name = text;
  if (text.rfind("peak:", 0) == 0) {
    m.kind = ParetoMeasure::Kind::kPeakInput;
    m.index = indexIn(problem.plant->inputNames(), text.substr(5));
    if (m.index >= 0) m.unit = unitOf(problem.input_units, m.index);
  } else {
    m.kind = ParetoMeasure::Kind::kParam;
    m.index = indexIn(problem.plant->paramNames(), text);
    if (m.index >= 0) m.unit = unitOf(problem.param_units, m.index);
  }
  if (m.index < 0) {
    std::string names;
    for (const std::string& n : measureNames(problem)) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--objectives: unknown measure '" + text + "' (the measures of " + problem.name +
                                ": " + names + ")");
  }
  return m;
}

double measureValue(const ParetoMeasure& m, const Trajectory& t) {
  if (m.kind == ParetoMeasure::Kind::kParam) return t.p(m.index);
  return t.u.col(m.index).cwiseAbs().maxCoeff();
}

double measureValue(const ParetoMeasure& m, const RunSummary& run) {
  if (m.kind == ParetoMeasure::Kind::kParam)
    return m.index < run.params.size() ? run.params(m.index) : std::numeric_limits<double>::quiet_NaN();
  const size_t i = static_cast<size_t>(m.index);
  const auto peak = i < run.problem.input_names.size() ? run.input_peaks.find(run.problem.input_names[i]) : run.input_peaks.end();
  return peak == run.input_peaks.end() ? std::numeric_limits<double>::quiet_NaN() : peak->second;
}

edit::Bounds epsilonEdit(const ParetoMeasure& m, const TrajectoryProblem& problem, double eps) {
  const Box& box = m.kind == ParetoMeasure::Kind::kParam ? problem.param_bounds : problem.input_bounds;
  const double lo = box.lower(m.index), hi = box.upper(m.index);
  const double new_lo = m.kind == ParetoMeasure::Kind::kParam ? lo : std::max(lo, -eps);
  const double new_hi = std::min(hi, eps);
  if (!std::isfinite(eps) || new_lo > new_hi) {
    std::ostringstream s;
    s.precision(10);
    s << m.name << " <= " << eps << " leaves no value within its bounds [" << lo << ", " << hi << "]";
    throw std::invalid_argument(s.str());
  }
  const std::string name = m.kind == ParetoMeasure::Kind::kParam ? problem.plant->paramNames()[m.index]
                                                                 : problem.plant->inputNames()[m.index];
  return {name, new_lo, new_hi};
}

double defaultFrontEnd(const ParetoMeasure& m, const TrajectoryProblem& problem, double unconstrained) {
  if (m.kind == ParetoMeasure::Kind::kParam) return problem.param_bounds.lower(m.index);
  return kPeakFraction * unconstrained;
}

}  // namespace coopt::study
