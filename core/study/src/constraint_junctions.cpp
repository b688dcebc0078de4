#include "coopt/study/constraint_junctions.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "coopt/problem_terms.h"

namespace coopt::study {
namespace {

// One bounded quantity along the trajectory: its value at time t on interval i.
using Quantity = std::function<double(int interval, double t)>;

// How far q is inside its nearer finite bound, relative (negative: outside); +inf for none.
struct BoundGap {
  double lower, upper;
  double operator()(double q) const {
    double gap = INFINITY;
    if (lower > -kInf) gap = std::min(gap, (q - lower) / std::max(1.0, std::abs(lower)));
    if (upper < kInf) gap = std::min(gap, (upper - q) / std::max(1.0, std::abs(upper)));
    return gap;
  }
};

// Where the gap g(t) to the bound closes, from the two knots a, b (a farther from the arc)
// clearly off it: a state or path constraint of first order meets its bound tangentially,
// g ~ (t - t_j)^2, so sqrt(g) is linear in t; clamped to [t_b, t_on], the first knot on it.
double tangentialMeeting(double ta, double ga, double tb, double gb, double t_on) {
  const double ra = std::sqrt(std::max(ga, 0.0)), rb = std::sqrt(std::max(gb, 0.0));
  if (!(ra > rb)) return t_on;
  const double t = tb + rb * (tb - ta) / (ra - rb);
  return std::clamp(t, std::min(tb, t_on), std::max(tb, t_on));
}

// The junction at t, bracketed by the knots of the interval that holds it. (Not by the
// knots clearly off and first on: an interior point can hover within 1e-4 of a bound for
// many intervals, as the Goddard rocket's mass after burn-out, 0.07 to 0.18 s.)
ConstraintJunction junctionAt(const CollocatedTrajectory& c, const std::string& what, bool entering, double t) {
  const int i = c.intervalAt(t);
  return {what, entering, t, c.knotTime(i), c.knotTime(i + 1)};
}

void addJunctions(const CollocatedTrajectory& c, const std::string& what, const Quantity& q, const BoundGap& gap,
                  const JunctionDetection& detection, std::vector<ConstraintJunction>& found) {
  const int n = c.numIntervals();
  std::vector<double> g(n + 1);
  for (int k = 0; k <= n; ++k) g[k] = gap(q(std::min(k, n - 1), c.knotTime(k)));
  const auto on = [&](int k) { return g[k] <= detection.active; };
  const auto off = [&](int k) { return g[k] >= detection.clearly_off * detection.active; };
  for (int k = 0; k <= n;) {
    if (!on(k)) {
      ++k;
      continue;
    }
    int end = k;
    while (end + 1 <= n && on(end + 1)) ++end;
    if (end - k + 1 >= detection.min_arc_knots) {
      // The two knots clearly off the bound nearest the arc on each side, if any.
      int b = k - 1;
      while (b >= 0 && !off(b)) --b;
      if (b >= 1 && off(b - 1)) {
        const double t = tangentialMeeting(c.knotTime(b - 1), g[b - 1], c.knotTime(b), g[b], c.knotTime(k));
        found.push_back(junctionAt(c, what, true, t));
      }
      int a = end + 1;
      while (a <= n && !off(a)) ++a;
      if (a + 1 <= n && off(a + 1)) {
        const double t = tangentialMeeting(c.knotTime(a + 1), g[a + 1], c.knotTime(a), g[a], c.knotTime(end));
        found.push_back(junctionAt(c, what, false, t));
      }
    }
    k = end + 1;
  }
}

}  // namespace

std::vector<ConstraintJunction> constraintJunctions(const CollocatedTrajectory& c, const TrajectoryProblem& problem,
                                                    const JunctionDetection& detection) {
  std::vector<ConstraintJunction> found;
  const int nx = c.plant().numStates(), nu = c.plant().numInputs();
  if (c.numIntervals() < 1) return found;
  Eigen::VectorXd x(nx), xdot(nx), u(nu);
  const Eigen::VectorXd& p = c.nodes().p;
  const Box& b = problem.state_bounds;
  const std::vector<std::string> names = c.plant().stateNames();
  for (int j = 0; j < nx && j < b.lower.size() && j < b.upper.size(); ++j) {
    const BoundGap gap{b.lower(j), b.upper(j)};
    if (!(gap.lower > -kInf) && !(gap.upper < kInf)) continue;
    const std::string name = j < static_cast<int>(names.size()) ? names[j] : std::to_string(j);
    addJunctions(c, "state " + name,
                 [&](int i, double t) {
                   c.evaluate(i, t, x, xdot, u);
                   return x(j);
                 },
                 gap, detection, found);
  }
  for (const PathConstraint& g : problem.path_constraints) {
    const TermFunction& f = *g.function;
    std::vector<double> args(f.numStates() + f.numInputs() + f.numParams() + 1), out(f.numOutputs());
    for (int o = 0; o < f.numOutputs(); ++o) {
      const BoundGap gap{g.lower(o), g.upper(o)};
      if (!(gap.lower > -kInf) && !(gap.upper < kInf)) continue;
      addJunctions(c, "path " + g.name + "[" + std::to_string(o) + "]",
                   [&](int i, double t) {
                     c.evaluate(i, t, x, xdot, u);
                     double* a = args.data();
                     a = std::copy_n(x.data(), f.numStates(), a);
                     a = std::copy_n(u.data(), f.numInputs(), a);
                     a = std::copy_n(p.data(), f.numParams(), a);
                     *a = t;
                     f.evaluate(args.data(), out.data());
                     return out[o];
                   },
                   gap, detection, found);
    }
  }
  std::sort(found.begin(), found.end(),
            [](const ConstraintJunction& a, const ConstraintJunction& b) { return a.time < b.time; });
  return found;
}

}  // namespace coopt::study
