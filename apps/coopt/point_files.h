// point_files.h: the command line's side of a study's points: each point's folder
// DIR/points/NNN, its files, its line on stdout, and its `coopt solve` arguments when it
// is emitted as a job.
#pragma once

#include <functional>
#include <string>

#include "coopt/io/outcome_file.h"
#include "coopt/study/continuation.h"
#include "solve_args.h"

namespace coopt {

/// DIR/points/NNN (three digits, more when needed).
std::string pointDirectory(const std::string& study_directory, int index);

/// The study's solve arguments with the point's edits as --set settings and its folder as
/// --out; a point that starts from another gets that point's solution.json as --init.
SolveArgs pointSolveArgs(const SolveArgs& study, const study::StudyPoint& point, const std::string& study_directory);

/// Writes a point's files: solution.json and trajectory.csv when it converged and is
/// verified, else its last point as failed.json (and no stale solution.json from an earlier
/// run beside it). An interrupted point writes only failed.json: it is solved again on
/// resume, and its folder's earlier files stay until then.
void writePointFiles(const study::SolveReport& report, const std::string& point_directory);

/// A point's exit status, as `coopt solve` would give it: 0, 1, 3 or 130 (interrupted).
int pointExitCode(const study::PointResult& result);

/// The line printed for a solved point: index, what it is, status, J, iterations, time.
std::string pointLine(const study::PointResult& result, const std::string& what);

using PointLabels = std::function<io::Labels(const study::StudyPoint&)>;

/// The continuation observer of `coopt sweep` and `coopt pareto`: a line per point on
/// stdout, and the point's files in DIR/points/NNN, with its outcome.json (labelled with
/// `labels` and warm_from), which a resume reads back (study_resume.h).
class PointPrinter : public study::ContinuationObserver {
 public:
  PointPrinter(std::string directory, std::function<std::string(const study::StudyPoint&)> describe, PointLabels labels)
      : directory_(std::move(directory)), describe_(std::move(describe)), labels_(std::move(labels)) {}
  void solved(const study::StudyPoint& point, const study::SolveReport& report, study::PointResult& result) override;
  void refused(const study::StudyPoint& point, const std::string& why, study::PointResult& result) override;
  void kept(const study::StudyPoint& point, const study::PointResult& result) override;

 private:
  std::string directory_;
  std::function<std::string(const study::StudyPoint&)> describe_;
  PointLabels labels_;
};

/// Writes a solved point's outcome.json (labels plus warm_from); throws std::runtime_error.
void writePointOutcome(const study::PointResult& result, io::Labels labels, const std::string& point_directory);

}  // namespace coopt
