#include "multistart_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "coopt/io/start_executors.h"
#include "coopt/study/multistart.h"
#include "coopt/worker_pool.h"
#include "exit_code.h"
#include "job_hint.h"
#include "multistart_report.h"
#include "study_manifest.h"

namespace coopt {
namespace {

namespace fs = std::filesystem;

std::string absolute(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

// DIR/starts/NNN, NNN the start's index from 000.
std::string startDirectory(const std::string& out, int start) {
  char name[16];
  std::snprintf(name, sizeof name, "%03d", start);
  return (fs::path(out) / "starts" / name).string();
}

// One start as a self-contained `coopt solve` command: the study's portable arguments, its
// seed and labels, its folder.
io::JobOfStart startJobs(const SolveArgs& args) {
  const SolveArgs portable = coopt::portable(args);
  const std::string out = absolute(args.out);
  return [portable, out](const study::StartPlan& plan) {
    const std::string seed = std::to_string(plan.seed), dir = startDirectory(out, plan.index);
    io::Job job{{"solve"}, dir};
    for (const std::string& s : solveArguments(portable)) job.args.push_back(s);
    if (portable.threads > 0) job.args.insert(job.args.end(), {"--threads", std::to_string(portable.threads)});
    for (const std::string& s : {std::string("--random-guess"), seed, std::string("--label"), std::string("study=multistart"),
                                 std::string("--label"), "start=" + std::to_string(plan.index), std::string("--label"),
                                 "seed=" + seed, std::string("--out"), dir})
      job.args.push_back(s);
    return job;
  };
}

StudyManifest manifestOf(const SolveArgs& args, const MultistartArgs& m) {
  StudyManifest manifest{"multistart", solveArguments(portable(args))};
  for (const std::string& s : {std::string("--multistart"), std::to_string(m.starts), std::string("--seed"),
                               std::to_string(m.seed)})
    manifest.arguments.push_back(s);
  return manifest;
}

// A start a resume need not run again: its outcome.json is there, of this start, and the
// solve ended by itself (an interrupted one runs again).
std::optional<io::RunOutcome> finishedStart(const std::string& dir, const study::StartPlan& plan) {
  if (!fs::exists(fs::path(dir) / "outcome.json")) return std::nullopt;
  try {
    io::RunOutcome o = io::readOutcomeFile(dir);
    const auto label = [&](const char* key) { return o.labels.count(key) ? o.labels.at(key) : std::string(); };
    if (o.run.solver.status == SolverStatus::kInterrupted || label("start") != std::to_string(plan.index) ||
        label("seed") != std::to_string(plan.seed))
      return std::nullopt;
    return o;
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // unreadable: run it again
  }
}

}  // namespace

int runMultistart(const ProblemRegistry& registry, SolveArgs args, const MultistartArgs& m, std::ostream& out) {
  if (!m.max_iter_given) args.ipopt.max_iterations = study::kMultistartMaxIter;
  const study::MultistartOptions options{m.starts, m.seed, {}};
  std::string program;
  try {
    prepareSolve(registry, args);  // bad input is said once, here, not by every start
    program = io::currentProgram();
  } catch (const std::exception& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  const std::string dir = absolute(args.out);
  if (!m.emit_jobs.empty()) {
    io::JobListExecutor list(program, startJobs(args), m.emit_jobs);
    try {
      list.run(study::startPlans(options), {});  // nothing runs, so nothing to cluster
    } catch (const std::runtime_error& e) {
      std::cerr << "coopt: " << e.what() << "\n";
      return 2;
    }
    printHowToRunJobs(out, m.emit_jobs, static_cast<size_t>(m.starts), dir);
    return 0;
  }
  // What is already done (a resume), and the rest to run; a fresh study first clears the
  // outcomes an earlier study left in DIR, which a later resume would otherwise take as its own.
  const std::vector<study::StartPlan> plans = study::startPlans(options);
  std::vector<std::optional<io::RunOutcome>> outcomes(plans.size());
  std::vector<study::StartPlan> to_run;
  try {
    if (m.resume) checkStudyManifest(dir, manifestOf(args, m));
    for (const study::StartPlan& plan : plans) {
      const std::string start_dir = startDirectory(dir, plan.index);
      if (m.resume) outcomes[static_cast<size_t>(plan.index)] = finishedStart(start_dir, plan);
      else fs::remove(fs::path(start_dir) / "outcome.json");
      if (!outcomes[static_cast<size_t>(plan.index)]) to_run.push_back(plan);
    }
    if (!m.resume) writeStudyManifest(dir, manifestOf(args, m));
  } catch (const std::exception& e) {  // another study, or a folder that cannot be written
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  out << "multi-start   " << args.problem << ": " << m.starts << " starts from random guesses (seed " << m.seed
      << "), max_iter " << args.ipopt.max_iterations << " each, " << m.jobs << " at a time, in " << dir << "/starts\n";
  if (m.resume)
    out << "resume        " << plans.size() - to_run.size() << " of " << plans.size() << " starts already finished\n";
  const auto began = std::chrono::steady_clock::now();
  // J starts at a time share the cores: each evaluates on its share of them, unless told.
  SolveArgs child = args;
  if (child.threads == 0) child.threads = std::max(1, WorkerPool::hardwareThreads() / std::max(1, m.jobs));
  io::ProcessExecutor children(program, startJobs(child), m.jobs, args.stop);
  // The report below clusters the outcomes it reads (as coopt merge does), so the starts are
  // run here without study::multistart's own clustering.
  std::vector<size_t> position(plans.size());  // of each start in to_run
  for (size_t i = 0; i < to_run.size(); ++i) position[static_cast<size_t>(to_run[i].index)] = i;
  children.run(to_run, [&](const study::StartResult& r) {
    if (!r.run && !r.error.empty() && r.error.rfind("exit status", 0) != 0) std::cerr << "coopt: " << r.error << "\n";
    const std::optional<io::RunOutcome>& o = children.outcomes()[position[static_cast<size_t>(r.plan.index)]];
    out << "  start " << fs::path(r.location).filename().string()
        << (o ? " exit " + std::to_string(o->exit_code) : std::string(" without an outcome")) << "\n" << std::flush;
  });
  for (size_t i = 0; i < to_run.size(); ++i) outcomes[static_cast<size_t>(to_run[i].index)] = children.outcomes()[i];
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  // Interrupted unless every start finished anyway (a signal after the last one ended).
  int finished = 0;
  for (const std::optional<io::RunOutcome>& o : outcomes) finished += o && o->run.solver.status != SolverStatus::kInterrupted;
  if (args.stop.stopRequested() && finished < m.starts) {
    std::cerr << "coopt: interrupted with " << finished << " of " << m.starts << " starts finished (kept in " << dir
              << "/starts); " << dir << "/solution.json left unchanged; continue with the same command and --resume "
              << dir << "\n";
    return kInterrupted;
  }
  std::vector<io::RunOutcome> all;
  int missing = 0;
  for (const std::optional<io::RunOutcome>& o : outcomes) {
    if (o) all.push_back(*o);
    else ++missing;
  }
  char line[96];
  std::snprintf(line, sizeof line, "ran           %zu starts in %.1f s wall time\n", to_run.size(), seconds);
  out << line;
  if (all.empty()) {
    std::cerr << "coopt: no start wrote an outcome.json (see " << dir << "/starts/*/log.txt); " << dir
              << "/solution.json left unchanged\n";
    return 1;
  }
  try {
    return reportMultistart(all, missing, dir, out);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace coopt
