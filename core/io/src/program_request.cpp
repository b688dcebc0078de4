#include "coopt/io/program_request.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "coopt/io/program_solution_reader.h"
#include "coopt/io/settings.h"
#include "coopt/io/task_settings.h"
#include "coopt/study/mesh_refinement.h"

namespace coopt::io {
namespace {

// The first option of the request a problem of several tasks does not take; empty if none.
std::string unsupported(const SolveRequest& a) {
  if (!a.config.empty()) return "--config";
  if (a.knots || !a.transcription.empty() || !a.formulation.empty() || !a.time_steps.empty() || !a.quadrature.empty())
    return "the collocation options (--set KEY=VALUE sets them: knots, transcription, ...)";
  if (!a.init_document.empty()) return "a warm start given as a document (a saved solution.json of its own is taken)";
  if (!a.mesh_file.empty() || !a.mesh.empty()) return "meshes (--refine refines each task's own)";
  if (a.refine > 0.0 && !a.init.empty()) return "--init with --refine";
  if (a.bound_midpoints || a.check_derivatives) return "--bound-midpoints and --check-derivatives";
  return "";
}

}  // namespace

ProgramSetup prepareProgram(const MultiTaskEntry& entry, const SolveRequest& a) {
  if (const std::string what = unsupported(a); !what.empty())
    throw std::invalid_argument(entry.name + " is a problem of several tasks: not supported for it yet: " + what +
                                "; it takes --set KEY=VALUE for every task and --set task.NAME.KEY=VALUE for one");
  if (a.refine < 0.0 || !std::isfinite(a.refine))
    throw std::invalid_argument("--refine " + std::to_string(a.refine) + ": the tolerance must be a positive number");
  if (a.refine > 0.0 && (a.refine_max_passes < 1 || a.refine_max_intervals < 1))
    throw std::invalid_argument("--refine-max-iter and --refine-max-intervals must be at least 1");
  if (a.threads < 0)
    throw std::invalid_argument("--threads " + std::to_string(a.threads) + ": the threads must be 0 (the hardware's) or more");
  ProgramSetup s{entry.make(), {}, std::nullopt};
  s.options.ipopt = a.ipopt;
  s.options.threads = a.threads;
  s.options.stop = a.stop;
  validate(s.problem);
  std::vector<Setting> settings;
  for (const std::string& text : a.set) settings.push_back(parseSetting(text));
  applyTaskSettings(settings, s.problem, s.options);
  for (const std::string& r : a.raw) s.options.ipopt.raw.push_back(parseRawOption(r));  // after --set, as prepareSolve
  if (!a.init.empty()) s.start = readProgramSolution(a.init, s.problem);
  return s;
}

study::ProgramReport solvePrepared(const ProgramSetup& setup, const SolveRequest& request) {
  if (request.refine > 0.0) return study::refineMesh(setup.problem, setup.options, refinementOf(request));
  return study::solve(setup.problem, setup.options, setup.start ? &*setup.start : nullptr);
}

}  // namespace coopt::io
