#include "study_resume.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "coopt/io/settings.h"
#include "coopt/io/solution_reader.h"
#include "point_files.h"

namespace coopt {
namespace {

namespace fs = std::filesystem;

std::string labelOf(const io::RunOutcome& o, const std::string& key) {
  const auto it = o.labels.find(key);
  return it == o.labels.end() ? std::string() : it->second;
}

}  // namespace

void clearPointOutcomes(const std::string& directory, const std::vector<study::StudyPoint>& points) {
  for (const study::StudyPoint& point : points) fs::remove(fs::path(pointDirectory(directory, point.index)) / "outcome.json");
}

std::optional<io::RunOutcome> finishedPoint(const std::string& directory, const study::StudyPoint& point,
                                            const std::string& value_label) {
  const std::string dir = pointDirectory(directory, point.index);
  if (!fs::exists(fs::path(dir) / "outcome.json")) return std::nullopt;
  try {
    io::RunOutcome o = io::readOutcomeFile(dir);
    if (o.run.solver.status == SolverStatus::kInterrupted || labelOf(o, "index") != std::to_string(point.index))
      return std::nullopt;
    if (!std::isnan(point.value) && labelOf(o, value_label) != io::exactText(point.value)) return std::nullopt;
    if (o.run.good() && !fs::exists(fs::path(dir) / "solution.json")) return std::nullopt;
    // A converged point the next starts from, verified or not: its iterate must be there too.
    if (o.run.solver.converged() && !o.run.good() && !fs::exists(fs::path(dir) / "failed.json")) return std::nullopt;
    std::stoi(labelOf(o, "warm_from"));  // throws if it is not there
    return o;
  } catch (const std::exception&) {  // unreadable or incomplete: solve it again
    return std::nullopt;
  }
}

study::PointResult keptRow(const study::StudyPoint& point, const io::RunOutcome& o) {
  study::PointResult r;
  r.index = point.index;
  r.value = point.value;
  r.warm_from = std::stoi(labelOf(o, "warm_from"));
  r.run = o.run;
  return r;
}

study::FinishedPoints finishedPoints(const std::string& directory, const std::vector<study::StudyPoint>& points,
                                     const std::string& value_label, const TrajectoryProblem& problem,
                                     const std::function<void(study::PointResult&)>& complete) {
  study::FinishedPoints finished;
  for (const study::StudyPoint& point : points) {
    const std::optional<io::RunOutcome> o = finishedPoint(directory, point, value_label);
    if (!o) continue;
    study::PointResult row = keptRow(point, *o);
    if (complete) complete(row);
    finished.rows[point.index] = row;
  }
  // A verified point's solution is solution.json; a converged one that failed its
  // verification wrote its iterate to failed.json (point_files.cpp), and that is still the
  // optimum the next point starts from.
  finished.solution = [directory, problem, rows = finished.rows](int index) {
    const auto row = rows.find(index);
    const bool verified = row == rows.end() || row->second.verified();
    return io::readSolution(pointDirectory(directory, index) + (verified ? "/solution.json" : "/failed.json"), problem);
  };
  return finished;
}

}  // namespace coopt
