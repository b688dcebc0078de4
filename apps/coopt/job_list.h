// job_list.h: the jobs of a study (multi-start, sweep, Pareto front), each one `coopt
// solve` command with its own output folder: run here by a few worker processes, or
// written out as shell commands for GNU parallel or a Slurm job array on other machines.
//
// Each job is a separate process, never a thread: MUMPS, Ipopt's linear solver here, is
// not thread-safe (coin-or/Ipopt issue #733), so two solves cannot share one process.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace coopt {

struct Job {
  std::vector<std::string> args;  ///< the arguments after the coopt program, e.g. {"solve", "bat_perch", ...}
  std::string dir;                ///< its output folder; its stdout and stderr go to dir/log.txt
};

/// The running program's absolute path (/proc/self/exe), which each job runs.
std::string currentProgram();

/// Runs every job, at most `workers` at a time (posix_spawn of currentProgram()), creating
/// each dir first and removing an earlier dir/outcome.json (a job that ends in bad input
/// writes none, and must not leave a previous run's behind), and returns each job's exit status in order (-1 if it could not be
/// started or was killed by a signal). on_done, if given, is called as each job ends.
std::vector<int> runJobs(const std::vector<Job>& jobs, int workers,
                         const std::function<void(size_t job, int status)>& on_done = {});

/// `word` as one shell word: itself if it is plain, else in single quotes.
std::string shellQuote(const std::string& word);

/// One self-contained line per job, doing what runJobs does:
/// mkdir -p DIR && rm -f DIR/outcome.json && exec PROGRAM ARGS... > DIR/log.txt 2>&1,
/// with currentProgram() and the arguments shell-quoted, for `parallel < FILE` or
/// `sed -n "${SLURM_ARRAY_TASK_ID}p" FILE | bash`. Job dirs should be absolute. Throws
/// std::runtime_error naming the file if it cannot be written.
void writeJobList(const std::vector<Job>& jobs, const std::string& path);

/// How to run the job list in `file` (GNU parallel, a Slurm array) and gather its `jobs`
/// folders under `dir` with coopt merge.
void printHowToRunJobs(std::ostream& out, const std::string& file, size_t jobs, const std::string& dir);

}  // namespace coopt
