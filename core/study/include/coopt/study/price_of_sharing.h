// coopt/study/price_of_sharing.h: what sharing one design costs each task of a program:
// each task solved alone for its own best design, against its share of the shared solve.
//
//   coopt::study::ProgramReport shared = coopt::study::solve(robust);
//   for (const auto& p : coopt::study::priceOfSharing(robust, shared)) use(p.task, p.price());
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopt/co_design_problem.h"
#include "coopt/study/mesh_refinement.h"
#include "coopt/study/program_report.h"
#include "coopt/study/solve.h"

namespace coopt::study {

/// What sharing the design costs one task.
struct SharingPrice {
  std::string task;
  double shared = 0.0;      ///< J_k at the shared design (from the shared solve)
  double own = 0.0;         ///< J_k at its own best design: the task solved alone
  Eigen::VectorXd own_params;  ///< that design (SI)
  bool own_good = false;    ///< the solve alone converged and verified
  double price() const { return shared - own; }
};

/// Each task solved alone from its own guess (study::solve), against its share of `shared`;
/// with `refine`, each refined alone as the shared solve was (study::refineMesh), so that
/// both sides of a price are on meshes of the same accuracy.
std::vector<SharingPrice> priceOfSharing(const CoDesignProblem& problem, const ProgramReport& shared,
                                         const SolveOptions& options = {}, const RefinementOptions* refine = nullptr);

/// The problem with its design fixed at `params` (bounds value:value): a task's objective at
/// another design, re-solved.
TrajectoryProblem withFixedDesign(TrajectoryProblem problem, const Eigen::VectorXd& params);

}  // namespace coopt::study
