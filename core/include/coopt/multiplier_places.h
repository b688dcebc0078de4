// coopt/multiplier_places.h: where each variable and constraint row of a transcribed NLP sits
// on its mesh, so that a solution's multipliers can start a solve on another mesh of the same
// problem and transcription (a refined mesh, more knots).
//
//   const coopt::MultiplierPlaces from = coarse_nlp.multiplierPlaces();
//   const std::optional<coopt::NlpMultipliers> duals =
//       coopt::mapMultipliers(from, coarse_duals, fine_nlp.multiplierPlaces());
//
// Each multiplier belongs to one of three kinds of place, and is carried as its kind asks:
//   node     a node's entry (a state's or input's bound, a path constraint's row at a node):
//            the NLP sums these over nodes where the problem integrates over time, so a
//            node's multiplier is a density times the share of the mesh it stands for
//            (its width). The density is interpolated in time, then times the new width.
//   interval an interval's row (a defect, a midpoint row) or variable (a free step): the
//            discrete costate of a defect is the same whatever the step (thesis eq. 3.9 is
//            not divided by h), so the value itself is interpolated.
//   fixed    a row or variable the mesh does not repeat (boundary rows, design parameters,
//            the duration): carried as it is, the k-th to the k-th.
// Interpolation is linear in the time fraction tau, and constant beyond the first and last
// places; bound multipliers stay >= 0.
//
// Pitfalls:
//  1. The places say nothing about the transcription: map only between NLPs of the same
//     problem, transcription, formulation, time steps, quadrature and midpoint bounds
//     (another mesh or knot count only). mapMultipliers refuses (nullopt) what it can see
//     does not fit: a different number of fixed places, or a node or interval entry the
//     source lacks.
//  2. The result is a start, not an optimum's multipliers: close to them when the solution is
//     smooth in time, less so across a switch the new mesh resolves differently.
#pragma once

#include <optional>
#include <vector>

#include "coopt/nlp_multipliers.h"

namespace coopt {

struct MultiplierPlace {
  enum class Kind { kNode, kInterval, kFixed };
  Kind kind = Kind::kFixed;
  int entry = 0;       ///< which of its node's entries, its interval's rows, or the fixed places
  double tau = 0.0;    ///< node: its time as a fraction of the duration; interval: its middle's
  double width = 0.0;  ///< node: the mean length of its intervals, as a fraction of the duration
};

struct MultiplierPlaces {
  std::vector<MultiplierPlace> variables;    ///< one per NLP variable, in order
  std::vector<MultiplierPlace> constraints;  ///< one per constraint row, in order
};

/// `values`, the multipliers of the NLP whose places are `from`, carried to the NLP whose
/// places are `to` (see above); nullopt if they do not fit `from` or cannot be carried.
std::optional<NlpMultipliers> mapMultipliers(const MultiplierPlaces& from, const NlpMultipliers& values,
                                             const MultiplierPlaces& to);

}  // namespace coopt
