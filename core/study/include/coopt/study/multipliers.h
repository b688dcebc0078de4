// coopt/study/multipliers.h: a solution's multipliers with the NLP layout they index. A
// multiplier is one constraint row's or one variable's, so it is only meaningful for the
// same rows and columns: the same problem, the same sizes, the same transcription and mesh.
// A sweep's neighbour or a re-solve of the same mesh has that layout. Another mesh of the
// same transcription has not, but its multipliers can be carried over
// (coopt/multiplier_places.h: study::solve does, and SolveReport::start says so); another
// transcription's are not used.
#pragma once

#include <string>

#include "coopt/collocation_options.h"
#include "coopt/nlp_multipliers.h"

namespace coopt::study {

/// What identifies the rows and columns of a transcribed NLP.
struct NlpLayout {
  std::string problem;                 ///< TrajectoryProblem::name
  int variables = 0, constraints = 0;  ///< Nlp::numVariables(), numConstraints()
  /// As transcribed (knots resolved); compared by the fields that place rows and columns.
  CollocationOptions collocation;
};

/// True if a and b index the same variables and constraints: the same problem, sizes,
/// knots, transcription, formulation, time steps, quadrature, midpoint bounds and mesh.
bool sameLayout(const NlpLayout& a, const NlpLayout& b);

/// True if a and b differ at most in their mesh (knots or knot places): the same problem,
/// transcription, formulation, time steps, quadrature and midpoint bounds.
bool sameTranscription(const NlpLayout& a, const NlpLayout& b);

/// A solved point's multipliers (unscaled, the solver's signs: coopt/nlp_multipliers.h).
struct SolutionMultipliers {
  NlpLayout layout;
  NlpMultipliers values;
};

}  // namespace coopt::study
