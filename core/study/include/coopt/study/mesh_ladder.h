// coopt/study/mesh_ladder.h: accuracy versus step count for one problem and one
// transcription, the engine of the coopt_convergence benchmark (benchmarks/README.md).
//
// A ladder solves the problem on each of a list of interval counts. It starts on the
// rung nearest the problem's own default mesh, from the problem's guess (the mesh that
// guess is known to work on), then climbs to finer meshes and descends to coarser ones,
// each rung warm-started from its neighbour's solution resampled onto it. A rung whose
// warm start fails, or whose objective moves from its neighbour's by more than 1% and
// more than 8 times the neighbour's own move, is retried from the problem's guess, and
// the lower objective kept. This keeps the rungs on the branch
// the default mesh finds: the bat perch has several local optima (lgl5 on 320 intervals,
// warm-started from 160, lands on another; docs/design-studies.md lists them), and a mesh that leaves the
// branch would measure the distance between two optima, not a discretisation error. A
// rung that still moved that far is marked off the branch and left out of the fits.
#pragma once

#include <string>
#include <vector>

#include "coopt/collocation_options.h"
#include "coopt/ipopt_options.h"
#include "coopt/study/solve_report.h"
#include "coopt/trajectory_problem.h"

namespace coopt::study {

struct LadderRung {
  int intervals = 0, nodes = 0;
  std::string status;
  bool success = false;      ///< the solver converged (to tolerance or acceptably)
  bool warm_started = false;  ///< started from a neighbouring rung, not the problem's guess
  bool on_branch = false;     ///< succeeded near the objective of the rung it started from (see above)
  int iterations = 0;
  double wall_time = 0.0, objective = 0.0;
  double resim_error = 0.0;  ///< max over states of the re-simulation error / state range
  double max_defect = 0.0, max_interval_error = 0.0, sum_interval_error = 0.0;
};

/// The largest re-simulation error of any state as a fraction of that state's range over
/// the nodes (1 where it does not move): the ladder's and the time-to-accuracy benchmark's
/// measure of accuracy. NaN when the report has no re-simulation or any error is NaN.
double scaledResimError(const SolveReport& report);

/// Solves every rung (see the file comment); rungs come back sorted by interval count.
std::vector<LadderRung> runLadder(const TrajectoryProblem& problem, Transcription transcription,
                                  std::vector<int> intervals, const IpoptOptions& ipopt);

/// An observed order of convergence and the meshes it was fitted on.
struct OrderFit {
  double order = 0.0;  ///< NaN when fewer than 2 meshes qualify
  int from = 0, to = 0;  ///< interval counts of the coarsest and finest mesh used
};

/// The observed order p of errors e(N) ~ C N^-p: minus the least-squares slope of log e
/// against log N over the `points` finest meshes of the asymptotic stretch. The stretch
/// runs from the coarsest mesh whose error lies above its floor for as long as each finer
/// mesh stays above its floor and cuts the error by at least sqrt(N_i / N_{i-1}); below a
/// floor, or where the error stops falling, the solver's tolerance, not the mesh, sets
/// the error. Failed solves carry NaN errors and are skipped.
OrderFit observedOrder(const std::vector<int>& intervals, const std::vector<double>& errors,
                       const std::vector<double>& floors, int points = 3);

}  // namespace coopt::study
