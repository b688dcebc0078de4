#include "multistart_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "job_list.h"
#include "multistart.h"
#include "multistart_report.h"

namespace coopt {
namespace {

namespace fs = std::filesystem;


}  // namespace

int runMultistart(const ProblemRegistry& registry, SolveArgs args, const MultistartArgs& m, std::ostream& out) {
  if (!m.max_iter_given) args.ipopt.max_iterations = kMultistartMaxIter;
  std::vector<Job> jobs;
  try {
    prepareSolve(registry, args);  // bad input is said once, here, not by every start
    jobs = multistartJobs(args, m.starts, m.seed);
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return 2;
  }
  const std::string dir = fs::absolute(args.out).lexically_normal().string();
  if (!m.emit_jobs.empty()) {
    try {
      writeJobList(jobs, m.emit_jobs);
    } catch (const std::runtime_error& e) {
      std::cerr << "coopt: " << e.what() << "\n";
      return 2;
    }
    printHowToRunJobs(out, m.emit_jobs, jobs.size(), dir);
    return 0;
  }
  out << "multi-start   " << args.problem << ": " << m.starts << " starts from random guesses (seed " << m.seed
      << "), max_iter " << args.ipopt.max_iterations << " each, " << m.jobs << " at a time, in " << dir << "/starts\n";
  const auto began = std::chrono::steady_clock::now();
  runJobs(jobs, m.jobs, [&](size_t i, int status) {
    out << "  start " << fs::path(jobs[i].dir).filename().string() << " exit " << status << "\n" << std::flush;
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::vector<RunOutcome> outcomes;
  int missing = 0;
  for (const Job& job : jobs) {
    if (fs::exists(fs::path(job.dir) / "outcome.json")) {
      try {
        outcomes.push_back(readOutcomeFile(job.dir));
        continue;
      } catch (const std::invalid_argument& e) {
        std::cerr << "coopt: " << e.what() << "\n";
      }
    }
    ++missing;
  }
  char line[96];
  std::snprintf(line, sizeof line, "ran           %zu starts in %.1f s wall time\n", jobs.size(), seconds);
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
