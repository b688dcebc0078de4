#include "coopt/study/input_switches.h"

#include <algorithm>
#include <cmath>

#include <boost/math/quadrature/gauss.hpp>

namespace coopt::study {
namespace {

// The integral of input j from a to b over the transcription's polynomials, interval by
// interval (each a polynomial of degree <= 5, which 5-point Gauss-Legendre integrates exactly).
double inputIntegral(const CollocatedTrajectory& c, int j, double a, double b) {
  using Rule = boost::math::quadrature::gauss<double, 5>;
  const int nx = c.plant().numStates(), nu = c.plant().numInputs();
  Eigen::VectorXd x(nx), xdot(nx), u(nu);
  double total = 0.0;
  for (int i = c.intervalAt(a); i < c.numIntervals() && c.knotTime(i) < b; ++i) {
    const double lo = std::max(a, c.knotTime(i)), hi = std::min(b, c.knotTime(i + 1));
    if (!(hi > lo)) continue;
    total += Rule::integrate(
        [&](double s) {
          c.evaluate(i, 0.5 * (lo + hi) + 0.5 * (hi - lo) * s, x, xdot, u);
          return u(j);
        },
        -1.0, 1.0) *
             0.5 * (hi - lo);
  }
  return total;
}

}  // namespace

std::vector<InputSwitch> bangBangSwitches(const CollocatedTrajectory& c, const Box& bounds,
                                          const SwitchDetection& detection) {
  std::vector<InputSwitch> found;
  const Trajectory& nodes = c.nodes();
  const int nu = static_cast<int>(bounds.lower.size());
  if (nu != c.plant().numInputs() || bounds.upper.size() != bounds.lower.size()) return found;
  const int per_interval = c.nodesPerInterval() - 1;
  for (int j = 0; j < nu; ++j) {
    const double lo = bounds.lower(j), hi = bounds.upper(j);
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) continue;
    const double eps = detection.at_bound * (hi - lo);
    auto side = [&](int k) {  // +1 at the upper bound, -1 at the lower, 0 between
      const double v = nodes.u(k, j);
      return v >= hi - eps ? 1 : (v <= lo + eps ? -1 : 0);
    };
    int last = -1;  // the last node at a bound
    for (int k = 0; k < nodes.numKnots(); ++k) {
      const int s = side(k);
      if (s == 0) continue;
      if (last >= 0 && side(last) == -s &&
          (k - last) <= detection.max_ramp_intervals * per_interval) {
        InputSwitch w;
        w.input = j;
        w.from = s > 0 ? lo : hi;
        w.to = s > 0 ? hi : lo;
        w.ramp_start = nodes.t(last);
        w.ramp_end = nodes.t(k);
        const double impulse = inputIntegral(c, j, w.ramp_start, w.ramp_end);
        w.time = std::clamp((impulse + w.from * w.ramp_start - w.to * w.ramp_end) / (w.from - w.to), w.ramp_start,
                            w.ramp_end);
        found.push_back(w);
      }
      last = k;
    }
  }
  std::sort(found.begin(), found.end(), [](const InputSwitch& a, const InputSwitch& b) { return a.time < b.time; });
  return found;
}

}  // namespace coopt::study
