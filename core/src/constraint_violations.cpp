#include "coopt/constraint_violations.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coopt {
namespace {

double outside(double v, double lo, double hi) {
  if (!std::isfinite(v)) return std::numeric_limits<double>::infinity();
  return std::max({lo - v, v - hi, 0.0});
}

}  // namespace

std::vector<Violation> largestViolations(PhaseCollocation& nlp, const double* z, int count, double threshold) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  Eigen::VectorXd lo(n), hi(n), glo(m), ghi(m), g(m);
  nlp.variableBounds(lo, hi);
  nlp.constraintBounds(glo, ghi);
  // Non-finite dynamics make constraints() fail: every row then counts as violated.
  if (!nlp.constraints(z, g.data())) g.setConstant(std::numeric_limits<double>::quiet_NaN());
  std::vector<std::pair<double, int>> all;  // (amount, index): rows first, then variables at m + i
  for (int r = 0; r < m; ++r) all.emplace_back(outside(g(r), glo(r), ghi(r)), r);
  for (int i = 0; i < n; ++i) all.emplace_back(outside(z[i], lo(i), hi(i)), m + i);
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Violation> out;
  for (const auto& [amount, index] : all) {
    if (static_cast<int>(out.size()) >= count || !(amount > threshold)) break;
    out.push_back({amount, index < m ? nlp.constraintLabel(index, z) : "bound on " + nlp.variableLabel(index - m, z)});
  }
  return out;
}

}  // namespace coopt
