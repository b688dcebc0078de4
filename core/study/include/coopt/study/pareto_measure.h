// coopt/study/pareto_measure.h: the second objective of an epsilon-constraint Pareto front,
// chosen so that "F2 <= eps" is an edit of bounds the NLP already has (no new rows):
//
//   peak:<input>  max over the nodes of |u|    eps: bounds.<input>=-eps:eps, within its bounds
//   <param>       a design parameter's value   eps: bounds.<param>=LO:eps, within its bounds
//
// A linear combination (the robot's total mass, m_b + 2 alpha_fl + alpha_t + alpha_m)
// would need a constraint row on the parameters, which the NLP does not have.
#pragma once

#include <string>
#include <vector>

#include "coopt/study/problem_edit.h"
#include "coopt/study/solve_report.h"
#include "coopt/trajectory_problem.h"

namespace coopt::study {

struct ParetoMeasure {
  enum class Kind { kPeakInput, kParam };
  Kind kind = Kind::kParam;
  std::string name;  ///< as written: "peak:u_m" or "alpha_m"
  int index = 0;     ///< of the input or the parameter
  std::string unit;  ///< SI, for tables ("" if the problem gives none)
};

/// Every measure the problem offers, as they are written.
std::vector<std::string> measureNames(const TrajectoryProblem& problem);

/// Throws std::invalid_argument naming the measures that exist.
ParetoMeasure parseMeasure(const TrajectoryProblem& problem, const std::string& text);

/// F2 of a solution.
double measureValue(const ParetoMeasure& measure, const Trajectory& trajectory);
/// The same from a run's summary (its params and input peaks, the same numbers); NaN
/// where the run has no iterate.
double measureValue(const ParetoMeasure& measure, const RunSummary& run);

/// The edit that imposes F2 <= eps on `problem`, intersected with the bounds it already
/// has. Throws std::invalid_argument if no value then satisfies them (eps below the
/// parameter's lower bound, or a peak that excludes the input's whole range).
edit::Bounds epsilonEdit(const ParetoMeasure& measure, const TrajectoryProblem& problem, double eps);

/// The default end of the front: a parameter's lower bound, or 10 % of the peak at the
/// unconstrained optimum.
double defaultFrontEnd(const ParetoMeasure& measure, const TrajectoryProblem& problem, double unconstrained);

}  // namespace coopt::study
