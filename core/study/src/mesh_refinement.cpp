#include "coopt/study/mesh_refinement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace coopt::study {

int residualOrder(Transcription t) {
  switch (t) {
    case Transcription::kTrapezoid: return 2;
    case Transcription::kHermiteSimpson: return 4;
    case Transcription::kLobatto3: return 4;
    case Transcription::kLobatto4: return 5;
    case Transcription::kLobatto5: return 6;
  }
  return 2;
}

std::vector<double> uniformMesh(int knots) {
  std::vector<double> mesh(knots);
  for (int k = 0; k < knots; ++k) mesh[k] = static_cast<double>(k) / (knots - 1);
  mesh.back() = 1.0;
  return mesh;
}

std::vector<double> refinedMesh(const std::vector<double>& mesh, const std::vector<double>& errors, double tolerance,
                                int order, int max_split) {
  if (errors.size() + 1 != mesh.size())
    throw std::invalid_argument("refinedMesh: " + std::to_string(errors.size()) + " errors for " +
                                std::to_string(mesh.size() - 1) + " intervals");
  std::vector<double> next{mesh.front()};
  for (size_t i = 0; i + 1 < mesh.size(); ++i) {
    int parts = 1;
    if (!(errors[i] <= tolerance))  // NaN splits as far as allowed
      parts = std::isfinite(errors[i])
                  ? static_cast<int>(std::ceil(std::pow(errors[i] / tolerance, 1.0 / order) - 1e-12))
                  : max_split;
    parts = std::clamp(parts, 1, max_split);
    const double a = mesh[i], b = mesh[i + 1];
    for (int j = 1; j < parts; ++j) next.push_back(a + (b - a) * j / parts);
    next.push_back(b);
  }
  return next;
}

bool meetsTolerance(const SolveReport& report, double tolerance) {
  const std::vector<double>& e = report.residual.per_interval;
  return !e.empty() && std::all_of(e.begin(), e.end(), [&](double v) { return v <= tolerance; });
}

bool stoppedShort(const SolveReport& report, double tolerance) {
  return tolerance > 0.0 && report.solver.converged() && !meetsTolerance(report, tolerance);
}

SolveReport refineMesh(const SolveSetup& setup, const RefinementOptions& options) {
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("the refinement tolerance must be a positive number (got " +
                                std::to_string(options.tolerance) + ")");
  if (options.max_passes < 1 || options.max_intervals < 1 || options.max_split < 2)
    throw std::invalid_argument("the refinement limits must be at least 1 pass, 1 interval and a split in 2");
  SolveSetup pass = setup;
  CollocationOptions c = collocationOf(setup.problem, setup.options);
  const int knots = meshKnots(c, setup.problem.defaults.knots);  // the first pass: the setup's mesh, uniform if none
  c.knots = c.mesh.empty() ? knots : 0;
  std::vector<RefinementPass> passes;
  SolveReport report;
  while (true) {
    pass.options.collocation = c;
    report = solve(pass);
    passes.push_back({report.options.knots - 1, report.residual.max, report.residual.sum,
                      report.headline_error, report.solver.iterations, report.solver.wall_time,
                      report.solver.status});
    if (!report.solver.converged() || meetsTolerance(report, options.tolerance) ||
        static_cast<int>(passes.size()) >= options.max_passes)
      break;
    std::vector<double> next = refinedMesh(c.mesh.empty() ? uniformMesh(c.knots) : c.mesh, report.residual.per_interval,
                                           options.tolerance, residualOrder(c.transcription), options.max_split);
    if (static_cast<int>(next.size()) - 1 > options.max_intervals) break;
    c.mesh = std::move(next);
    c.knots = 0;
    pass.options.warm_start = report.trajectory;  // resampled onto the new mesh
  }
  report.refinement = std::move(passes);
  return report;
}

}  // namespace coopt::study
