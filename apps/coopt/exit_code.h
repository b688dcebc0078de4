// exit_code.h: the exit statuses every coopt command shares.
#pragma once

namespace coopt {

/// kInterrupted: stopped by SIGINT or SIGTERM (128 + SIGINT, as a shell reports Ctrl-C).
enum ExitCode { kSolved = 0, kSolverFailed = 1, kBadInput = 2, kVerificationFailed = 3, kPlotFailed = 4, kInterrupted = 130 };

}  // namespace coopt
