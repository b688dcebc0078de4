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

#include "coopt/co_design_problem.h"
#include "coopt/trajectory_problem.h"

namespace coopt {

struct ProblemEntry {
  std::string name;
  std::string summary;  ///< one line for `coopt list`
  std::function<TrajectoryProblem()> make;
};

/// A problem of several tasks sharing one design (coopt/co_design_problem.h).
struct MultiTaskEntry {
  std::string name;
  std::string summary;
  std::function<CoDesignProblem()> make;
};

class ProblemRegistry {
 public:
  /// Throws std::invalid_argument on an empty or duplicate name (of either kind).
  void add(ProblemEntry entry);
  void addTasks(MultiTaskEntry entry);
  /// nullptr when there is no such problem.
  const ProblemEntry* find(const std::string& name) const;
  const MultiTaskEntry* findTasks(const std::string& name) const;
  const std::vector<ProblemEntry>& entries() const { return entries_; }
  const std::vector<MultiTaskEntry>& multiTaskEntries() const { return multi_task_entries_; }

 private:
  std::vector<ProblemEntry> entries_;
  std::vector<MultiTaskEntry> multi_task_entries_;
};

}  // namespace coopt
