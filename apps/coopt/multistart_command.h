// multistart_command.h: `coopt solve NAME --multistart N [--seed S] [--jobs J]
// [--emit-jobs FILE] [--out DIR]` plus every solve option: N starts from random guesses
// (coopt::study::multistart), each a separate `coopt solve --random-guess SEED` process in
// DIR/starts/NNN (coopt::io::ProcessExecutor) run on J workers, or written as a job list
// (coopt::io::JobListExecutor), then reported (multistart_report.h).
//
// Interrupted (SIGINT, SIGTERM: args.stop), no start begins, the running ones stop with
// their last iterate, and the finished ones stay in DIR/starts; exit 130. `--resume DIR`
// runs the same study into DIR again, skipping every start whose outcome.json is there and
// not interrupted, and reports the whole study as an uninterrupted run does.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "coopt/problem_registry.h"
#include "solve_args.h"

namespace coopt {

struct MultistartArgs {
  int starts = 0;
  std::uint64_t seed = 1;
  int jobs = 1;           ///< workers here; main defaults it to the hardware threads
  std::string emit_jobs;  ///< if set, write the job list here instead of running it
  bool max_iter_given = false;  ///< the user's --max-iter, else study::kMultistartMaxIter per start
  bool resume = false;          ///< continue the study in args.out (DIR/study.json must match)
};

/// Returns the exit status: 2 bad input (nothing is run or written; a resume of another
/// study), 130 interrupted, else that of the report (multistart_report.h), or 0 once the
/// job list is written.
int runMultistart(const ProblemRegistry& registry, SolveArgs args, const MultistartArgs& m, std::ostream& out);

}  // namespace coopt
