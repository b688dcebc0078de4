#include "coopt/io/solve_request.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "coopt/io/settings.h"
#include "coopt/io/solution_reader.h"

namespace coopt::io {

std::vector<double> readMeshFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the mesh file " + path);
  std::vector<double> mesh;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream words(line);
    std::string word;
    while (words >> word) {
      size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(word, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != word.size())
        throw std::invalid_argument(path + ":" + std::to_string(number) + ": '" + word + "' is not a number");
      mesh.push_back(v);
    }
  }
  try {
    validateMesh(mesh);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return mesh;
}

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
  if (!a.mesh_file.empty() && !a.mesh.empty()) throw std::invalid_argument("a mesh file and a mesh at once: give one");
  if (!a.mesh_file.empty()) c.mesh = readMeshFile(a.mesh_file);
  if (!a.mesh.empty()) c.mesh = a.mesh;
  if (!c.mesh.empty()) {
    validateMesh(c.mesh);
    if (a.knots == 0) c.knots = static_cast<int>(c.mesh.size());
    meshKnots(c, c.knots);  // --knots and the mesh must agree
  }
  if (a.bound_midpoints) c.bound_midpoints = true;
  s.options.collocation = c;
  for (const std::string& r : a.raw) s.options.ipopt.raw.push_back(parseRawOption(r));
  std::optional<study::WarmPoint> saved;
  if (!a.init.empty()) saved = readSolution(a.init, s.problem);
  if (!a.init_document.empty()) saved = parseSolution(a.init_document, "the warm start", s.problem);
  // A solution file is an optimum, of this problem or a near one (study::WarmStartKind),
  // with its multipliers (used if the solve has their layout).
  if (saved) {
    s.options.warm_start = saved->trajectory;
    s.options.warm_multipliers = saved->multipliers;
    s.options.warm_start_kind = study::WarmStartKind::kNearbyOptimum;
  }
  if (a.refine < 0.0 || !std::isfinite(a.refine))
    throw std::invalid_argument("--refine " + std::to_string(a.refine) + ": the tolerance must be a positive number");
  if (a.refine_max_passes < 1 || a.refine_max_intervals < 1)
    throw std::invalid_argument("--refine-max-iter and --refine-max-intervals must be at least 1");
  s.options.check_derivatives = a.check_derivatives;
  if (a.threads < 0)
    throw std::invalid_argument("--threads " + std::to_string(a.threads) + ": the threads must be 0 (the hardware's) or more");
  s.options.threads = a.threads;
  s.options.stop = a.stop;
  return s;
}

study::RefinementOptions refinementOf(const SolveRequest& r) {
  study::RefinementOptions o;
  o.tolerance = r.refine;
  o.max_passes = r.refine_max_passes;
  o.max_intervals = r.refine_max_intervals;
  return o;
}

study::SolveReport solvePrepared(const study::SolveSetup& setup, const SolveRequest& request) {
  return request.refine > 0.0 ? study::refineMesh(setup, refinementOf(request)) : study::solve(setup);
}

}  // namespace coopt::io
