// coopt/random_guess.h: a randomised initial guess for multi-start, built from the
// problem's own guess and its bounds only, never from an answer, and the same for the same
// seed on every machine. The solver, not the guess, meets the boundary conditions.
//
//   coopt::Trajectory g = coopt::randomGuess(problem, 81, seed);
//   nlp.setInitialGuess(g);
#pragma once

#include <cstdint>

#include "coopt/trajectory.h"
#include "coopt/trajectory_problem.h"

namespace coopt {

struct RandomGuessOptions {
  /// t_f is the guess's times duration_factor^U(-1, 1), clipped to [min_duration, max_duration].
  double duration_factor = 2.0;
  /// Each state and input moves from its guess by a smooth random curve of at most this
  /// fraction of its typical magnitude (coopt/typical_magnitude.h), then is clipped to its bounds.
  double amplitude = 0.5;
  /// The curve is a sum of sines of 1..modes half-periods over [0, t_f], the m-th weighted 1/m.
  int modes = 3;
};

/// K = knots rows at equal steps. Parameters with two finite bounds are uniform within
/// them; one without is its guess moved by up to amplitude times its typical magnitude.
/// Throws std::invalid_argument if knots < 2 or the problem has no guess.
Trajectory randomGuess(const TrajectoryProblem& problem, int knots, std::uint64_t seed,
                       const RandomGuessOptions& options = {});

}  // namespace coopt
