// coopt/study/mesh_refinement.h: a solve refined until every interval's error estimate meets
// a tolerance, with intervals added only where the estimate says they are needed.
//
//   coopt::study::RefinementOptions r;
//   r.tolerance = 1e-7;                                  // on ResidualErrors::per_interval
//   coopt::study::SolveReport s = coopt::study::refineMesh(setup, r);
//   if (s.good() && s.residual.max <= r.tolerance) ...   // s.refinement: one entry per solve
//
// Each pass solves on the current mesh (CollocationOptions::mesh; the first is the setup's,
// uniform unless it gives one), warm-started from the pass before, then splits each interval
// whose estimate e exceeds the tolerance into m = ceil((e / tol)^(1/q)) equal parts, q the
// order at which the estimate falls with the step (residualOrder), at most max_split (Betts,
// Practical Methods for Optimal Control, 2nd ed., section 4.7, without the order-reduction
// estimate: where a switch lowers the order, the next pass splits again). It stops when
// every interval meets the tolerance, the solver fails, or a limit is reached.
//
// Pitfall: the estimate is the integrated residual of the collocation's polynomials (coopt/
// residual_error.h), not the re-simulation error; each pass records both, and a problem's
// verification still decides whether the result is good.
#pragma once

#include <vector>

#include "coopt/collocation_options.h"
#include "coopt/study/solve.h"
#include "coopt/study/solve_report.h"

namespace coopt::study {

struct RefinementOptions {
  /// Every interval's residual error estimate must end at or below this (> 0).
  double tolerance = 0.0;
  /// Solves at most, the first included.
  int max_passes = 8;
  /// Intervals at most: a mesh that would need more is not solved.
  int max_intervals = 1000;
  /// An interval is split into at most this many per pass.
  int max_split = 4;
};

/// The order q at which the residual estimate of one interval falls with its length h (e ~
/// h^q): the residual of the state polynomial is O(h^(q-1)) and its integral adds one. q =
/// 2 for the trapezoid, 4 for Hermite-Simpson and lgl3, 5 for lgl4, 6 for lgl5.
int residualOrder(Transcription transcription);

/// The mesh (knots' fractions of t_f, 0 to 1) after one pass: interval i split into
/// ceil((errors[i] / tolerance)^(1/order)) equal parts where errors[i] > tolerance, at most
/// max_split; the others kept.
std::vector<double> refinedMesh(const std::vector<double>& mesh, const std::vector<double>& errors, double tolerance,
                                int order, int max_split);

/// The equally spaced mesh of `knots` knots.
std::vector<double> uniformMesh(int knots);

/// Solves and refines (see the file comment); the report is the last pass's, with
/// `refinement` listing every pass. Throws std::invalid_argument for a tolerance <= 0 or a
/// limit below 1 (and as solve() does).
SolveReport refineMesh(const SolveSetup& setup, const RefinementOptions& options);

/// True when every interval of the report meets the tolerance.
bool meetsTolerance(const SolveReport& report, double tolerance);

/// A refinement to `tolerance` (0: none asked for) that converged but reached a limit
/// before every interval met it: a failure for the front ends (exit 1, SolveError).
bool stoppedShort(const SolveReport& report, double tolerance);

}  // namespace coopt::study
