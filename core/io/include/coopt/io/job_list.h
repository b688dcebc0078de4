// coopt/io/job_list.h: the jobs of a study (multi-start, sweep, Pareto front), each one
// command of a program (`coopt solve ...`) with its own output folder: run here by a few
// worker processes, or written out as shell commands for GNU parallel or a Slurm job array.
//
// Each job is a separate process, never a thread: MUMPS, Ipopt's linear solver here, is
// not thread-safe (coin-or/Ipopt issue #733), so two solves cannot share one process.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "coopt/stop_token.h"

namespace coopt::io {

struct Job {
  std::vector<std::string> args;  ///< the arguments after the coopt program, e.g. {"solve", "bat_perch", ...}
  std::string dir;                ///< its output folder; its stdout and stderr go to dir/log.txt
};

/// The running program's absolute path (/proc/self/exe).
std::string currentProgram();

/// Runs every job as `program ARGS...`, at most `workers` at a time (posix_spawn), creating
/// each dir first and removing an earlier dir/outcome.json (a job that ends in bad input
/// writes none, and must not leave a previous run's behind). Returns each job's exit status
/// in order (-1 if it could not be started or was killed by a signal). Waits for the jobs'
/// own processes only: other children of the calling program are left alone. on_done, if
/// given, is called as each job ends.
///
/// Once `stop` is requested no job is started; the running ones get SIGINT once (each job
/// runs in its own process group, so a terminal's Ctrl-C reaches them only through here,
/// never twice) and are waited for. Jobs never started keep status -1 and get no on_done.
std::vector<int> runJobs(const std::string& program, const std::vector<Job>& jobs, int workers,
                         const std::function<void(size_t job, int status)>& on_done = {},
                         const StopToken& stop = {});

/// `word` as one shell word: itself if it is plain, else in single quotes.
std::string shellQuote(const std::string& word);

/// One self-contained line per job, doing what runJobs does:
/// mkdir -p DIR && rm -f DIR/outcome.json && exec PROGRAM ARGS... > DIR/log.txt 2>&1,
/// shell-quoted, for `parallel < FILE` or `sed -n "${SLURM_ARRAY_TASK_ID}p" FILE | bash`.
/// Job dirs should be absolute. Throws std::runtime_error naming the file if it cannot be written.
void writeJobList(const std::string& program, const std::vector<Job>& jobs, const std::string& path);

}  // namespace coopt::io
