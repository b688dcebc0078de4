#include "coopt/study/pareto.h"

#include <map>
#include <stdexcept>

namespace coopt::study {
namespace {

// Measures each solved point's F2, then hands it on.
class MeasureRecorder : public ForwardingObserver {
 public:
  MeasureRecorder(const ParetoMeasure& measure, ContinuationObserver& next)
      : ForwardingObserver(next), measure_(measure) {}
  void solved(const StudyPoint& point, const SolveReport& report, PointResult& result) override {
    if (report.hasIterate()) f2_[point.index] = measureValue(measure_, report.trajectory);
    ForwardingObserver::solved(point, report, result);
  }
  void kept(const StudyPoint& point, const PointResult& result) override {
    f2_[point.index] = measureValue(measure_, result.run);
    ForwardingObserver::kept(point, result);
  }
  double f2(int index) const {
    const auto it = f2_.find(index);
    return it == f2_.end() ? PointResult::kNaN : it->second;
  }

 private:
  const ParetoMeasure& measure_;
  std::map<int, double> f2_;
};

}  // namespace

ParetoAnchor solveParetoAnchor(const SolveSetup& setup, const ParetoMeasure& measure) {
  ParetoAnchor a;
  a.report = solve(setup);
  if (a.report.solver.status == SolverStatus::kInvalidOption) throw std::invalid_argument(a.report.solver.message);
  a.row.result = pointResult(StudyPoint{0, PointResult::kNaN, {}, -1}, a.report, -1);
  if (a.report.hasIterate()) a.start = measureValue(measure, a.report.trajectory);
  a.row.result.value = a.row.f2 = a.start;
  return a;
}

ParetoAnchor keptParetoAnchor(const ParetoMeasure& measure, const PointResult& row, WarmPoint solution) {
  ParetoAnchor a;
  a.report.problem = row.run.problem;
  a.report.solver = row.run.solver;
  a.report.verified = row.run.verified;
  a.report.trajectory = std::move(solution.trajectory);
  a.report.multipliers = std::move(solution.multipliers);
  a.row.result = row;
  a.start = measureValue(measure, row.run);
  a.row.result.value = a.row.f2 = a.start;
  return a;
}

std::vector<ParetoRow> solveParetoFront(const SolveSetup& setup, const ParetoMeasure& measure,
                                        const ParetoAnchor& anchor, const std::vector<StudyPoint>& points,
                                        ContinuationObserver& observer, const FinishedPoints& finished) {
  if (points.empty() || points.front().index != 0) throw std::invalid_argument("a front's points start with point 0");
  MeasureRecorder recorder(measure, observer);
  const WarmPoint start{anchor.report.trajectory, anchor.report.multipliers};
  const std::vector<PointResult> results =
      solveInSequence(setup, std::vector<StudyPoint>(points.begin() + 1, points.end()), &start, 0, recorder, finished);
  std::vector<ParetoRow> rows{anchor.row};
  for (const PointResult& r : results) rows.push_back({r, recorder.f2(r.index), false});
  markDominated(rows);
  return rows;
}

}  // namespace coopt::study
