// Small plants and problems with answers known in closed form, for the collocation tests.
#pragma once

#include <cmath>
#include <limits>
#include <memory>

#include "coopt/autodiff_plant.h"
#include "coopt/cost.h"
#include "coopt/trajectory_problem.h"
#include "mass_rail/mass_rail_plant.h"

namespace coopt::testing {

/// q'' = u / m with the mass m a design parameter: [q, v], u, [m] (the mass_rail plant).
using MassOnRail = mass_rail::MassRailDynamics;

/// Rest-to-rest move over distance d with the mass fixed to 1 (equal bounds).
inline TrajectoryProblem restToRest(double d) {
  const double inf = std::numeric_limits<double>::infinity();
  TrajectoryProblem p;
  p.name = "rest_to_rest";
  p.plant = std::make_shared<AutoDiffPlant<MassOnRail>>();
  p.state_bounds = Box{Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(inf, inf)};
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -inf), Eigen::VectorXd::Constant(1, inf)};
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, 1.0)};
  p.initial = LinearKnotConstraint{Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.0, 0.0)};
  p.final = LinearKnotConstraint{Eigen::Matrix2d::Identity(), Eigen::Vector2d(d, 0.0)};
  p.initial_guess = [d](int knots) {
    return linearGuess(knots, 1.0, Eigen::Vector2d::Zero(), Eigen::Vector2d(d, 0.0), 1,
                       Eigen::VectorXd::Constant(1, 1.0));
  };
  return p;
}

/// Minimum energy (l = u^2) in the fixed time T.
inline TrajectoryProblem minimumEnergy(double d, double T) {
  TrajectoryProblem p = restToRest(d);
  p.min_duration = p.max_duration = T;
  p.running_cost = std::make_shared<AutoDiffRunningCost<InputSquared<2, 1>>>();
  return p;
}

/// Minimum time with |u| <= 1 and the mass free in [m_lo, m_hi]: the optimum is m_lo,
/// t_f = 2 sqrt(d m_lo) in continuous time.
inline TrajectoryProblem minimumTime(double d, double m_lo = 1.0, double m_hi = 1.0) {
  TrajectoryProblem p = restToRest(d);
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0)};
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, m_lo), Eigen::VectorXd::Constant(1, m_hi)};
  p.min_duration = 0.1;
  p.max_duration = 10.0;
  p.running_cost = std::make_shared<AutoDiffRunningCost<ElapsedTime<2, 1>>>();
  return p;
}

/// Bryson and Denham's state-bounded double integrator (Bryson & Ho, Applied Optimal
/// Control, 1975, section 3.11): q'' = u from (0, 1) to (0, -1) in T = 1 with q <= l,
/// minimising the integral of u^2 (twice their cost). For l <= 1/6 the optimum is
/// 8 / (9 l), 16 / 3 at l = 1/6, where q touches its bound only at t = 1/2.
inline TrajectoryProblem brysonDenham(double l) {
  TrajectoryProblem p = minimumEnergy(0.0, 1.0);
  p.name = "bryson_denham";
  p.state_bounds.upper(0) = l;
  p.initial.b = Eigen::Vector2d(0.0, 1.0);
  p.final.b = Eigen::Vector2d(0.0, -1.0);
  p.initial_guess = [](int knots) {
    return linearGuess(knots, 1.0, Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.0, -1.0), 1,
                       Eigen::VectorXd::Constant(1, 1.0));
  };
  return p;
}

}  // namespace coopt::testing
