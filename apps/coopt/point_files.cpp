#include "point_files.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "coopt/io/settings.h"
#include "coopt/io/solution_files.h"
#include "exit_code.h"

namespace coopt {

std::string pointDirectory(const std::string& study_directory, int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%03d", index);
  return study_directory + "/points/" + buf;
}

SolveArgs pointSolveArgs(const SolveArgs& study, const study::StudyPoint& point, const std::string& study_directory) {
  SolveArgs a = study;
  for (const study::ProblemEdit& e : point.edits) a.set.push_back(io::settingText(e));
  a.out = pointDirectory(study_directory, point.index);
  a.plot = false;
  if (point.warm_from >= 0) a.init = pointDirectory(study_directory, point.warm_from) + "/solution.json";
  return a;
}

void writePointFiles(const study::SolveReport& report, const std::string& dir) {
  // A failed solve is verified too (to say how far it is from the physics), so both count.
  if (report.good()) {
    io::writeSolutionFiles(report, dir);
    return;
  }
  if (report.solver.status == SolverStatus::kInterrupted) {
    if (report.hasIterate()) io::writeFailedSolution(report, dir);
    return;
  }
  // The folder must not say more than the table: a result from an earlier run goes.
  std::error_code ec;
  std::filesystem::remove(dir + "/solution.json", ec);
  std::filesystem::remove(dir + "/trajectory.csv", ec);
  if (report.hasIterate()) io::writeFailedSolution(report, dir);
}

std::string pointLine(const study::PointResult& r, const std::string& what) {
  char line[200];
  std::snprintf(line, sizeof line, "%3d  %-28s  %-22s  J = %-12.7g  %4d it  %6.2f s  %s", r.index, what.c_str(),
                statusName(r.run.solver.status).c_str(), r.run.solver.objective, r.run.solver.iterations,
                r.run.solver.wall_time, r.verified() ? "verified" : "NOT verified");
  return line + (r.warm_from >= 0 ? "  (from " + std::to_string(r.warm_from) + ")" : std::string());
}

int pointExitCode(const study::PointResult& r) {
  if (r.run.solver.status == SolverStatus::kInterrupted) return kInterrupted;
  if (!r.converged()) return kSolverFailed;
  return r.verified() ? kSolved : kVerificationFailed;
}

void writePointOutcome(const study::PointResult& result, io::Labels labels, const std::string& dir) {
  labels["warm_from"] = std::to_string(result.warm_from);
  io::writeOutcomeFile(result.run, pointExitCode(result), labels, dir);
}

void PointPrinter::solved(const study::StudyPoint& point, const study::SolveReport& report, study::PointResult& result) {
  std::cout << pointLine(result, describe_(point)) << std::endl;
  const std::string dir = pointDirectory(directory_, point.index);
  if (result.converged() || report.hasIterate()) writePointFiles(report, dir);
  writePointOutcome(result, labels_(point), dir);  // last: a resume trusts a point by it
}

void PointPrinter::kept(const study::StudyPoint& point, const study::PointResult& result) {
  std::cout << pointLine(result, describe_(point)) << "  (finished before)" << std::endl;
}

void PointPrinter::refused(const study::StudyPoint& point, const std::string& why, study::PointResult& result) {
  std::cerr << "coopt: point " << point.index << ": " << why << "\n";
  std::cout << pointLine(result, describe_(point)) << std::endl;
}

}  // namespace coopt
