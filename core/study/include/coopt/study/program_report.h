// coopt/study/program_report.h: what a solve of a co-design program (coopt/co_design_problem.h)
// returns, task by task or phase by phase (study::solve, coopt/study/solve.h):
//
//   coopt::study::ProgramReport r = coopt::study::solve(robust);
//   for (const auto& t : r.tasks) std::cout << t.name << " " << t.report.solver.objective << "\n";
//
// Each task's SolveReport is what study::solve would report at that task's share of the
// point: its trajectory, its own objective J_k (report.solver.objective; the iterations and
// times are the program's), its verification by re-simulation, and its sensitivities from
// its share of the multipliers. A single problem's program has one task, whose report is the
// single solve's.
//
// Pitfalls:
//  1. A task's sensitivities are those of the combined objective (sum_k w_k J_k, or the worst
//     case), not of J_k alone: a task's own constants and bounds move only its J_k, so for them
//     the two agree up to w_k; the design bounds' entries are the whole design's.
//  2. With the worst case, every task is solved again at the shared design (see
//     TaskReport::resolved_at_design): the epigraph form says nothing of the tasks that are
//     not the worst.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopt/co_design_problem.h"
#include "coopt/derivative_check.h"
#include "coopt/nlp_multipliers.h"
#include "coopt/study/solve_report.h"
#include "coopt/study/warm_point.h"

namespace coopt::study {

struct TaskReport {
  std::string name;
  double weight = 1.0;
  SolveReport report;  ///< solver.objective is this task's J_k
  /// The worst case's tasks are solved again with the design fixed at the shared one: the
  /// min-max leaves all but the worst task free anywhere below it. True when that solve is
  /// the report (it converged, no worse); its iterations are its own.
  bool resolved_at_design = false;
};

/// A link between phases, checked through the re-simulation: psi at the earlier phase's
/// re-simulated end and the later phase's collocated start.
struct LinkCheck {
  std::string name;
  double residual = 0.0;   ///< max_r |psi_r| outside its bounds
  double tolerance = 0.0;  ///< the larger of the two phases' headline tolerances
  /// Its rows' multipliers at the returned point (DesignCollocation::binding); empty before an iterate.
  Eigen::VectorXd multipliers;
  bool passed() const { return residual <= tolerance; }
};

/// A phase after the first replayed open loop from where the earlier phase's replay ended,
/// through the link: its start solved from psi(x_sim(T), x+, p) = 0 nearest the collocated
/// start (Gauss-Newton, least change). The physics verified across the impacts, not phase
/// by phase.
struct ChainedReplay {
  std::string phase;
  double deviation = 0.0;      ///< the phase's headline state, largest |x_sim - x_colloc|
  double tolerance = 0.0;      ///< the phase's headline tolerance
  double start_change = 0.0;   ///< largest |x+ - the collocated start| of a state
  double link_residual = 0.0;  ///< psi at x+ outside its bounds (0 when the link is met)
  bool passed() const { return deviation <= tolerance; }
};

/// A ProgramConstraint (coopt/program_constraint.h) at the returned point, by name.
struct ProgramConstraintReport {
  std::string name;
  Eigen::VectorXd value;        ///< each output's value
  Eigen::VectorXd multipliers;  ///< each output's multiplier (the solver's signs: -dJ*/d(bound) when active)
};

struct ProgramReport {
  std::string name;
  TaskCombination combination = TaskCombination::kWeightedSum;
  SolverStats solver;       ///< the shared solve; objective: the combined one
  Eigen::VectorXd params;   ///< the shared design (SI); empty before an iterate
  std::vector<TaskReport> tasks;  ///< or the phases, in time order
  std::vector<LinkCheck> links;   ///< phases: one per link
  std::vector<ChainedReplay> chain;  ///< phases: one per phase after the first
  /// Each program constraint, in the problem's order; empty before an iterate.
  std::vector<ProgramConstraintReport> program_constraints;
  /// The program's last iterate and its multipliers (a ProgramStart for a nearby solve of
  /// the same program); empty before an iterate.
  Eigen::VectorXd z;
  NlpMultipliers multipliers;
  StartRecord start;  ///< how the solve started: from a warm start or a ProgramStart, or not
  /// With SolveOptions::check_derivatives: the program's check where the solve started
  /// (random multipliers) and where it ended (the solver's multipliers).
  std::optional<DerivativeCheck> derivatives_at_start, derivatives_at_solution;
  /// Every task re-simulated within its tolerances (and every link through the re-simulation,
  /// and every later phase replayed through the links).
  bool verified() const;
  bool good() const { return solver.converged() && verified(); }
};

/// A nearby optimum of the same program, such as the previous point of a front
/// (ProgramReport::z and ::multipliers), or a saved one (coopt/io/program_solution_reader.h:
/// each task's trajectory and multipliers, each link's multipliers): the solve starts there
/// with its duals and a small barrier parameter (SolveOptions::warm_mu_init), as a single
/// problem from a nearby optimum does. A z of another size, or not finite, is not used (nor
/// are `tasks` of another count); a warm solve that fails is solved again from the tasks'
/// own starts (ProgramReport::start says so).
struct ProgramStart {
  Eigen::VectorXd z;
  NlpMultipliers multipliers;
  /// Without z: each task's trajectory (resampled onto its mesh; the design from the first)
  /// and its multipliers, used when every task's fit its layout (multipliers.h) ...
  std::vector<WarmPoint> tasks;
  /// ... and each link's rows' (LinkCheck::multipliers).
  std::vector<Eigen::VectorXd> link_multipliers;
};

}  // namespace coopt::study
