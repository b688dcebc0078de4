#include "coopt/study/pareto_measure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "coopt/problem_terms.h"

namespace coopt::study {
namespace {

constexpr double kPeakFraction = 0.1;  // a tenth of the unconstrained peak: far along, usually still feasible
constexpr int kMaxCornerParams = 12;   // 4096 corners at most for a design constraint's default end
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int indexIn(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string unitOf(const std::vector<std::string>& units, int i) {
  return i < static_cast<int>(units.size()) ? units[i] : "";
}

// The problem's named constraints that can be a measure (one output, not a path constraint),
// and the others, in the NLP's order.
struct Candidates {
  std::vector<const NamedConstraint*> measures;
  std::vector<const NamedConstraint*> path;  // a value per node
  std::vector<const NamedConstraint*> vector;  // more than one output
};

Candidates candidates(const TrajectoryProblem& p) {
  Candidates c;
  for (const PathConstraint& t : p.path_constraints) c.path.push_back(&t);
  std::vector<const NamedConstraint*> once;
  for (const BoundaryConstraint& t : p.boundary_constraints) once.push_back(&t);
  for (const DesignConstraint& t : p.design_constraints) once.push_back(&t);
  for (const NamedConstraint* t : once) (t->function->numOutputs() == 1 ? c.measures : c.vector).push_back(t);
  return c;
}

// Index of a constraint among path, boundary, design (io::constraintNames' order).
int constraintIndex(const TrajectoryProblem& p, const std::string& name) {
  int i = 0;
  for (const PathConstraint& t : p.path_constraints) {
    if (t.name == name) return i;
    ++i;
  }
  for (const BoundaryConstraint& t : p.boundary_constraints) {
    if (t.name == name) return i;
    ++i;
  }
  for (const DesignConstraint& t : p.design_constraints) {
    if (t.name == name) return i;
    ++i;
  }
  return -1;
}

const NamedConstraint* findConstraint(const TrajectoryProblem& p, const std::string& name) {
  for (const PathConstraint& t : p.path_constraints)
    if (t.name == name) return &t;
  for (const BoundaryConstraint& t : p.boundary_constraints)
    if (t.name == name) return &t;
  for (const DesignConstraint& t : p.design_constraints)
    if (t.name == name) return &t;
  return nullptr;
}

// A bound of 1e20 or more is none (coopt::kInf).
bool bounded(double b) { return std::abs(b) < 1e19; }

// c(p) at p; the function reads the first numParams() parameters.
double designValue(const TermFunction& f, const Eigen::VectorXd& p) {
  double out = kNaN;
  f.evaluate(p.data(), &out);
  return out;
}

}  // namespace

std::vector<std::string> measureNames(const TrajectoryProblem& problem) {
  std::vector<std::string> names;
  for (const std::string& u : problem.plant->inputNames()) names.push_back("peak:" + u);
  for (const std::string& p : problem.plant->paramNames()) names.push_back(p);
  for (const NamedConstraint* c : candidates(problem).measures) names.push_back(c->name);
  return names;
}

ParetoMeasure parseMeasure(const TrajectoryProblem& problem, const std::string& text) {
  ParetoMeasure m;
  m.name = text;
  std::string why;
  if (text.rfind("peak:", 0) == 0) {
    m.kind = ParetoMeasure::Kind::kPeakInput;
    m.index = indexIn(problem.plant->inputNames(), text.substr(5));
    if (m.index >= 0) m.unit = unitOf(problem.input_units, m.index);
  } else if ((m.index = indexIn(problem.plant->paramNames(), text)) >= 0) {
    m.kind = ParetoMeasure::Kind::kParam;
    m.unit = unitOf(problem.param_units, m.index);
  } else if (const NamedConstraint* c = findConstraint(problem, text)) {
    const Candidates all = candidates(problem);
    if (std::find(all.measures.begin(), all.measures.end(), c) != all.measures.end()) {
      m.kind = ParetoMeasure::Kind::kConstraint;
      m.index = constraintIndex(problem, text);
      m.unit = c->unit;
      m.function = c->function;
    } else {
      m.index = -1;
      why = std::find(all.path.begin(), all.path.end(), c) != all.path.end()
                ? "'" + text + "' is a path constraint, with a value at every node, not one value"
                : "'" + text + "' has " + std::to_string(c->function->numOutputs()) + " outputs, not one";
    }
  }
  if (m.index < 0) {
    std::string names;
    for (const std::string& n : measureNames(problem)) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--objectives: " + (why.empty() ? "unknown measure '" + text + "'" : why) +
                                " (the measures of " + problem.name + ": " + names +
                                "; peak:<input>, a design parameter, or a design, boundary or integral "
                                "constraint with one output)");
  }
  return m;
}

double measureValue(const ParetoMeasure& m, const Trajectory& t) {
  if (m.kind == ParetoMeasure::Kind::kParam) return t.p(m.index);
  if (m.kind == ParetoMeasure::Kind::kPeakInput) return t.u.col(m.index).cwiseAbs().maxCoeff();
  if (!m.function) throw std::logic_error("the measure " + m.name + " has no function to evaluate");
  const TermFunction& f = *m.function;
  if (t.numKnots() == 0 || t.p.size() < f.numParams()) return kNaN;
  Eigen::VectorXd args(f.numArguments());
  if (f.arguments() == TermArguments::kDesign) {
    args = t.p.head(f.numParams());
  } else {  // [x_0 | x_N | p | t_f], each the function's own leading entries
    const int n = f.numStates(), np = f.numParams();
    if (t.x.cols() < n) return kNaN;
    args.head(n) = t.x.row(0).head(n).transpose();
    args.segment(n, n) = t.x.row(t.numKnots() - 1).head(n).transpose();
    args.segment(2 * n, np) = t.p.head(np);
    args(2 * n + np) = t.duration();
  }
  double out = kNaN;
  f.evaluate(args.data(), &out);
  return out;
}

double measureValue(const ParetoMeasure& m, const RunSummary& run) {
  if (m.kind == ParetoMeasure::Kind::kParam)
    return m.index < run.params.size() ? run.params(m.index) : kNaN;
  if (m.kind == ParetoMeasure::Kind::kConstraint) {
    for (const ConstraintSensitivity& c : run.constraints)
      if (c.name == m.name && c.output == 0) return c.value;
    return kNaN;
  }
  const size_t i = static_cast<size_t>(m.index);
  const auto peak = i < run.problem.input_names.size() ? run.input_peaks.find(run.problem.input_names[i]) : run.input_peaks.end();
  return peak == run.input_peaks.end() ? kNaN : peak->second;
}

ProblemEdit epsilonEdit(const ParetoMeasure& m, const TrajectoryProblem& problem, double eps) {
  const auto refuse = [&](double lo, double hi) {
    std::ostringstream s;
    s.precision(10);
    s << m.name << " <= " << eps << " leaves no value within its bounds [" << lo << ", " << hi << "]";
    throw std::invalid_argument(s.str());
  };
  if (m.kind == ParetoMeasure::Kind::kConstraint) {
    const NamedConstraint* c = findConstraint(problem, m.name);
    if (!c || c->lower.size() != 1) throw std::invalid_argument(problem.name + " has no constraint " + m.name + " with one output");
    const double lo = c->lower(0), hi = c->upper(0);
    const double new_hi = std::min(hi, eps);
    if (!std::isfinite(eps) || lo > new_hi) refuse(lo, hi);
    return edit::ConstraintBounds{m.name, lo, new_hi};
  }
  const Box& box = m.kind == ParetoMeasure::Kind::kParam ? problem.param_bounds : problem.input_bounds;
  const double lo = box.lower(m.index), hi = box.upper(m.index);
  const double new_lo = m.kind == ParetoMeasure::Kind::kParam ? lo : std::max(lo, -eps);
  const double new_hi = std::min(hi, eps);
  if (!std::isfinite(eps) || new_lo > new_hi) refuse(lo, hi);
  const std::string name = m.kind == ParetoMeasure::Kind::kParam ? problem.plant->paramNames()[m.index]
                                                                 : problem.plant->inputNames()[m.index];
  return edit::Bounds{name, new_lo, new_hi};
}

double defaultFrontEnd(const ParetoMeasure& m, const TrajectoryProblem& problem, double unconstrained) {
  if (m.kind == ParetoMeasure::Kind::kParam) return problem.param_bounds.lower(m.index);
  if (m.kind == ParetoMeasure::Kind::kPeakInput) return kPeakFraction * unconstrained;
  const NamedConstraint* c = findConstraint(problem, m.name);
  const double lower = c && c->lower.size() == 1 && bounded(c->lower(0)) ? c->lower(0) : kNaN;
  double end = kPeakFraction * unconstrained;
  if (m.function && m.function->arguments() == TermArguments::kDesign) {
    const int n = m.function->numParams();
    const Eigen::VectorXd lo = problem.param_bounds.lower.head(n), hi = problem.param_bounds.upper.head(n);
    if (n <= kMaxCornerParams && lo.allFinite() && hi.allFinite()) {
      double least = std::numeric_limits<double>::infinity();
      Eigen::VectorXd p(n);
      for (long corner = 0; corner < (1L << n); ++corner) {
        for (int i = 0; i < n; ++i) p(i) = (corner >> i) & 1 ? hi(i) : lo(i);
        const double v = designValue(*m.function, p);
        if (std::isfinite(v)) least = std::min(least, v);
      }
      if (std::isfinite(least)) end = least;
    }
  }
  return std::isnan(lower) ? end : std::max(end, lower);
}

double frontEnd(const ParetoMeasure& m, const TrajectoryProblem& problem, double unconstrained, std::optional<double> to,
                const std::string& to_name) {
  const double end = to ? *to : defaultFrontEnd(m, problem, unconstrained);
  if (end < unconstrained) return end;
  const auto number = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::string(buf);
  };
  const std::string unit = m.unit.empty() ? "" : " " + m.unit;
  throw std::invalid_argument((to ? to_name + " " + number(end) : "the front's end, " + number(end) + unit + ",") +
                              " is not below " + m.name + " at the unconstrained optimum, " + number(unconstrained) +
                              unit + ": there is no front to trace");
}

}  // namespace coopt::study
