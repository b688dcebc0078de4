// coopt/solution_files.h: a solved problem as files: DIR/solution.json and
// DIR/trajectory.csv. Each is written to a temporary file in DIR and renamed over the old
// one, so an interrupted or failed run never leaves a half-written or mixed result.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopt/collocation_options.h"
#include "coopt/constraint_violations.h"
#include "coopt/drawing.h"
#include "coopt/open_loop_verification.h"
#include "coopt/residual_error.h"
#include "coopt/trajectory.h"
#include "coopt/trajectory_problem.h"

namespace coopt {

/// The robot's bodies at one instant (coopt/drawing.h).
struct DrawingFrame {
  double t = 0.0;
  std::vector<Body> bodies;
};

struct SolutionRecord {
  std::string problem;
  std::string status;  ///< the solver's status name, e.g. "Solve_Succeeded"
  std::vector<std::string> state_names, input_names, param_names;
  std::vector<std::string> state_units, input_units, param_units;
  Box state_bounds, input_bounds, param_bounds;
  std::string param_unit, headline_unit;  ///< for display: e.g. "g", "rad"
  double param_display_scale = 1.0;
  std::string objective_unit;  ///< for display, e.g. "ms" (TrajectoryProblem::objective_unit)
  double objective_display_scale = 1.0;
  Trajectory trajectory;         ///< SI; t from 0; a row per node (the knots and any interior nodes)
  Eigen::VectorXd param_spread;  ///< max - min of each alpha copy over the knots
  CollocationOptions options;
  double objective = 0.0;
  int iterations = 0;
  double wall_time = 0.0;
  long objective_evaluations = 0, gradient_evaluations = 0;
  long constraint_evaluations = 0, jacobian_evaluations = 0, hessian_evaluations = 0;
  std::string hessian_approximation;  ///< "exact" or "limited-memory"
  std::string scaling;                ///< "auto", "gradient-based" or "off" (IpoptOptions::scaling)
  double max_defect = 0.0;       ///< largest |defect| at the returned point
  ResidualErrors residual;       ///< the per-interval error estimate (coopt/residual_error.h)
  VerificationReport verification;
  std::vector<DrawingFrame> frames;  ///< the problem's drawing along the trajectory; empty if none
  std::vector<Violation> violations;  ///< after a failed solve: the largest, named
  std::string first_non_finite;       ///< after a failed solve: where values first stop being finite
  std::string headline_state;
  double headline_error = 0.0;  ///< verification.max_state_error of headline_state
  double headline_tolerance = 0.0;
  bool verified = false;
};

/// Creates DIR if needed; throws std::runtime_error naming the path that failed.
void writeSolutionFiles(const SolutionRecord& record, const std::string& directory);

/// A failed solve's last point as DIR/failed.json (the same fields, with "failure"), so
/// that DIR/solution.json, if any, stays the last good result. Throws like writeSolutionFiles.
void writeFailedSolution(const SolutionRecord& record, const std::string& directory);

}  // namespace coopt
