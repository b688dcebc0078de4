#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "coopt/io/job_list.h"
#include "coopt/io/outcome_file.h"
#include "coopt/io/study_table.h"
#include "coopt/study/pareto.h"
#include "exit_code.h"
#include "job_hint.h"
#include "plot_runner.h"
#include "point_files.h"
#include "coopt/io/settings.h"
#include "coopt/io/solution_reader.h"
#include "study_commands.h"
#include "study_jobs.h"
#include "study_manifest.h"
#include "study_resume.h"

namespace coopt {
namespace {

using study::ParetoMeasure;
using study::ParetoRow;
using study::PointResult;
using study::StudyPoint;

// "F1,F2" into the measure F2; F1 must be the problem's own objective.
ParetoMeasure parseObjectives(const TrajectoryProblem& problem, const std::string& text) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw std::invalid_argument("--objectives " + text + ": expected two names, F1,F2");
  const std::string f1 = text.substr(0, comma);
  if (f1 != "objective" && f1 != problem.objective_name)
    throw std::invalid_argument("--objectives: the first objective must be " + problem.name + "'s own, '" +
                                problem.objective_name + "' (or 'objective'), not '" + f1 + "'");
  return study::parseMeasure(problem, text.substr(comma + 1));
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

StudyManifest manifestOf(const SolveArgs& study, const ParetoSpec& spec) {
  StudyManifest m{"pareto", solveArguments(portable(study))};
  for (const std::string& s : {std::string("--objectives"), spec.objectives, std::string("--points"),
                               std::to_string(spec.points)})
    m.arguments.push_back(s);
  if (spec.to) {
    m.arguments.push_back("--to");
    m.arguments.push_back(io::exactText(*spec.to));
  }
  return m;
}

}  // namespace

int runPareto(const ProblemRegistry& registry, const SolveArgs& given, const ParetoSpec& spec) {
  SolveArgs study = given;  // emitted jobs may run in another folder: absolute output folders
  if (!spec.emit_jobs.empty()) study.out = std::filesystem::absolute(given.out).lexically_normal().string();
  study::SolveSetup setup;
  ParetoMeasure measure;
  try {
    setup = prepareSolve(registry, study);
    measure = parseObjectives(setup.problem, spec.objectives);
    if (spec.points < 2) throw std::invalid_argument("--points " + std::to_string(spec.points) + ": at least 2");
    if (spec.to) study::epsilonEdit(measure, setup.problem, *spec.to);  // refuses an end no bound can reach
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  const TrajectoryProblem& problem = setup.problem;
  const std::string unit = measure.unit.empty() ? "" : " " + measure.unit;
  auto describe = [&](const StudyPoint& p) { return measure.name + " <= " + number(p.value) + unit; };

  auto labels = [&](const StudyPoint& p) { return paretoLabels(measure, p.index, p.value, spec.points); };
  const bool local = spec.emit_jobs.empty();

  // Point 0, the unconstrained optimum, says where the front starts; a resume takes it from
  // DIR/points/000 if it was finished there.
  study::ParetoAnchor anchor;
  bool anchor_kept = false;
  try {
    if (local && spec.resume) {
      checkStudyManifest(study.out, manifestOf(study, spec));
      const StudyPoint zero{0, PointResult::kNaN, {}, -1};
      if (const std::optional<io::RunOutcome> o = finishedPoint(study.out, zero, "epsilon"); o && o->run.good()) {
        anchor = study::keptParetoAnchor(
            measure, keptRow(zero, *o), io::readSolution(pointDirectory(study.out, 0) + "/solution.json", problem));
        anchor_kept = true;
      }
    }
    if (!anchor_kept) anchor = study::solveParetoAnchor(setup, measure);
  } catch (const std::exception& e) {  // bad input, another study, a folder that cannot be written
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  const study::SolveReport& first = anchor.report;
  if (first.solver.status == SolverStatus::kInterrupted) {
    std::cerr << "coopt: interrupted at the unconstrained optimum; nothing kept\n";
    return kInterrupted;
  }
  if (!anchor.row.result.verified()) {
    std::cerr << "coopt: the unconstrained optimum (" << statusName(first.solver.status) << ", "
              << (anchor.row.result.converged() ? "not verified" : "not converged")
              << ") gives no front; nothing written\n";
    return anchor.row.result.converged() ? kVerificationFailed : kSolverFailed;
  }
  const double start = anchor.start;
  double end = start;
  std::vector<StudyPoint> points;
  try {
    end = study::frontEnd(measure, problem, start, spec.to, "--to");
    points = study::paretoPoints(problem, measure, start, end, spec.points);
    study::checkPoints(setup, points);
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  // A fresh front, its input found good, forgets an earlier study's points in DIR.
  try {
    if (local && !spec.resume) {
      clearPointOutcomes(study.out, points);
      writeStudyManifest(study.out, manifestOf(study, spec));
    }
  } catch (const std::exception& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  std::cout << "pareto " << problem.name << ": " << problem.objective_name << " against " << measure.name << " from "
            << number(start) << unit << " down to " << number(end) << unit << " in " << points.size() << " points\n";
  std::cout << pointLine(anchor.row.result, measure.name + " free") << (anchor_kept ? "  (finished before)" : "")
            << std::endl;

  if (!spec.emit_jobs.empty()) {
    // Point 0 is solved here (the epsilons need its F2); its files and outcome go where the
    // jobs' will, and every job starts from its solution.
    try {
      const std::string dir0 = pointDirectory(study.out, 0);
      writePointFiles(first, dir0);
      io::writeOutcomeFile(study::summarize(first), kSolved, paretoLabels(measure, 0, PointResult::kNaN, spec.points),
                           dir0);
      io::writeJobList(io::currentProgram(), paretoJobs(study, measure, points), spec.emit_jobs);
    } catch (const std::runtime_error& e) {
      std::cerr << "coopt: " << e.what() << "\n";
      return kBadInput;
    }
    printHowToRunJobs(std::cout, spec.emit_jobs, points.size() - 1, study.out);
    return kSolved;
  }
  std::vector<ParetoRow> rows;
  try {
    if (!anchor_kept) {
      writePointFiles(first, pointDirectory(study.out, 0));
      writePointOutcome(anchor.row.result, labels(points.front()), pointDirectory(study.out, 0));
    }
    PointPrinter printer(study.out, describe, labels);
    const study::FinishedPoints finished =
        spec.resume ? finishedPoints(study.out, points, "epsilon", problem) : study::FinishedPoints{};
    rows = study::solveParetoFront(setup, measure, anchor, points, printer, finished);
  } catch (const std::exception& e) {  // bad input, or a point's files that cannot be written
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  std::vector<PointResult> results;
  for (const ParetoRow& r : rows) results.push_back(r.result);
  if (study::interrupted(points, results)) {  // only a stop request leaves points unsolved
    std::cerr << "coopt: interrupted; the finished points are in " << study.out << "/points, " << study.out
              << "/pareto.csv left unchanged; continue with the same command and --resume " << study.out << "\n";
    return kInterrupted;
  }
  try {
    io::writeParetoTable(study.out + "/pareto.csv", first.problem, measure, rows);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  int on_front = 0;
  for (const ParetoRow& r : rows) on_front += r.onFront();
  std::cout << "front         " << on_front << " of " << rows.size() << " points (the rest failed or are dominated)\n";
  std::cout << "wrote         " << study.out << "/pareto.csv and " << study.out << "/points/\n";
  const int status = study::studyExitCode(results);
  if (runStudyPlot("pareto", study.out) != 0) {
    std::cerr << "coopt: " << study.out << "/pareto.csv is written, but its figure could not be made\n";
    return status == kSolved ? kPlotFailed : status;
  }
  if (status != kSolved) std::cerr << "coopt: not every point of the front was solved and verified (see pareto.csv)\n";
  return status;
}

}  // namespace coopt
