// coopt/trajectory.h: a trajectory sampled at the knots (or at every collocation node,
// which includes the knots), the currency between problems, the collocation, the
// verification and the files.
#pragma once

#include <Eigen/Core>

namespace coopt {

struct Trajectory {
  Eigen::VectorXd t;  ///< sample times from 0, nondecreasing, size K
  Eigen::MatrixXd x;  ///< K x numStates, a row per sample
  Eigen::MatrixXd u;  ///< K x numInputs, a row per sample
  Eigen::VectorXd p;  ///< design parameters (SI)

  int numKnots() const { return static_cast<int>(t.size()); }
  double duration() const { return t.size() ? t(t.size() - 1) - t(0) : 0.0; }
};

/// K knots equally spaced over [0, duration], each state linear from x_start to x_end,
/// inputs zero, parameters as given: a guess that knows the boundary values and nothing
/// of the answer.
Trajectory linearGuess(int knots, double duration, const Eigen::VectorXd& x_start,
                       const Eigen::VectorXd& x_end, int num_inputs, const Eigen::VectorXd& params);

/// The piecewise-linear interpolant of x and u through the rows of trajectory at each of
/// times (clamped to its span), p copied: a guess for a different mesh. Throws
/// std::invalid_argument if trajectory has fewer than 2 rows or times that decrease.
Trajectory resample(const Trajectory& trajectory, const Eigen::VectorXd& times);

}  // namespace coopt
