// A plugin of the right version whose problem is malformed (no plant): list, describe and
// solve must say so and exit 2, not crash.
#include "coopt/plugin.h"

namespace {

coopt::TrajectoryProblem makeBroken() {
  coopt::TrajectoryProblem p;
  p.name = "broken";
  return p;
}

void registerBroken(coopt::ProblemRegistry& registry) {
  registry.add({"broken", "a problem without a plant", &makeBroken});
}

}  // namespace

void registerAlsoBroken(coopt::ProblemRegistry& registry);  // malformed_plugin_second.cpp

COOPT_PLUGIN(registerBroken, registerAlsoBroken)
