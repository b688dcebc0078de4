#include "coopt/typical_magnitude.h"

#include <algorithm>
#include <cmath>

namespace coopt {

double typicalMagnitude(double lower, double upper, double guess_magnitude) {
  double typical = std::isfinite(guess_magnitude) ? std::abs(guess_magnitude) : 0.0;
  for (const double bound : {lower, upper})
    if (std::abs(bound) < kNoBound) typical = std::max(typical, std::abs(bound));
  return typical > 0.0 ? typical : 1.0;
}

}  // namespace coopt
