// study_table.h: a study's results as one CSV, a row per point, from a list of point
// results (solved here in sequence, or, later, merged from job folders). Every row carries
// what is needed to read it alone (names, units, the display scale), so rows from several
// runs can be concatenated.
#pragma once

#include <string>
#include <vector>

#include "pareto_front.h"
#include "study_point.h"
#include "sweep_plan.h"

namespace coopt {

/// What the rows of a study share, from the problem.
struct StudyColumns {
  std::string objective_name;
  std::string objective_display_unit;  ///< e.g. "ms"; empty: SI
  double objective_display_scale = 1.0;
  std::vector<std::string> param_names;
  std::string param_unit;  ///< display unit of the parameters, e.g. "g"
  double param_display_scale = 1.0;
};

StudyColumns studyColumns(const TrajectoryProblem& problem);

/// dJ*/dP from the objective curve itself: central differences between the nearest verified
/// neighbours, one-sided at the ends of a verified run; NaN where a point or both of its
/// neighbours are not verified. Points in sweep order.
std::vector<double> objectiveSlopes(const std::vector<PointResult>& points);

/// DIR/sweep.csv: index, param, mode, value (SI), value_display, display_unit,
/// display_scale, status, verified, objective_name, objective_display_unit,
/// objective_display_scale, objective (SI), t_f, one column per
/// parameter (SI), iterations, wall_time, warm_from, fd_slope and sensitivity (both dJ*/dP,
/// SI: from the curve, and from the solver's report).
void writeSweepTable(const std::string& path, const StudyColumns& columns, const SweepSpec& spec,
                     const std::vector<PointResult>& points);

/// DIR/pareto.csv: index, epsilon, status, verified, dominated, on_front, f1_name,
/// objective_display_unit, objective_display_scale, f1 (SI),
/// f2_name, f2 (SI), f2_unit, f2_display, f2_display_unit, display_unit, display_scale (of
/// the parameters), t_f, one column per parameter (SI), iterations, wall_time, warm_from.
void writeParetoTable(const std::string& path, const StudyColumns& columns, const ParetoMeasure& measure,
                      const std::vector<ParetoRow>& rows);

}  // namespace coopt
