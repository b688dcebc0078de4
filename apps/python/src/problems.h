// problems.h: the problems Python sees (the built-in ones and every plugin loaded into this
// process), and an editable problem: a name plus settings, as `coopt solve NAME --set ...`.
#pragma once

#include <string>
#include <vector>

#include "coopt/problem_registry.h"
#include "coopt/study/solve.h"

namespace coopt::python {

/// The process's registry: built in on first use, then each plugin loaded (once per file).
ProblemRegistry& registry();

/// Loads a plugin's problems into registry(); a file loaded before is not loaded again.
/// Throws std::invalid_argument (ValueError) as the command line's --plugin does.
void loadPlugin(const std::string& path);

/// A problem by name with settings (KEY=VALUE, coopt/io/settings.h), each checked when added.
class EditableProblem {
 public:
  /// Throws std::invalid_argument for an unknown name or a problem that is not valid.
  explicit EditableProblem(std::string name);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& settings() const { return settings_; }
  /// The problem with its settings applied, and the options they set.
  const study::SolveSetup& setup() const { return setup_; }

  /// Adds KEY=VALUE after the others; throws std::invalid_argument naming the key, as
  /// --set does, and leaves the problem as it was.
  void set(const std::string& key, const std::string& value);

 private:
  std::string name_;
  std::vector<std::string> settings_;
  study::SolveSetup setup_;
};

}  // namespace coopt::python
