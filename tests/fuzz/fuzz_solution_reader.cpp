// libFuzzer target: a solution.json given to --init. The reader must refuse anything that
// is not a solution of the problem with a std::invalid_argument, and what it accepts must
// be a trajectory the collocation can resample.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "coopt/phase_collocation.h"
#include "coopt/io/solution_reader.h"
#include "mass_rail/mass_rail.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const coopt::TrajectoryProblem problem = coopt::mass_rail::makeProblem();
  static coopt::PhaseCollocation nlp(problem);
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const coopt::Trajectory warm = coopt::io::parseSolutionTrajectory(text, "fuzz.json", problem);
    nlp.setInitialGuess(warm);
    if (!nlp.initialPoint().allFinite()) __builtin_trap();  // accepted, yet not finite
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
