#include "studies.h"

#include <map>
#include <stdexcept>

#include "coopt/io/study_table.h"
#include "coopt/study/pareto.h"
#include "coopt/study/sweep.h"
#include "problems.h"

namespace coopt::python {
namespace {

// Keeps each solved point's report, by point index.
class ReportKeeper : public study::ContinuationObserver {
 public:
  void solved(const study::StudyPoint& point, const study::SolveReport& report, study::PointResult&) override {
    reports[point.index] = std::make_shared<NativeResult>(std::make_shared<const study::SolveReport>(report));
  }
  std::map<int, std::shared_ptr<NativeResult>> reports;
};

std::vector<std::shared_ptr<NativeResult>> inOrder(const std::map<int, std::shared_ptr<NativeResult>>& reports,
                                                   size_t count) {
  std::vector<std::shared_ptr<NativeResult>> v(count);
  for (const auto& [index, report] : reports)
    if (index >= 0 && static_cast<size_t>(index) < count) v[index] = report;
  return v;
}

}  // namespace

StudyOutcome runSweep(const io::SolveRequest& request, const study::SweepSpec& spec) {
  const study::SolveSetup setup = io::prepareSolve(registry(), request);
  ReportKeeper keeper;
  const study::SweepResult swept = study::sweep(setup, spec, keeper);
  StudyOutcome out;
  out.interrupted = study::interrupted(swept.points, swept.results);
  out.table = io::sweepTable(study::identityOf(setup.problem), spec, swept.results);
  out.results = inOrder(keeper.reports, swept.points.size());
  for (const study::WorseLocalOptimum& w : swept.worse)
    out.notes.push_back("point " + std::to_string(w.point) + " is worse than point " + std::to_string(w.better) +
                        " though its bound is looser: a worse local optimum");
  return out;
}

StudyOutcome runPareto(const io::SolveRequest& request, const std::string& measure_name, int points,
                       std::optional<double> to) {
  const study::SolveSetup setup = io::prepareSolve(registry(), request);
  const study::ParetoMeasure measure = study::parseMeasure(setup.problem, measure_name);
  if (points < 2) throw std::invalid_argument("points=" + std::to_string(points) + ": at least 2");
  if (to) study::epsilonEdit(measure, setup.problem, *to);  // refuses an end no bound can reach
  study::ParetoAnchor anchor = study::solveParetoAnchor(setup, measure);
  StudyOutcome out;
  out.results.push_back(std::make_shared<NativeResult>(std::make_shared<const study::SolveReport>(anchor.report)));
  if (anchor.report.solver.status == SolverStatus::kInterrupted) {
    out.interrupted = true;
    return out;
  }
  if (!anchor.row.result.verified()) {
    out.failure = "the unconstrained optimum (" + statusName(anchor.report.solver.status) + ", " +
                  (anchor.row.result.converged() ? "not verified" : "not converged") + ") gives no front";
    return out;
  }
  const double end = study::frontEnd(measure, setup.problem, anchor.start, to, "to =");
  const std::vector<study::StudyPoint> plan = study::paretoPoints(setup.problem, measure, anchor.start, end, points);
  study::checkPoints(setup, plan);
  ReportKeeper keeper;
  const std::vector<study::ParetoRow> rows = study::solveParetoFront(setup, measure, anchor, plan, keeper);
  std::vector<study::PointResult> results;
  for (const study::ParetoRow& r : rows) results.push_back(r.result);
  out.interrupted = study::interrupted(plan, results);
  out.table = io::paretoTable(anchor.report.problem, measure, rows);
  keeper.reports[0] = out.results.front();
  out.results = inOrder(keeper.reports, plan.size());
  return out;
}

MultistartOutcome runMultistart(const io::SolveRequest& request, const study::MultistartOptions& options) {
  const study::SolveSetup setup = io::prepareSolve(registry(), request);
  study::InProcessExecutor here(setup);
  MultistartOutcome out;
  out.result = study::multistart(options, here);
  for (const study::StartResult& s : out.result.starts)
    out.results.push_back(s.report ? std::make_shared<NativeResult>(s.report) : nullptr);
  return out;
}

}  // namespace coopt::python
