#include "coopt/study/optimum_clusters.h"

#include <algorithm>
#include <cmath>

namespace coopt::study {
namespace {

bool sameObjective(double a, double b, double tolerance) {
  return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b));
}

bool sameDesign(const RunSummary& a, const RunSummary& b, double tolerance) {
  if (a.params.size() != b.params.size()) return false;
  for (Eigen::Index j = 0; j < a.params.size(); ++j) {
    const double width = a.problem.param_bounds.upper(j) - a.problem.param_bounds.lower(j);
    const double scale = std::isfinite(width) && width > 0.0 ? width : std::max(1.0, std::abs(a.params(j)));
    if (std::abs(a.params(j) - b.params(j)) > tolerance * scale) return false;
  }
  return true;
}

}  // namespace

std::vector<Optimum> clusterOptima(const std::vector<RunSummary>& runs, const ClusterTolerance& tol) {
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(runs.size()); ++i)
    if (runs[i].solver.converged() && std::isfinite(runs[i].solver.objective)) order.push_back(i);
  // Ties broken by index, so the same runs always give the same optima.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return runs[a].solver.objective < runs[b].solver.objective; });
  std::vector<Optimum> optima;
  for (const int i : order) {
    const RunSummary& run = runs[i];
    auto match = std::find_if(optima.begin(), optima.end(), [&](const Optimum& o) {
      const RunSummary& best = runs[o.members.front()];
      return sameObjective(best.solver.objective, run.solver.objective, tol.objective) && sameDesign(best, run, tol.design);
    });
    if (match == optima.end()) {
      optima.push_back({run.solver.objective, run.params, {}, 0, -1});
      match = optima.end() - 1;
    }
    match->members.push_back(i);
    if (run.verified) {
      if (match->best_verified < 0) match->best_verified = i;
      ++match->verified;
    }
  }
  return optima;
}

}  // namespace coopt::study
