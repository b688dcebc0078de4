#include "coopt/study/pareto_front.h"

#include <stdexcept>

namespace coopt::study {

std::vector<bool> dominatedPoints(const std::vector<std::pair<double, double>>& f) {
  std::vector<bool> dominated(f.size(), false);
  for (size_t i = 0; i < f.size(); ++i)
    for (size_t j = 0; j < f.size() && !dominated[i]; ++j)
      dominated[i] = j != i && f[j].first <= f[i].first && f[j].second <= f[i].second &&
                     (f[j].first < f[i].first || f[j].second < f[i].second);
  return dominated;
}

void markDominated(std::vector<ParetoRow>& rows) {
  std::vector<std::pair<double, double>> f;
  std::vector<size_t> verified;
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i].dominated = false;
    if (!rows[i].result.verified()) continue;
    verified.push_back(i);
    f.emplace_back(rows[i].result.run.solver.objective, rows[i].f2);
  }
  const std::vector<bool> dominated = dominatedPoints(f);
  for (size_t k = 0; k < verified.size(); ++k) rows[verified[k]].dominated = dominated[k];
}

std::vector<StudyPoint> paretoPoints(const TrajectoryProblem& problem, const ParetoMeasure& measure, double start,
                                     double end, int count) {
  if (count < 2) throw std::invalid_argument("--points " + std::to_string(count) + ": at least 2");
  std::vector<StudyPoint> points;
  for (int k = 0; k < count; ++k) {
    StudyPoint point;
    point.index = k;
    point.value = k == count - 1 ? end : start + (end - start) * k / (count - 1);
    if (k > 0) point.edits = {epsilonEdit(measure, problem, point.value)};
    point.warm_from = k - 1;
    points.push_back(point);
  }
  return points;
}

}  // namespace coopt::study
