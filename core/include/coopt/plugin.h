// coopt/plugin.h: a problem library built outside coopt's tree and loaded at run time
// (`coopt solve --plugin libmine.so NAME`).
//
//   #include <coopt/plugin.h>
//   void registerMine(coopt::ProblemRegistry& r) { r.add({"mine", "what it is", &makeMine}); }
//   COOPT_PLUGIN(registerMine)
//
// and in the plugin's CMakeLists.txt (examples/pendulum_plugin has the whole file):
//   find_package(coopt 0.1.0 EXACT REQUIRED)
//   add_library(mine MODULE mine.cpp)
//   target_link_libraries(mine PRIVATE coopt::core)
//
// A plugin of several files: COOPT_PLUGIN appears once per library (it defines the two entry
// points), and takes every file's registering function; declare the others before it:
//   void registerArm(coopt::ProblemRegistry&);   // defined in arm.cpp
//   void registerLeg(coopt::ProblemRegistry&);   // defined in leg.cpp
//   COOPT_PLUGIN(registerArm, registerLeg)
//
// Pitfalls:
//  1. The plugin passes C++ objects (TrajectoryProblem, Plant) across the library boundary,
//     so it must be built against the same coopt version as the program loading it; the
//     loader refuses any other version by name.
//  2. Problem names share one namespace with the built-in problems; a clash is refused.
//  3. Build it optimised: a solve is mostly Jet arithmetic, several times slower without
//     -O2. The example's CMakeLists.txt makes Release the default build type.
#pragma once

#include <initializer_list>
#include <string>

#include "coopt/problem_registry.h"
#include "coopt/version.h"

/// Defines the two C entry points the loader looks up: the coopt version the plugin was
/// built against, and the function that adds its problems, which calls each function given
/// (one or more, each `void(coopt::ProblemRegistry&)`) in order.
#define COOPT_PLUGIN(...)                                                               \
  extern "C" const char* coopt_plugin_version() { return COOPT_VERSION; }              \
  extern "C" void coopt_plugin_register(coopt::ProblemRegistry& registry) {            \
    for (void (*register_function)(coopt::ProblemRegistry&) : {__VA_ARGS__})            \
      register_function(registry);                                                      \
  }

namespace coopt {

/// Loads the shared library at path and adds its problems to registry. Throws
/// std::invalid_argument naming the file and what is wrong: it cannot be opened, it is not
/// a coopt plugin, it was built against another coopt version, or a name clashes.
void loadPlugin(const std::string& path, ProblemRegistry& registry);

}  // namespace coopt
