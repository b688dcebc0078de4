// coopt/study/sweep.h: a design sweep solved: the points of a SweepSpec (sweep_plan.h) in
// sequence, each from the last verified one, each with the solver's own dJ*/d(value).
//
//   coopt::study::SweepResult s = coopt::study::sweep(setup, {"alpha_m", 0.010, 0.030, 9}, observer);
//   for (const auto& row : s.results) ...  // row.value, row.run.solver.objective, row.sensitivity
#pragma once

#include <vector>

#include "coopt/study/continuation.h"
#include "coopt/study/sweep_plan.h"

namespace coopt::study {

/// A later point whose optimum is worse than an earlier one's though its bound is looser:
/// the earlier solution was feasible for it, so the solver found a worse local optimum
/// there, not what the design costs.
struct WorseLocalOptimum {
  int point = 0;   ///< the worse point's index
  int better = 0;  ///< the earlier point it is worse than
};

struct SweepResult {
  std::vector<StudyPoint> points;
  std::vector<PointResult> results;        ///< in point order; sensitivity filled where converged
  std::vector<WorseLocalOptimum> worse;    ///< only for sweeps whose points loosen (eachPointLooser)
};

/// Plans, checks and solves the sweep on `setup` (throws std::invalid_argument for a bad
/// spec or a point that does not apply, before anything is solved). `observer` sees each
/// point as it is solved, its sensitivity already set. A resumed sweep passes the points it
/// finished before (their rows' sensitivities set); interrupted, results stop at the
/// interrupted point (continuation.h).
SweepResult sweep(const SolveSetup& setup, const SweepSpec& spec, ContinuationObserver& observer,
                  const FinishedPoints& finished = {});

/// The points of `results` worse than an earlier verified one with a tighter bound (see
/// WorseLocalOptimum); empty unless eachPointLooser(spec).
std::vector<WorseLocalOptimum> worseLocalOptima(const SweepSpec& spec, const std::vector<PointResult>& results);

}  // namespace coopt::study
