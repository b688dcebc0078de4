#include "coopt/io/start_executors.h"

#include <filesystem>
#include <stdexcept>

namespace coopt::io {

std::vector<study::StartResult> ProcessExecutor::run(const std::vector<study::StartPlan>& starts,
                                                     const std::function<void(const study::StartResult&)>& done) {
  std::vector<Job> jobs;
  for (const study::StartPlan& plan : starts) jobs.push_back(job_of_(plan));
  std::vector<study::StartResult> results(starts.size());
  for (size_t i = 0; i < starts.size(); ++i) {
    results[i].plan = starts[i];
    results[i].location = jobs[i].dir;
    results[i].error = "not started (interrupted)";
  }
  outcomes_.assign(starts.size(), std::nullopt);
  runJobs(program_, jobs, workers_, [&](size_t i, int status) {
    study::StartResult& r = results[i];
    r.error.clear();
    if (std::filesystem::exists(std::filesystem::path(jobs[i].dir) / "outcome.json")) {
      try {
        outcomes_[i] = readOutcomeFile(jobs[i].dir);
        r.run = outcomes_[i]->run;
      } catch (const std::invalid_argument& e) {
        r.error = e.what();
      }
    } else {
      r.error = "exit status " + std::to_string(status) + " and no outcome.json (see " + jobs[i].dir + "/log.txt)";
    }
    if (done) done(r);
  }, stop_);
  return results;
}

std::vector<study::StartResult> JobListExecutor::run(const std::vector<study::StartPlan>& starts,
                                                     const std::function<void(const study::StartResult&)>&) {
  std::vector<Job> jobs;
  std::vector<study::StartResult> results;
  for (const study::StartPlan& plan : starts) {
    jobs.push_back(job_of_(plan));
    results.push_back({plan, std::nullopt, nullptr, jobs.back().dir, "written to the job list " + path_});
  }
  writeJobList(program_, jobs, path_);
  return results;
}

}  // namespace coopt::io
