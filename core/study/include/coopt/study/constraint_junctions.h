// coopt/study/constraint_junctions.h: where a state bound or a path constraint becomes
// active or stops being active (the junctions of a constrained arc), estimated from a
// solution so that a refined mesh can put knots there.
//
//   std::vector<coopt::study::ConstraintJunction> j = coopt::study::constraintJunctions(
//       CollocatedTrajectory(plant, transcription, nodes), problem);
//   for (const auto& w : j) ... w.what, w.time, w.entering
//
// At a junction the solution's derivatives jump (the input kinks where an arc begins), so
// no polynomial across it keeps its order; a knot on it lets each side be smooth. An arc
// is a run of at least min_arc_knots knots within `active` of a bound (relative to
// max(1, |bound|)). An interior point creeps up to its bound (the floor's gap is ~1e-6 m
// over the knots before its arc), so the junction is taken from the two nearest knots
// clearly off it (clearly_off times `active`): a first-order state or path constraint
// meets its bound tangentially, the gap ~ (t - t_j)^2, and sqrt(gap) is extrapolated to
// zero. Knots only: Hermite-Simpson's midpoints and lglN's interior nodes need not lie on
// an arc the knots ride.
//
// Pitfalls: an arc that starts or ends at t = 0 or t_f has no junction there; inputs are
// left to coopt/study/input_switches.h; a touch at one knot is not an arc.
#pragma once

#include <string>
#include <vector>

#include "coopt/collocated_trajectory.h"
#include "coopt/trajectory_problem.h"

namespace coopt::study {

struct ConstraintJunction {
  std::string what;       ///< "state NAME" or "path NAME[k]"
  bool entering = false;  ///< the arc begins here (else ends)
  double time = 0.0;      ///< the estimate [s]
  double bracket_start = 0.0, bracket_end = 0.0;  ///< the knots of the interval that holds it [s]
};

struct JunctionDetection {
  /// A value within this of its bound (times max(1, |bound|)) is on it.
  double active = 1e-6;
  /// A run of fewer knots on a bound is a touch, not an arc.
  int min_arc_knots = 2;
  /// Knots this many times `active` from the bound are off it, for the extrapolation.
  double clearly_off = 100.0;
};

/// The junctions of every state bound and path constraint output of `problem`, in time order.
std::vector<ConstraintJunction> constraintJunctions(const CollocatedTrajectory& trajectory,
                                                    const TrajectoryProblem& problem,
                                                    const JunctionDetection& detection = {});

}  // namespace coopt::study
