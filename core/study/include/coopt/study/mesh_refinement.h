// coopt/study/mesh_refinement.h: a solve refined until every interval's error estimate meets
// a tolerance, with intervals added only where the estimate says they are needed, and
// knots put where a bounded input switches.
//
//   coopt::study::RefinementOptions r;
//   r.tolerance = 1e-7;                                  // on ResidualErrors::per_interval
//   coopt::study::SolveReport s = coopt::study::refineMesh(setup, r);
//   if (s.good() && coopt::study::meetsTolerance(s, r.tolerance)) ...  // s.refinement: one entry per solve
//
// Each pass solves on the current mesh (CollocationOptions::mesh; the first is the setup's,
// uniform unless it gives one), warm-started from the pass before, then splits each interval
// whose estimate e exceeds the tolerance into m = ceil((e / tol)^(1/q)) equal parts, q the
// order at which the estimate falls with the step (residualOrder), at most max_split (Betts,
// Practical Methods for Optimal Control, 2nd ed., section 4.7, without the order-reduction
// estimate: where a switch lowers the order, the next pass splits again).
//
// Switches (coopt/study/input_switches.h): the residual cannot see them, since a ramp where
// the input should jump meets the dynamics; it costs the objective O(w^2) for a ramp of
// relative width w instead. So each bang-bang switch found gets knots at its estimated
// time s and at s +- d, d = max(switch_shrink * ramp, sqrt(tol) t_f / 4), and a switch
// counts as resolved when its ramp is at most sqrt(tol) t_f wide.
//
// Junctions (coopt/study/constraint_junctions.h), where a state bound or a path constraint
// becomes active or stops being so, get knots at their estimate s and s +- d, d =
// junction_shrink times the interval that holds it. The residual does see a junction
// (the kink it leaves in the input raises the estimate there), so these knots only help;
// no pass is added for them.
//
// Warm passes start from the pass before as a nearby optimum (WarmStartKind::
// kNearbyOptimum, coopt/study/solve.h; with the pass's multipliers carried over, a moved
// start under Ipopt's adaptive barrier): Ipopt's barrier starts small, not at its default
// 0.1, which would first push the point off every active bound and can land it on another
// local optimum (docs/design-studies.md lists the bat's). A warm pass that fails, or whose
// objective moves by more than branch_jump relative, is solved again from the problem's
// guess, and the lower converged objective kept (the mesh ladder's rule, coopt/study/
// mesh_ladder.h).
//
// It stops when every interval meets the tolerance and every switch is resolved, the
// solver fails, or a limit is reached.
//
// Pitfall: the estimate is the integrated residual of the collocation's polynomials (coopt/
// residual_error.h), not the re-simulation error; each pass records both, and a problem's
// verification still decides whether the result is good.
#pragma once

#include <string>
#include <vector>

#include "coopt/collocation_options.h"
#include "coopt/study/constraint_junctions.h"
#include "coopt/study/input_switches.h"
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
  /// A warm pass whose objective moves by more than this, relative, is solved again cold.
  double branch_jump = 0.01;
  /// Put knots at bang-bang switches (see the file comment).
  bool place_switch_knots = true;
  /// Each pass brackets a switch by this fraction of its last ramp's width, either side.
  double switch_shrink = 0.005;
  /// What counts as a switch.
  SwitchDetection switch_detection;
  /// Put knots at the junctions of constrained arcs (see the file comment).
  bool place_junction_knots = true;
  /// Each pass brackets a junction by this fraction of the interval that holds it, either side.
  double junction_shrink = 0.1;
  /// What counts as an arc.
  JunctionDetection junction_detection;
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

/// A time to put a knot on, with a knot either side at half_width [s].
struct KnotTarget {
  double time = 0.0, half_width = 0.0;
};

/// The targets for `switches` (see the file comment).
std::vector<KnotTarget> switchTargets(const std::vector<InputSwitch>& switches, double duration, double tolerance,
                                      double shrink);

/// The targets for `junctions` (see the file comment).
std::vector<KnotTarget> junctionTargets(const std::vector<ConstraintJunction>& junctions, double shrink);

/// `mesh` (fractions of `duration`) with knots at each target's time s and at s +- its
/// half width d, the knots strictly within 1.5 d of s dropped; a target whose bracket would
/// not fit inside (0, duration) is left out.
std::vector<double> meshWithKnotsAt(const std::vector<double>& mesh, const std::vector<KnotTarget>& targets,
                                    double duration);

/// True when every switch's ramp is at most sqrt(tolerance) * duration wide.
bool switchesResolved(const std::vector<InputSwitch>& switches, double duration, double tolerance);

/// The equally spaced mesh of `knots` knots.
std::vector<double> uniformMesh(int knots);

/// Solves and refines (see the file comment); the report is the last pass's, with
/// `refinement` listing every pass. Throws std::invalid_argument for a tolerance <= 0 or a
/// limit below 1 (and as solve() does).
SolveReport refineMesh(const SolveSetup& setup, const RefinementOptions& options);
/// The same for a program of several tasks or phases, each on its own mesh: every pass solves
/// the program, then refines the mesh of each task not yet within the tolerance, and the next
/// pass starts from every task's solution with its multipliers carried to its new mesh (and
/// the links' as they are). It stops when every task meets the tolerance; each task's report
/// lists its passes (their iterations and seconds are the program's). A single problem's
/// refinement is its one-phase program's.
ProgramReport refineMesh(const CoDesignProblem& problem, const SolveOptions& options, const RefinementOptions& refine);

/// True when every interval of the report meets the tolerance, and the switches of its last
/// refinement pass, if any, are resolved.
bool meetsTolerance(const SolveReport& report, double tolerance);

/// A refinement to `tolerance` (0: none asked for) that converged but reached a limit
/// before every interval met it: a failure for the front ends (exit 1, SolveError).
bool stoppedShort(const SolveReport& report, double tolerance);

/// What a refinement that stopped short left unmet, for the front ends' message: "the
/// refinement stopped at its limit (N solves, M intervals) with ..." the largest estimate
/// above the tolerance, or a switch whose ramp is still wider than sqrt(tolerance) t_f.
std::string shortfall(const SolveReport& report, double tolerance);

}  // namespace coopt::study
