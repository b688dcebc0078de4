#include "coopt/study/sweep.h"

#include <cmath>

namespace coopt::study {
namespace {

// Sets each converged point's sensitivity before the caller's observer sees it.
class SensitivityFiller : public ForwardingObserver {
 public:
  SensitivityFiller(const SweepSpec& spec, ContinuationObserver& next) : ForwardingObserver(next), spec_(spec) {}
  void solved(const StudyPoint& point, const SolveReport& report, PointResult& result) override {
    if (result.converged()) result.sensitivity = sweptSensitivity(spec_, report.sensitivities);
    ForwardingObserver::solved(point, report, result);
  }

 private:
  const SweepSpec& spec_;
};

}  // namespace

std::vector<WorseLocalOptimum> worseLocalOptima(const SweepSpec& spec, const std::vector<PointResult>& results) {
  std::vector<WorseLocalOptimum> worse;
  if (!eachPointLooser(spec)) return worse;
  const PointResult* best = nullptr;
  for (const PointResult& now : results) {
    if (!now.verified()) continue;
    const double j = now.run.solver.objective;
    if (best && j > best->run.solver.objective + 1e-6 * std::abs(best->run.solver.objective))
      worse.push_back({now.index, best->index});
    if (!best || j < best->run.solver.objective) best = &now;
  }
  return worse;
}

SweepResult sweep(const SolveSetup& setup, const SweepSpec& spec, ContinuationObserver& observer,
                  const FinishedPoints& finished) {
  SweepResult s;
  s.points = sweepPoints(setup.problem, spec);
  checkPoints(setup, s.points);
  SensitivityFiller filler(spec, observer);
  s.results = solveInSequence(setup, s.points, nullptr, -1, filler, finished);
  s.worse = worseLocalOptima(spec, s.results);
  return s;
}

}  // namespace coopt::study
