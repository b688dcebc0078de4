#include "multistart_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "coopt/io/start_executors.h"
#include "coopt/study/multistart.h"
#include "job_hint.h"
#include "multistart_report.h"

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

// One start as a self-contained `coopt solve` command: the study's arguments with --plugin
// and --config made absolute (so the line runs from anywhere), its seed and labels, its folder.
io::JobOfStart startJobs(const SolveArgs& args) {
  SolveArgs portable = args;
  for (std::string& p : portable.plugins) p = absolute(p);
  if (!portable.config.empty()) portable.config = absolute(portable.config);
  const std::string out = absolute(args.out);
  return [portable, out](const study::StartPlan& plan) {
    const std::string seed = std::to_string(plan.seed), dir = startDirectory(out, plan.index);
    io::Job job{{"solve"}, dir};
    for (const std::string& s : solveArguments(portable)) job.args.push_back(s);
    for (const std::string& s : {std::string("--random-guess"), seed, std::string("--label"), std::string("study=multistart"),
                                 std::string("--label"), "start=" + std::to_string(plan.index), std::string("--label"),
                                 "seed=" + seed, std::string("--out"), dir})
      job.args.push_back(s);
    return job;
  };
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
    return 2;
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
  out << "multi-start   " << args.problem << ": " << m.starts << " starts from random guesses (seed " << m.seed
      << "), max_iter " << args.ipopt.max_iterations << " each, " << m.jobs << " at a time, in " << dir << "/starts\n";
  const auto began = std::chrono::steady_clock::now();
  io::ProcessExecutor children(program, startJobs(args), m.jobs);
  // The report below clusters the outcomes it reads (as coopt merge does), so the starts are
  // run here without study::multistart's own clustering.
  children.run(study::startPlans(options), [&](const study::StartResult& r) {
    if (!r.run && !r.error.empty() && r.error.rfind("exit status", 0) != 0) std::cerr << "coopt: " << r.error << "\n";
    const std::optional<io::RunOutcome>& o = children.outcomes()[static_cast<size_t>(r.plan.index)];
    out << "  start " << fs::path(r.location).filename().string()
        << (o ? " exit " + std::to_string(o->exit_code) : std::string(" without an outcome")) << "\n" << std::flush;
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::vector<io::RunOutcome> outcomes;
  int missing = 0;
  for (const std::optional<io::RunOutcome>& o : children.outcomes()) {
    if (o) outcomes.push_back(*o);
    else ++missing;
  }
  char line[96];
  std::snprintf(line, sizeof line, "ran           %d starts in %.1f s wall time\n", m.starts, seconds);
  out << line;
  if (outcomes.empty()) {
    std::cerr << "coopt: no start wrote an outcome.json (see " << dir << "/starts/*/log.txt); " << dir
              << "/solution.json left unchanged\n";
    return 1;
  }
  try {
    return reportMultistart(outcomes, missing, dir, out);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace coopt
