// coopt/study/study_point.h: one point of a study (a design sweep or a Pareto front) as a
// small value: its index, the edits that make it from the study's setup, and which point it
// starts from. The same value is solved in process (coopt/study/continuation.h, each point
// warm-started from its neighbour) or written as an independent job (coopt/io/job_list.h).
#pragma once

#include <limits>
#include <vector>

#include "coopt/study/problem_edit.h"
#include "coopt/study/solve_report.h"
#include "coopt/study/warm_point.h"

namespace coopt::study {

struct StudyPoint {
  int index = 0;
  double value = std::numeric_limits<double>::quiet_NaN();  ///< the swept value, or a Pareto point's epsilon (SI)
  std::vector<ProblemEdit> edits;  ///< applied after the study's own
  int warm_from = -1;              ///< the point whose solution it starts from; -1: the setup's start
};

/// What a solved point contributes to its study's table.
struct PointResult {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int index = 0;
  double value = kNaN;        ///< as StudyPoint::value
  int warm_from = -1;         ///< the point it actually started from (after any fallback)
  double sensitivity = kNaN;  ///< dJ*/d(value) as the solver reports it; NaN until a study sets it
  RunSummary run;             ///< run.solver.status is kNotSolved if the point never ran

  bool converged() const { return run.solver.converged(); }
  bool verified() const { return run.good(); }
};

/// The study's setup with the point's edits applied (and its warm start, if given: a
/// neighbour's optimum, with its multipliers if it has them). Throws std::invalid_argument
/// for an edit that does not apply.
SolveSetup pointSetup(const SolveSetup& study, const StudyPoint& point, const WarmPoint* warm_start);

/// The table row of a point from its report (the sensitivity is left to the study, which
/// knows the parameter it varies).
PointResult pointResult(const StudyPoint& point, const SolveReport& report, int warm_from);

}  // namespace coopt::study
