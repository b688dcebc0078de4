// point_report.h (internal to coopt::study): what study::solve needs of a co-design program
// (coopt/design_collocation.h) beside the solve itself: where it starts, the barrier from a
// nearby optimum, and the report of each phase from its share of the point and multipliers.
#pragma once

#include <string>

#include "coopt/design_collocation.h"
#include "coopt/ipopt_solver.h"
#include "coopt/phase_collocation.h"
#include "coopt/study/solve.h"

namespace coopt::study {

/// Where the solve starts (the start moved into its bounds), after checking that the dynamics
/// are finite there: std::invalid_argument naming the problem and the first non-finite
/// quantity (its task's name first when there are several) otherwise.
Eigen::VectorXd checkStartIsFinite(DesignCollocation& nlp, const std::string& name, bool warm);

/// From a nearby optimum the barrier starts small (SolveOptions::warm_mu_init), unless the
/// options set mu_init themselves.
IpoptOptions fromNearbyOptimum(IpoptOptions ipopt, double mu_init);

/// Task k's share of the program's result: its point, its objective J_k and its rows' and
/// columns' multipliers (a one-phase program's result as it is).
SolverResult taskShare(DesignCollocation& nlp, const SolverResult& program, int k);

/// Fills r's identity, statistics and, with an iterate, its trajectory, multipliers,
/// sensitivities (converged) or violations (not), and the verification.
void reportPoint(const TrajectoryProblem& problem, PhaseCollocation& nlp, const SolverResult& result,
                 const NlpLayout& layout, const SolveOptions& options, SolveReport& r);

}  // namespace coopt::study
