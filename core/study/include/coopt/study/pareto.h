// coopt/study/pareto.h: an epsilon-constraint Pareto front solved. Point 0 is the
// unconstrained optimum (it says where the front starts: F2 there); points 1..K-1 bound F2 by
// epsilons stepping down to the front's end (pareto_front.h plans them), each solved from
// the last verified point before it.
//
//   ParetoAnchor a = solveParetoAnchor(setup, measure);          // throws for bad input
//   if (!a.row.result.verified()) ...                             // no front without it
//   auto points = paretoPoints(setup.problem, measure, a.start, end, 9);
//   std::vector<ParetoRow> rows = solveParetoFront(setup, measure, a, points, observer);
#pragma once

#include <vector>

#include "coopt/study/continuation.h"
#include "coopt/study/pareto_front.h"

namespace coopt::study {

struct ParetoAnchor {
  SolveReport report;  ///< the unconstrained solve
  ParetoRow row;       ///< its row: value and f2 are F2 at the optimum
  double start = PointResult::kNaN;  ///< F2 at the unconstrained optimum, NaN if it has no iterate
};

/// Solves point 0. Throws std::invalid_argument for bad input, including an option Ipopt refuses.
ParetoAnchor solveParetoAnchor(const SolveSetup& setup, const ParetoMeasure& measure);

/// Solves points[1..] (points[0] is the anchor) in sequence from the anchor's solution,
/// measures each one's F2 and marks the dominated rows. rows[0] is the anchor's. `observer`
/// sees each point as it is solved (the anchor is not shown again). Throws like solveInSequence.
/// A resumed front passes the points it finished before; interrupted, the rows stop at the
/// interrupted point (continuation.h).
std::vector<ParetoRow> solveParetoFront(const SolveSetup& setup, const ParetoMeasure& measure, const ParetoAnchor& anchor,
                                        const std::vector<StudyPoint>& points, ContinuationObserver& observer,
                                        const FinishedPoints& finished = {});

/// The anchor of a resumed front from what its first run kept: point 0's row and its saved
/// solution (a verified point 0 only).
ParetoAnchor keptParetoAnchor(const ParetoMeasure& measure, const PointResult& row, WarmPoint solution);

}  // namespace coopt::study
