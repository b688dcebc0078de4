// coopt/co_design_problem.h: what coopt solves: a design p shared by one or more phases or
// tasks. Each is a whole trajectory problem (its own plant instance, bounds, boundary
// conditions, cost, guess, mesh); all of them share the design parameters p, and one NLP
// (coopt/design_collocation.h) chooses p and every trajectory together. A single problem is
// the one-phase case (onePhase), transcribed exactly as the phase alone:
//
//   coopt::CoDesignProblem robust;
//   robust.name = "bat_perch_robust";
//   robust.tasks = {{"thesis", bat_perch::makeProblem(), 1.0}, {"steep", steep, 1.0}};
//   robust.combination = coopt::TaskCombination::kWorstCase;   // or kWeightedSum
//
// The objective is sum_k w_k J_k (kWeightedSum) or max_k w_k J_k (kWorstCase, by an epigraph
// variable eta: minimise eta subject to w_k J_k <= eta, Ha et al.'s and Dymos' way).
//
// Phases: with links, the tasks are the phases of one trajectory, in time order (Dymos'
// phases, with the design as its trajectory parameters). Link k joins phase k's end to phase
// k + 1's start, psi(x_k(T_k), x_{k+1}(0), p) = 0: continuity (x_{k+1}(0) - x_k(T_k)) or an
// impact's reset map (x_{k+1}(0) - Delta(x_k(T_k), p)). The event that ends a phase (a foot
// reaches the ground: a guard = 0) is a final condition or boundary constraint of that phase.
// Each phase has its own plant, bounds, mesh and duration; the objective is the sum of the
// phases' (weighted) objectives.
//
// Pitfalls:
//  1. The tasks must agree on the design: the same parameter names and bounds (checked).
//  2. Design constraints c(p) are the design's, not a task's: give them to the first task
//     only (a copy on another task is refused, since equal rows twice make the KKT system
//     singular).
//  3. A link is a boundary function (coopt/term_function.h) whose x_0 is the earlier phase's
//     final state and x_N the later phase's initial state; it must not read t_f, and its
//     kStates may not exceed either phase's states.
//  4. A task is a TrajectoryProblem as any other: solve it alone with study::solve to get
//     its own best design (what study::priceOfSharing does).
//  5. Constraints on variables of several phases at once (a phase's final state against p,
//     the sum of two durations) are ProgramConstraints (coopt/program_constraint.h); a link
//     is one too, transcribed through the same rows.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopt/program_constraint.h"
#include "coopt/term_function.h"
#include "coopt/trajectory_problem.h"

namespace coopt {

struct Task {
  std::string name;            ///< unique among the tasks; names the task in reports and --set
  TrajectoryProblem problem;
  double weight = 1.0;         ///< w_k >= 0 (0: the task only has to be feasible, and meet objective_upper)
  /// J_k <= this (unweighted): an epsilon constraint, a Pareto front's (study/task_front.h).
  double objective_upper = 1e20;
};

enum class TaskCombination {
  kWeightedSum,  ///< minimise sum_k w_k J_k
  kWorstCase,    ///< minimise max_k w_k J_k
};

/// psi(x_k(T_k), x_{k+1}(0), p) within [lower, upper] between consecutive phases.
struct PhaseLink {
  std::string name;  ///< e.g. "touchdown"
  std::shared_ptr<const TermFunction> function;  ///< kBoundary; x_0 = x_k(T_k), x_N = x_{k+1}(0)
  Eigen::VectorXd lower, upper;                  ///< one per output; zeros for an equality
  std::string description;                       ///< e.g. "v+ = M v- / (M + m_foot)", for reports
};

/// A link from a functor (boundary form: void(const T* x_minus, const T* x_plus, const T* p,
/// const T& tf, T* psi), tf unused), every output = 0.
template <typename F>
PhaseLink makePhaseLink(const std::string& name, F psi, const std::string& description = "") {
  return {name, makeBoundaryFunction(psi), Eigen::VectorXd::Zero(F::kOutputs), Eigen::VectorXd::Zero(F::kOutputs),
          description};
}

/// "weighted" or "worst-case".
std::string toString(TaskCombination combination);

struct CoDesignProblem {
  std::string name;
  std::string description;
  std::vector<Task> tasks;  ///< or the phases, in time order, when linked
  TaskCombination combination = TaskCombination::kWeightedSum;
  /// Empty: independent tasks. Otherwise one per consecutive pair: the tasks are phases.
  std::vector<PhaseLink> links;
  /// Constraints on any named variables of the program (coopt/program_constraint.h).
  std::vector<ProgramConstraint> constraints;
  bool phased() const { return !links.empty(); }
};

/// The one-phase program of a single problem: one task of weight 1 named as the problem.
CoDesignProblem onePhase(const TrajectoryProblem& problem);

/// Throws std::invalid_argument naming the first inconsistency: no task, an empty or repeated
/// name, a weight that is negative or not finite (or every weight 0), an objective bound that is NaN, an invalid task problem (named), tasks
/// whose design parameters differ in number, name or bounds, a design constraint on a task
/// after the first; for phases, a link count other than tasks - 1, a link that is no
/// boundary function, reads t_f, has more states than a phase or the wrong bound sizes, or
/// the worst case (phases make one trajectory: their objectives add); a program constraint
/// without a name (or a repeated one), without a function of one argument per variable, or
/// with the wrong bound sizes. A one-phase program's messages are the phase's own.
void validate(const CoDesignProblem& problem);

/// The design bounds every task has (those of the first).
const Box& designBounds(const CoDesignProblem& problem);

}  // namespace coopt
