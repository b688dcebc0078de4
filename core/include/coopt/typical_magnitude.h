// coopt/typical_magnitude.h: how large a quantity typically is, from what is known before
// the solve: its bounds and its values in the initial guess. PhaseCollocation scales each
// variable by the reciprocal (PhaseCollocation::scaleFactors), so that the bat's shifter
// (centimetres), its pitch (radians) and its masses (tens of grams in kilograms) all move
// by about one in the solver's units.
#pragma once

namespace coopt {

/// Bounds at least this large say "no bound" (TrajectoryProblem's 1e20 defaults for the
/// duration and the steps; Ipopt reads them so too) and tell nothing of a magnitude.
constexpr double kNoBound = 1e19;

/// The largest of |lower|, |upper| (where bounds, below kNoBound) and guess_magnitude (the largest |value|
/// of the guess); 1 when all of them are zero or infinite, since then nothing says the
/// problem's own unit is wrong. Never zero, never infinite.
double typicalMagnitude(double lower, double upper, double guess_magnitude);

}  // namespace coopt
