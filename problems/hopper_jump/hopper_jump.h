// hopper_jump/hopper_jump.h: the highest jump of a vertical leg whose motor mass is the design,
// in two phases joined by an impact (hopper_jump_plant.h): push (crouched at rest, the force at
// most c m_a, until the leg locks at its full stroke d) and flight (until the apex, v = 0),
// linked at lift-off by the plastic impact that jerks the foot and motor along. A heavier
// motor pushes harder but is more to carry: with u = c m_a throughout (it only raises v-),
//   v-^2 = 2 d (c m_a / M - g),  v+ = M v- / (M + m_f + m_a),  apex = y_0 + d + v+^2 / (2 g),
// and d apex / d m_a = 0 at m_a* = M + m_f + 2 g M / c (0.59905 kg here). Each phase's motion
// is quadratic in t, which Hermite-Simpson represents exactly, so any mesh gives the closed form.
#pragma once

#include "coopt/co_design_problem.h"
#include "coopt/problem_registry.h"

namespace coopt {
namespace hopper_jump {

/// The motor mass m_a* of the highest jump, and that apex height (closed forms above).
double bestMotorMass();
double apexHeight(double motor_mass);

/// The two phases, push and flight, linked by lift-off.
CoDesignProblem makeProblem();

}  // namespace hopper_jump

namespace problems {
void register_hopper_jump(ProblemRegistry& registry);
}  // namespace problems
}  // namespace coopt
