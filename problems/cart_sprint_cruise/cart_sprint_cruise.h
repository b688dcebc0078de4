// cart_sprint_cruise/cart_sprint_cruise.h: two tasks that want opposite motors
// (cart_sprint_cruise_plant.h), a closed form for each and so for their Pareto front:
//   sprint  rest to rest over d in least time: bang-bang at c s, t(s) = 2 sqrt(d (m_0 + s) / (c s)),
//           falling with s (a bigger motor pushes harder than its mass slows it);
//   cruise  rest to rest over d in the fixed time T with least effort int F^2 dt: F = m a with
//           a = (6 d / T^2)(1 - 2 t / T) (the limit never binds), E(s) = 12 d^2 (m_0 + s)^2 / T^3,
//           rising with s (a heavier cart takes more force).
// Sprint against cruise: the front is (t(s), E(s)) for s over its bounds; the epsilon
// constraint E <= eps gives s = T^(3/2) sqrt(eps) / (sqrt(12) d) - m_0 and t(s).
#pragma once

#include "coopt/co_design_problem.h"
#include "coopt/problem_registry.h"

namespace coopt {
namespace cart_sprint_cruise {

constexpr double kMotorLo = 0.1, kMotorHi = 2.0;  ///< s [kg]

/// The closed forms above (the sprint's in continuous time, before the first-order hold's ramp).
double sprintTime(double motor_mass);
double cruiseEffort(double motor_mass);

/// Both tasks, weight 1 each, combined as given.
CoDesignProblem makeProblem(TaskCombination combination = TaskCombination::kWeightedSum);

}  // namespace cart_sprint_cruise

namespace problems {
void register_cart_sprint_cruise(ProblemRegistry& registry);
}  // namespace problems
}  // namespace coopt
