// coopt/bound_check.h: does the answer keep its bounds? Two checks after every solve.
//
// 1. The returned point: every decision variable (each node's states and inputs, the
//    design, the steps) against its bounds. Ipopt relaxes each bound by bound_relax_factor
//    (1e-8) in the units the NLP is posed in; the solver adapter poses it in scaled units
//    (solvers/ipopt/src/nlp_adapter.h), so the answer stays within 1e-8 of each variable's
//    typical magnitude (coopt/typical_magnitude.h), and more than that is a fault.
// 2. Between the nodes: bounds are constraints on node values only, but the answer is the
//    transcription's polynomials, and those can cross a bound between nodes (a Hermite
//    cubic over a state bound, a Lobatto input polynomial overshooting a bang-bang limit),
//    which lets the optimum beat the true one. The states and inputs of the collocation's
//    polynomials, and the states of the re-simulation, are checked at the verification's
//    samples (coopt/open_loop_verification.h).
//
//   BoundCheck check;
//   check.returned_point = worstVariableBound(nlp, z);
//   addSampledBounds(problem, state_typical, input_typical, verification, check);
//   if (!check.passed(problem.bound_tolerance)) ...
//
// Pitfalls:
//  1. Amounts are relative to the typical magnitude, so a torque limit of 2e-4 N m and a
//     pitch limit of 3 rad are judged alike; `amount` keeps the units for display.
//  2. The samples see what the verification samples (VerificationOptions::samples_per_interval
//     points an interval); a crossing narrower than their spacing can hide between them.
#pragma once

#include <limits>
#include <string>

#include <Eigen/Core>

#include "coopt/phase_collocation.h"
#include "coopt/open_loop_verification.h"
#include "coopt/trajectory_problem.h"

namespace coopt {

/// The worst crossing one check found; what is empty when nothing is outside its bounds.
struct BoundViolation {
  double amount = 0.0;    ///< how far outside, in the quantity's units (SI)
  double relative = 0.0;  ///< amount / the quantity's typical magnitude
  std::string what;       ///< e.g. "u_t at node 37 (t = 0.123 s)", "q_y at t = 0.1234 s"

  bool any() const { return !what.empty(); }
};

/// A point's bound violations: the returned variables, the collocation's polynomials
/// between nodes, the re-simulated states.
struct BoundCheck {
  /// The relative tolerance of the returned point's bounds: Ipopt's relaxation (point 1 above).
  static constexpr double kVariableTolerance = 1e-8;
  BoundViolation returned_point, collocation, resimulation;

  /// Each check within its tolerance: the returned point within kVariableTolerance, the
  /// sampled trajectories within `sampled_tolerance` (TrajectoryProblem::bound_tolerance).
  bool passed(double sampled_tolerance) const {
    return !(returned_point.relative > kVariableTolerance) && !(collocation.relative > sampled_tolerance) &&
           !(resimulation.relative > sampled_tolerance);
  }
};

/// Check 1: the worst bound violation of z, over every variable of nlp (a non-finite
/// variable counts as infinitely far out).
BoundViolation worstVariableBound(PhaseCollocation& nlp, const double* z);

/// Check 2: the problem's state and input bounds at the verification's samples, on the
/// collocation's polynomials (states and inputs) and on the re-simulation (states), each
/// relative to the typical magnitudes of the problem's states and inputs (those of
/// PhaseCollocation::typicalMagnitudes() at a node).
void addSampledBounds(const TrajectoryProblem& problem, const Eigen::VectorXd& state_typical,
                      const Eigen::VectorXd& input_typical, const VerificationReport& verification,
                      BoundCheck& check);

/// Check 2 for the problem language's path constraints (coopt/problem_terms.h): each one at
/// the same samples, on the collocation's polynomials and on the re-simulation (with the
/// collocation's inputs), relative to the larger of its finite bounds (1 if none): where
/// Hermite-Simpson's cubic, constrained at the knots only, cuts through an obstacle.
/// p: the design parameters (SI).
void addSampledPathConstraints(const TrajectoryProblem& problem, const Eigen::VectorXd& p,
                               const VerificationReport& verification, BoundCheck& check);

}  // namespace coopt
