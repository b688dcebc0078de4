// coopt/io/study_table.h: a study's results as one CSV, a row per point, from a list of
// point results (solved in sequence, or merged from job folders). Every row carries
// what is needed to read it alone (names, units, the display scale), so rows from several
// runs can be concatenated.
#pragma once

#include <string>
#include <vector>

#include "coopt/study/pareto_front.h"
#include "coopt/study/study_point.h"
#include "coopt/study/sweep_plan.h"

namespace coopt::io {

/// What the rows of a study share: the problem's names and display units.
using StudyColumns = study::ProblemIdentity;

/// dJ*/dP from the objective curve itself: central differences between the nearest verified
/// neighbours, one-sided at the ends of a verified run; NaN where a point or both of its
/// neighbours are not verified. Points in sweep order.
std::vector<double> objectiveSlopes(const std::vector<study::PointResult>& points);

/// DIR/sweep.csv: index, param, mode, value (SI), value_display, display_unit,
/// display_scale, status, verified, objective_name, objective_display_unit,
/// objective_display_scale, objective (SI), t_f, one column per
/// parameter (SI), iterations, wall_time, warm_from, fd_slope and sensitivity (both dJ*/dP,
/// SI: from the curve, and from the solver's report).
/// The same table as text (what Python's coopt.sweep returns beside its rows).
std::string sweepTable(const StudyColumns& columns, const study::SweepSpec& spec,
                       const std::vector<study::PointResult>& points);
void writeSweepTable(const std::string& path, const StudyColumns& columns, const study::SweepSpec& spec,
                     const std::vector<study::PointResult>& points);

/// DIR/pareto.csv: index, epsilon, status, verified, dominated, on_front, f1_name,
/// objective_display_unit, objective_display_scale, f1 (SI),
/// f2_name, f2 (SI), f2_unit, f2_display, f2_display_unit, display_unit, display_scale (of
/// the parameters), t_f, one column per parameter (SI), iterations, wall_time, warm_from.
/// The same table as text.
std::string paretoTable(const StudyColumns& columns, const study::ParetoMeasure& measure,
                        const std::vector<study::ParetoRow>& rows);
void writeParetoTable(const std::string& path, const StudyColumns& columns, const study::ParetoMeasure& measure,
                      const std::vector<study::ParetoRow>& rows);

}  // namespace coopt::io
