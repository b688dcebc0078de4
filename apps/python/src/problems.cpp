#include "problems.h"

#include <filesystem>
#include <set>
#include <stdexcept>

#include "builtin_problems.h"
#include "coopt/io/solve_request.h"
#include "coopt/plugin.h"

namespace coopt::python {
namespace {

study::SolveSetup setupOf(const std::string& name, const std::vector<std::string>& settings) {
  io::SolveRequest request;
  request.problem = name;
  request.set = settings;
  study::SolveSetup setup = io::prepareSolve(registry(), request);
  validate(setup.problem);
  return setup;
}

}  // namespace

ProblemRegistry& registry() {
  static ProblemRegistry problems = builtinProblems();
  return problems;
}

void loadPlugin(const std::string& path) {
  static std::set<std::string> loaded;
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
  const std::string key = ec ? path : canonical.string();
  if (loaded.count(key)) return;
  coopt::loadPlugin(path, registry());
  loaded.insert(key);
}

EditableProblem::EditableProblem(std::string name) : name_(std::move(name)), setup_(setupOf(name_, {})) {}

void EditableProblem::set(const std::string& key, const std::string& value) {
  std::vector<std::string> settings = settings_;
  settings.push_back(key + "=" + value);
  setup_ = setupOf(name_, settings);  // throws before anything changes
  settings_ = std::move(settings);
}

}  // namespace coopt::python
