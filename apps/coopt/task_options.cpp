#include "task_options.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "coopt/io/settings.h"
#include "coopt/io/task_settings.h"
#include "coopt/ipopt_options.h"

namespace coopt {

namespace {

// The first option of `a` a problem of several tasks does not take; empty if none.
std::string unsupported(const SolveArgs& a) {
  if (!a.config.empty()) return "--config";
  if (a.knots || !a.transcription.empty() || !a.formulation.empty() || !a.time_steps.empty() || !a.quadrature.empty())
    return "the collocation options (--set KEY=VALUE sets them: knots, transcription, ...)";
  if (!a.init_document.empty()) return "a warm start given as a document";
  if (!a.mesh_file.empty() || !a.mesh.empty() || a.refine > 0.0) return "meshes and --refine";
  if (a.bound_midpoints || a.check_derivatives) return "--bound-midpoints and --check-derivatives";
  return "";
}

}  // namespace

std::string startNote(const study::StartRecord& start) {
  if (start.fell_back) return " (the saved start failed: solved again from the guesses)";
  if (!start.warm) return "";
  return start.with_multipliers ? " (from the saved solution and its multipliers)" : " (from the saved solution)";
}

void prepareTasks(const MultiTaskEntry& entry, const SolveArgs& a, CoDesignProblem& problem,
                  study::SolveOptions& options) {
  if (const std::string what = unsupported(a); !what.empty())
    throw std::invalid_argument(entry.name + " is a problem of several tasks: not supported for it yet: " + what +
                                "; it takes --set KEY=VALUE for every task and --set task.NAME.KEY=VALUE for one");
  problem = entry.make();
  options = {};  // collocation unset: each task's own defaults, --set's edits among them
  options.ipopt = a.ipopt;
  options.threads = a.threads;
  options.stop = a.stop;
  validate(problem);
  std::vector<io::Setting> settings;
  for (const std::string& text : a.set) settings.push_back(io::parseSetting(text));
  io::applyTaskSettings(settings, problem, options);
  for (const std::string& r : a.raw) options.ipopt.raw.push_back(parseRawOption(r));  // after --set, as prepareSolve
}

}  // namespace coopt
