// coopt/collocation_options.h: how a TrajectoryProblem is transcribed into an NLP.
#pragma once

#include <string>
#include <vector>

namespace coopt {

/// Where the design parameters live among the decision variables.
enum class ParamFormulation {
  kShared,     ///< one alpha block shared by every interval
  kAugmented,  ///< thesis eqs. 3.13-3.19: y = [x; alpha], alpha_dot = 0, a copy per knot
};

enum class TimeSteps {
  kEqual,  ///< one step h for every interval, t_f = N h
  kFree,   ///< a free h_i > 0 per interval (eq. 3.11)
};

/// How each interval's dynamics become defects (coopt/interval_defect.h). The order is
/// that of the state error at the knots on a smooth problem.
enum class Transcription {
  kTrapezoid,       ///< order 2: (x_1 - x_0)/h = (f_0 + f_1)/2
  kHermiteSimpson,  ///< order 4, compressed: thesis eqs. 3.7-3.9, knots only
  kLobatto3,        ///< order 4: Hermite-Simpson in separated form, the midpoint a variable
  kLobatto4,        ///< order 6: collocation at 4 Legendre-Gauss-Lobatto nodes (Lobatto IIIA)
  kLobatto5,        ///< order 8: collocation at 5 Legendre-Gauss-Lobatto nodes (Lobatto IIIA)
};

/// Quadrature of the running cost over an interval.
enum class CostQuadrature {
  kTrapezoid,    ///< (l_{i-1} + l_i) h_i / 2 on the knots (eq. 3.10), whatever the transcription
  kCollocation,  ///< the transcription's own rule, as accurate as its defects: Simpson with
                 ///< the Hermite midpoint for hermite-simpson, the Lobatto weights on the nodes
                 ///< for lglN, the trapezoid for trapezoid
};

/// The fields' defaults are coopt's; a problem's own are TrajectoryProblem::defaults.
struct CollocationOptions {
  /// Knots K = N + 1 (N intervals), the convention of Drake's num_time_samples; 0 = the problem's default.
  int knots = 0;
  /// Shared alpha block or the augmented state of the thesis.
  ParamFormulation formulation = ParamFormulation::kShared;
  /// Equal steps (default) or free per-interval steps.
  TimeSteps time_steps = TimeSteps::kEqual;
  /// The defects of each interval.
  Transcription transcription = Transcription::kHermiteSimpson;
  /// Quadrature rule of the running cost: the transcription's own, as accurate as its
  /// defects (the trapezoid is second order: docs/problem-language.md measures both).
  CostQuadrature quadrature = CostQuadrature::kCollocation;
  /// Hermite-Simpson only: also keep each interval's midpoint state c (3.7) within the
  /// state bounds, a row per state and interval, where the cubic crosses a bound that holds
  /// at both knots. The other transcriptions need no such rows: lglN's interior nodes are
  /// variables with the bounds, and the trapezoid's line stays between its knots.
  bool bound_midpoints = false;
  /// The knots' places as fractions of the duration, 0 = tau_0 < tau_1 < ... < tau_N = 1,
  /// one per knot; empty: equally spaced. With equal steps interval i lasts (tau_{i+1} -
  /// tau_i) t_f (the uniform mesh is the special case); with free steps the mesh only places
  /// the first guess's knots. Given, it sets the knots (`knots` must be 0 or agree).
  std::vector<double> mesh = {};
};

/// Throws std::invalid_argument naming the first fault of a mesh (CollocationOptions::mesh):
/// fewer than 2 knots, a first knot other than 0 or a last other than 1, a value that is not
/// finite, or one not above the one before.
void validateMesh(const std::vector<double>& mesh);

/// The knots a transcription uses: the mesh's count if it has one (checked against
/// options.knots), else options.knots, else the problem's default `default_knots`.
int meshKnots(const CollocationOptions& options, int default_knots);

/// Parse "shared"/"augmented", "equal"/"free", "trapezoid"/"collocation", and a name of
/// transcriptionNames(); throw std::invalid_argument naming the choices otherwise.
ParamFormulation parseFormulation(const std::string& text);
TimeSteps parseTimeSteps(const std::string& text);
CostQuadrature parseQuadrature(const std::string& text);
Transcription parseTranscription(const std::string& text);
std::string toString(ParamFormulation f);
std::string toString(TimeSteps s);
std::string toString(CostQuadrature q);
std::string toString(Transcription t);
/// "trapezoid", "hermite-simpson", "lgl3", "lgl4", "lgl5", in order of the enum.
const std::vector<std::string>& transcriptionNames();
/// The order of the state error at the knots on a smooth problem: 2, 4, 4, 6, 8.
int theoreticalOrder(Transcription t);

}  // namespace coopt
