#include "coopt/study/multipliers.h"

namespace coopt::study {

bool sameLayout(const NlpLayout& a, const NlpLayout& b) {
  const CollocationOptions &x = a.collocation, &y = b.collocation;
  return a.problem == b.problem && a.variables == b.variables && a.constraints == b.constraints &&
         x.knots == y.knots && x.transcription == y.transcription && x.formulation == y.formulation &&
         x.time_steps == y.time_steps && x.quadrature == y.quadrature && x.bound_midpoints == y.bound_midpoints &&
         x.mesh == y.mesh;
}

}  // namespace coopt::study
