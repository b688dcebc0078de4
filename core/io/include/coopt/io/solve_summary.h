// coopt/io/solve_summary.h: the few lines `coopt solve` prints, which Python's
// coopt.Result.summary() returns too.
#pragma once

#include <ostream>
#include <string>

#include "coopt/study/solve_report.h"

namespace coopt::io {

/// The solve's status, cost, objective (in the problem's display unit), its error against a
/// reference if the problem has one, the design, the sensitivities and the verification.
void printSummary(std::ostream& out, const study::SolveReport& report);

/// Why a converged report is not verified, in a clause: the re-simulation, a bound, or both.
std::string whyNotVerified(const study::SolveReport& report);

}  // namespace coopt::io
