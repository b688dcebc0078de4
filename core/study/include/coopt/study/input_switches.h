// coopt/study/input_switches.h: where a bounded input jumps from one bound to the other
// (bang-bang), estimated from a solution so that a refined mesh can put knots there.
//
//   std::vector<coopt::study::InputSwitch> s =
//       coopt::study::bangBangSwitches(CollocatedTrajectory(plant, transcription, nodes), bounds);
//   for (const auto& w : s) ... w.time, w.ramp_start, w.ramp_end
//
// A polynomial input cannot jump: across a switch it ramps over whole intervals, from a
// node at one bound to a node at the other. The optimum on that mesh still carries the
// impulse the jump would, int u dt over the ramp, since the states after it depend on it.
// So the switch time is the one at which a jump from the first bound to the second gives
// that same impulse: with v0, v1 the bounds and [a, b] the ramp,
//   t_s = (int_a^b u dt + v0 a - v1 b) / (v0 - v1),
// which sits inside the ramp and does not lean towards its knots (the ramp's mid-level
// crossing would). The error of the time optimum that a ramp of width w costs is O(w^2)
// (tests/problems/mass_rail: T = t* / sqrt(1 - w^2 / (3 T^2)) for the cart).
//
// Pitfalls: only bound-to-bound ramps no longer than max_ramp_intervals count; an input
// that leaves a bound smoothly (a junction with an unconstrained arc) is not a switch. A
// node is at a bound when within at_bound of the input's bound range.
#pragma once

#include <vector>

#include "coopt/collocated_trajectory.h"
#include "coopt/trajectory_problem.h"

namespace coopt::study {

struct InputSwitch {
  int input = 0;          ///< the input's index
  double time = 0.0;      ///< the estimated jump [s]
  double from = 0.0, to = 0.0;             ///< the bound before and after
  double ramp_start = 0.0, ramp_end = 0.0;  ///< the last node at `from` and the first at `to` [s]
};

struct SwitchDetection {
  /// A node is at a bound within this fraction of the input's bound range. An interior
  /// point stops short of an active bound: the bat's fore-limb torque at 0.9979 of it.
  double at_bound = 1e-2;
  /// A ramp spanning more intervals than this is a smooth transition, not a switch.
  int max_ramp_intervals = 3;
};

/// The switches of every input with finite bounds, in time order (see the file comment).
std::vector<InputSwitch> bangBangSwitches(const CollocatedTrajectory& trajectory, const Box& input_bounds,
                                          const SwitchDetection& detection = {});

}  // namespace coopt::study
