// The second file of the malformed plugin: a plugin of several files names every file's
// registering function in its one COOPT_PLUGIN (malformed_plugin.cpp).
#include "coopt/problem_registry.h"

namespace {

coopt::TrajectoryProblem makeAlsoBroken() {
  coopt::TrajectoryProblem p;
  p.name = "also_broken";
  return p;
}

}  // namespace

void registerAlsoBroken(coopt::ProblemRegistry& registry) {
  registry.add({"also_broken", "another problem without a plant, from a second file", &makeAlsoBroken});
}
