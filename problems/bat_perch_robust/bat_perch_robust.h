// bat_perch_robust/bat_perch_robust.h: one set of link masses for the thesis' perch
// (bat_perch/bat_perch.h) from three starts, as three tasks sharing the design
// (coopt/co_design_problem.h):
//   thesis    q_y(0) = -pi/3, qd_y(0) = 0: the thesis' own start, best masses (10, 10, 30) g
//   steep     q_y(0) = -1.3 rad, qd_y(0) = 0: already pitched further, the same best masses
//   backspin  q_y(0) = -pi/3, qd_y(0) = +3 rad/s: pitching the wrong way at the start; its
//             best wings are heavier (about 10.8 g: `coopt solve bat_perch --set
//             initial.qd_y=3 --set knots=121`), so the tasks' best designs differ and sharing has a price.
// Each task ends as the thesis' does (inverted, at rest at the perch); all minimise t_f.
#pragma once

#include <string>

#include "coopt/co_design_problem.h"
#include "coopt/problem_registry.h"

namespace coopt {
namespace bat_perch_robust {

/// The bat perch from q_y(0) = pitch, qd_y(0) = rate (named `name`).
TrajectoryProblem makeTask(const std::string& name, double pitch, double rate);

/// The three tasks above, weight 1 each, combined as given.
CoDesignProblem makeProblem(TaskCombination combination = TaskCombination::kWeightedSum);

}  // namespace bat_perch_robust

namespace problems {
void register_bat_perch_robust(ProblemRegistry& registry);
}  // namespace problems
}  // namespace coopt
