// coopt/io/start_executors.h: the multi-start executors that go through files
// (coopt/study/multistart.h has the in-process one):
//
//   ProcessExecutor   each start a child process of a program (the coopt command line,
//                     say), several at a time, each writing DIR/outcome.json, read back here;
//   JobListExecutor   the starts written as shell commands, one a line, for GNU parallel or
//                     a Slurm array; nothing runs, and a merge gathers their outcome.json later.
//
// The caller says what each start's job is (the program's arguments and its folder).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "coopt/io/job_list.h"
#include "coopt/io/outcome_file.h"
#include "coopt/study/multistart.h"

namespace coopt::io {

using JobOfStart = std::function<Job(const study::StartPlan&)>;

class ProcessExecutor : public study::StartExecutor {
 public:
  /// stop: once requested, no more starts begin and the running ones are interrupted
  /// (runJobs); an interrupted start's outcome.json says Interrupted.
  ProcessExecutor(std::string program, JobOfStart job_of, int workers, StopToken stop = {})
      : program_(std::move(program)), job_of_(std::move(job_of)), workers_(workers), stop_(std::move(stop)) {}
  /// A start never begun (stopped first) has no run and no `done` call.
  std::vector<study::StartResult> run(const std::vector<study::StartPlan>& starts,
                                      const std::function<void(const study::StartResult&)>& done) override;
  /// Each start's outcome.json as read, in the order of the starts run (empty where there was none).
  const std::vector<std::optional<RunOutcome>>& outcomes() const { return outcomes_; }

 private:
  std::string program_;
  JobOfStart job_of_;
  int workers_;
  StopToken stop_;
  std::vector<std::optional<RunOutcome>> outcomes_;
};

class JobListExecutor : public study::StartExecutor {
 public:
  JobListExecutor(std::string program, JobOfStart job_of, std::string path)
      : program_(std::move(program)), job_of_(std::move(job_of)), path_(std::move(path)) {}
  /// Writes the list; every result has no run and its job's folder as location.
  std::vector<study::StartResult> run(const std::vector<study::StartPlan>& starts,
                                      const std::function<void(const study::StartResult&)>& done) override;

 private:
  std::string program_;
  JobOfStart job_of_;
  std::string path_;
};

}  // namespace coopt::io
