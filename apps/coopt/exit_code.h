// exit_code.h: the exit statuses every coopt command shares.
#pragma once

namespace coopt {

enum ExitCode { kSolved = 0, kSolverFailed = 1, kBadInput = 2, kVerificationFailed = 3, kPlotFailed = 4 };

}  // namespace coopt
