// coopt/problem_registry.h: the problems coopt knows by name.
//
// Each folder under problems/ that has a CMakeLists.txt is discovered by CMake and
// defines `void coopt::problems::register_<folder>(coopt::ProblemRegistry&)`; the build
// generates the function that calls them all (builtinProblems(), in problems/builtin_problems.h). A name is looked up
// once per command, never in an evaluation loop.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "coopt/trajectory_problem.h"

namespace coopt {

struct ProblemEntry {
  std::string name;
  std::string summary;  ///< one line for `coopt list`
  std::function<TrajectoryProblem()> make;
};

class ProblemRegistry {
 public:
  /// Throws std::invalid_argument on an empty or duplicate name.
  void add(ProblemEntry entry);
  /// nullptr when there is no such problem.
  const ProblemEntry* find(const std::string& name) const;
  const std::vector<ProblemEntry>& entries() const { return entries_; }

 private:
  std::vector<ProblemEntry> entries_;
};

}  // namespace coopt
