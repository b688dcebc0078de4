#include "coopt/io/solve_request.h"

#include <stdexcept>

#include "coopt/io/settings.h"
#include "coopt/io/solution_reader.h"

namespace coopt::io {

study::SolveSetup prepareSolve(const ProblemRegistry& registry, const SolveRequest& a) {
  const ProblemEntry* entry = registry.find(a.problem);
  if (!entry) throw std::invalid_argument("unknown problem '" + a.problem + "' (coopt list shows the problems)");
  if (!a.init.empty() && !a.init_document.empty())
    throw std::invalid_argument("a warm start from a file and from a document at once: give one");
  study::SolveSetup s{entry->make(), {}};
  s.options.ipopt = a.ipopt;
  std::vector<Setting> settings;
  if (!a.config.empty()) settings = readConfigFile(a.config);
  for (const std::string& text : a.set) settings.push_back(parseSetting(text));
  applySettings(settings, s);
  CollocationOptions c = study::collocationOf(s.problem, s.options);
  if (a.knots > 0) c.knots = a.knots;
  if (!a.transcription.empty()) c.transcription = parseTranscription(a.transcription);
  if (!a.formulation.empty()) c.formulation = parseFormulation(a.formulation);
  if (!a.time_steps.empty()) c.time_steps = parseTimeSteps(a.time_steps);
  if (!a.quadrature.empty()) c.quadrature = parseQuadrature(a.quadrature);
  if (a.bound_midpoints) c.bound_midpoints = true;
  s.options.collocation = c;
  for (const std::string& r : a.raw) s.options.ipopt.raw.push_back(parseRawOption(r));
  if (!a.init.empty()) s.options.warm_start = readSolutionTrajectory(a.init, s.problem);
  if (!a.init_document.empty())
    s.options.warm_start = parseSolutionTrajectory(a.init_document, "the warm start", s.problem);
  s.options.check_derivatives = a.check_derivatives;
  s.options.stop = a.stop;
  return s;
}

}  // namespace coopt::io
