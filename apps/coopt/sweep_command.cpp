#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "coopt/io/job_list.h"
#include "coopt/io/settings.h"
#include "coopt/io/study_table.h"
#include "coopt/study/sweep.h"
#include "exit_code.h"
#include "job_hint.h"
#include "plot_runner.h"
#include "point_files.h"
#include "study_commands.h"
#include "study_jobs.h"
#include "study_manifest.h"
#include "study_resume.h"

namespace coopt {
namespace {

using study::PointResult;
using study::StudyPoint;
using study::SweepSpec;

std::string display(double si, const TrajectoryProblem& problem) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", si * problem.param_display_scale);
  return std::string(buf) + (problem.param_unit.empty() ? "" : " " + problem.param_unit);
}

StudyManifest manifestOf(const SolveArgs& study, const SweepSpec& spec) {
  StudyManifest m{"sweep", solveArguments(portable(study))};
  for (const std::string& s : {std::string("--param"), spec.param, std::string("--mode"), study::toString(spec.mode),
                               std::string("--from"), io::exactText(spec.from), std::string("--to"),
                               io::exactText(spec.to), std::string("--steps"), std::to_string(spec.steps)})
    m.arguments.push_back(s);
  return m;
}

}  // namespace

int runSweep(const ProblemRegistry& registry, const SolveArgs& study, const SweepSpec& spec, const std::string& emit_jobs,
             bool resume) {
  std::vector<StudyPoint> points;
  study::SolveSetup setup;
  try {
    setup = prepareSolve(registry, study);
    points = study::sweepPoints(setup.problem, spec);
    study::checkPoints(setup, points);
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  if (!emit_jobs.empty()) {
    SolveArgs anywhere = study;  // jobs may run in another folder: absolute output folders
    anywhere.out = std::filesystem::absolute(study.out).lexically_normal().string();
    try {
      io::writeJobList(io::currentProgram(), sweepJobs(anywhere, spec, points), emit_jobs);
    } catch (const std::runtime_error& e) {
      std::cerr << "coopt: " << e.what() << "\n";
      return kBadInput;
    }
    printHowToRunJobs(std::cout, emit_jobs, points.size(), anywhere.out);
    return kSolved;
  }
  const TrajectoryProblem& problem = setup.problem;
  // A resume keeps the points finished before; a fresh sweep forgets an earlier one's.
  study::FinishedPoints finished;
  try {
    if (resume) {
      checkStudyManifest(study.out, manifestOf(study, spec));
      finished = finishedPoints(study.out, points, "value", problem, [&](PointResult& row) {
        if (row.converged()) row.sensitivity = study::sweptSensitivity(spec, row.run.sensitivities);
      });
    } else {
      clearPointOutcomes(study.out, points);
      writeStudyManifest(study.out, manifestOf(study, spec));
    }
  } catch (const std::exception& e) {  // another study, or a folder that cannot be written
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  std::cout << "sweep " << problem.name << ": " << spec.param << " (" << study::toString(spec.mode) << ") from "
            << display(spec.from, problem) << " to " << display(spec.to, problem) << " in " << points.size()
            << " points\n";
  study::SweepResult swept;
  try {
    PointPrinter printer(
        study.out, [&](const StudyPoint& point) { return spec.param + " = " + display(point.value, problem); },
        [&](const StudyPoint& point) { return sweepLabels(spec, point); });
    swept = study::sweep(setup, spec, printer, finished);
  } catch (const std::exception& e) {  // bad input, or a point's files that cannot be written
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  const std::vector<PointResult>& results = swept.results;
  if (study::interrupted(swept.points, results)) {  // only a stop request leaves points unsolved
    std::cerr << "coopt: interrupted; the finished points are in " << study.out << "/points, " << study.out
              << "/sweep.csv left unchanged; continue with the same command and --resume " << study.out << "\n";
    return kInterrupted;
  }
  // The table keeps what the solver found; a worse optimum at a looser bound is said here.
  for (const study::WorseLocalOptimum& w : swept.worse)
    std::cerr << "coopt: point " << w.point << " (" << display(swept.points[w.point].value, problem)
              << ") is worse than point " << w.better << " though its bound is looser: a worse local optimum\n";
  try {
    io::writeSweepTable(study.out + "/sweep.csv", study::identityOf(problem), spec, results);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  std::cout << "wrote         " << study.out << "/sweep.csv and " << study.out << "/points/\n";
  const int status = study::studyExitCode(results);
  if (runStudyPlot("sweep", study.out) != 0) {
    std::cerr << "coopt: " << study.out << "/sweep.csv is written, but its figure could not be made\n";
    return status == kSolved ? kPlotFailed : status;  // a failed point says more than a missing figure
  }
  if (status != kSolved) std::cerr << "coopt: not every point of the sweep was solved and verified (see sweep.csv)\n";
  return status;
}

}  // namespace coopt
