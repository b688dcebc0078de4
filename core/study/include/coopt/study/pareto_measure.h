// coopt/study/pareto_measure.h: the second objective of an epsilon-constraint Pareto front,
// chosen so that "F2 <= eps" is an edit of bounds the NLP already has (no new rows):
//
//   peak:<input>  max over the nodes of |u|    eps: bounds.<input>=-eps:eps, within its bounds
//   <param>       a design parameter's value   eps: bounds.<param>=LO:eps, within its bounds
//   <constraint>  a named design, boundary or integral constraint with one output
//                 (coopt/problem_terms.h): its value at the optimum
//                                              eps: constraint.<name>=LO:eps, within its bounds
//
// A linear or nonlinear combination of the parameters (the robot's total mass, m_b + 2 alpha_fl
// + alpha_t + alpha_m) is a design constraint of the problem: `--objectives t_f,total_mass`.
// A path constraint has a value per node, and is no measure.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coopt/study/problem_edit.h"
#include "coopt/study/solve_report.h"
#include "coopt/term_function.h"
#include "coopt/trajectory_problem.h"

namespace coopt::study {

struct ParetoMeasure {
  enum class Kind { kPeakInput, kParam, kConstraint };
  Kind kind = Kind::kParam;
  std::string name;  ///< as written: "peak:u_m", "alpha_m" or "total_mass"
  int index = 0;     ///< of the input or the parameter; a constraint's among io::constraintNames order
  std::string unit;  ///< SI, for tables ("" if the problem gives none)
  /// kConstraint: the constraint's function (a design or boundary TermFunction). Empty in a
  /// measure rebuilt from a job's labels, which measures summaries only.
  std::shared_ptr<const TermFunction> function;
};

/// Every measure the problem offers, as they are written.
std::vector<std::string> measureNames(const TrajectoryProblem& problem);

/// Throws std::invalid_argument naming the measures that exist.
ParetoMeasure parseMeasure(const TrajectoryProblem& problem, const std::string& text);

/// F2 of a solution. A constraint's is its function at [x_0 | x_N | p | t_f] (boundary and
/// integral) or [p] (design) of the trajectory.
double measureValue(const ParetoMeasure& measure, const Trajectory& trajectory);
/// The same from a run's summary (its params, input peaks and constraint values, the same
/// numbers); NaN where the run has no iterate, and for a constraint where it did not converge
/// (a summary keeps constraint values of converged runs only).
double measureValue(const ParetoMeasure& measure, const RunSummary& run);

/// The edit that imposes F2 <= eps on `problem`, intersected with the bounds it already
/// has. Throws std::invalid_argument if no value then satisfies them (eps below the
/// parameter's or the constraint's lower bound, or a peak that excludes the input's whole range).
ProblemEdit epsilonEdit(const ParetoMeasure& measure, const TrajectoryProblem& problem, double eps);

/// The default end of the front: a parameter's lower bound; 10 % of the peak at the
/// unconstrained optimum; for a design constraint, its least value over the corners of the
/// parameter box (its minimum where it is monotone in each parameter), or its lower bound
/// if higher; for a boundary or integral constraint, 10 % of its unconstrained value or its
/// lower bound if higher. Give --to where these guesses do not fit.
double defaultFrontEnd(const ParetoMeasure& measure, const TrajectoryProblem& problem, double unconstrained);

/// The front's last epsilon: `to` if given (`to_name` says how the caller spells it, e.g.
/// "--to"), else defaultFrontEnd. Throws std::invalid_argument when it is not below F2 at
/// the unconstrained optimum, `unconstrained`: there is then no front to trace.
double frontEnd(const ParetoMeasure& measure, const TrajectoryProblem& problem, double unconstrained,
                std::optional<double> to, const std::string& to_name);

}  // namespace coopt::study
