// coopt/study/pareto_front.h: an epsilon-constraint Pareto front of (F1, F2), both minimised. Point 0
// is the unconstrained F1 optimum; points 1..K-1 bound F2 by epsilons stepping from its
// value there down to the front's end, each starting from the point before.
#pragma once

#include <utility>
#include <vector>

#include "coopt/study/pareto_measure.h"
#include "coopt/study/study_point.h"

namespace coopt::study {

/// A Pareto point's row: the solve, its F2, and whether it is on the front.
struct ParetoRow {
  PointResult result;  ///< result.value is the epsilon; result.objective is F1
  double f2 = PointResult::kNaN;
  bool dominated = false;  ///< another verified point is no worse in both and better in one
  bool onFront() const { return result.verified() && !dominated; }
};

/// dominated[i]: some j has f1_j <= f1_i and f2_j <= f2_i, one of them strictly. Exact
/// comparisons: two solves of the same optimum that differ in the last digits keep only one.
std::vector<bool> dominatedPoints(const std::vector<std::pair<double, double>>& objectives);

/// Marks the dominated rows among the verified ones (unverified rows are never on the front
/// and dominate nothing).
void markDominated(std::vector<ParetoRow>& rows);

/// The K points of the front on `problem` (K >= 2), from F2 = start (the unconstrained
/// optimum, point 0, which has no setting) to F2 <= end. Throws std::invalid_argument if
/// an epsilon leaves no feasible bound (epsilonEdit).
std::vector<StudyPoint> paretoPoints(const TrajectoryProblem& problem, const ParetoMeasure& measure, double start,
                                     double end, int points);

}  // namespace coopt::study
