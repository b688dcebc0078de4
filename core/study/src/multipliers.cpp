#include "coopt/study/multipliers.h"

namespace coopt::study {

bool sameTranscription(const NlpLayout& a, const NlpLayout& b) {
  const CollocationOptions &x = a.collocation, &y = b.collocation;
  return a.problem == b.problem && x.transcription == y.transcription && x.formulation == y.formulation &&
         x.time_steps == y.time_steps && x.quadrature == y.quadrature && x.bound_midpoints == y.bound_midpoints;
}

bool sameLayout(const NlpLayout& a, const NlpLayout& b) {
  const CollocationOptions &x = a.collocation, &y = b.collocation;
  return sameTranscription(a, b) && a.variables == b.variables && a.constraints == b.constraints &&
         x.knots == y.knots && x.mesh == y.mesh;
}

}  // namespace coopt::study
