// coopt/study/optimum_clusters.h: the distinct local optima among many converged runs of one problem
// (a multi-start's starts): runs whose objectives and designs agree are one optimum.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "coopt/study/solve_report.h"

namespace coopt::study {

struct ClusterTolerance {
  double objective = 1e-4;  ///< relative: |J_a - J_b| <= objective * max(|J_a|, |J_b|)
  /// Per parameter, relative to its bounds' width (to max(1, |value|) where a side is unbounded).
  double design = 1e-3;
};

struct Optimum {
  double objective = 0.0;   ///< the best member's
  Eigen::VectorXd params;   ///< the best member's
  std::vector<int> members; ///< indices into the runs, best first
  int verified = 0;         ///< members that passed the re-simulation
  int best_verified = -1;   ///< index of the best verified member, -1 if none
};

/// The converged runs (solver.converged()) with a finite objective, grouped: each run
/// joins the first optimum (in objective order) whose best member it matches, else starts
/// one. Sorted by objective, lowest first; every run is in at most one optimum.
std::vector<Optimum> clusterOptima(const std::vector<RunSummary>& runs, const ClusterTolerance& tolerance = {});

}  // namespace coopt::study
