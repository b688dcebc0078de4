// program_notes.h: the lines the commands on a problem of several tasks or phases print
// beside a solve's: how it started, each task's refinement, what a refinement left unmet.
#pragma once

#include <string>

#include "coopt/study/program_report.h"

namespace coopt {

/// What a refinement to `tolerance` (0: none) left unmet in the first task that stopped short
/// of it (study::shortfall, named by its task); empty if none did.
std::string refinementShortfall(const study::ProgramReport& report, double tolerance);

/// One line per task that was refined: its solves, first and last intervals, largest estimate.
std::string refinementNote(const study::ProgramReport& report);

/// How a program's solve started, for its status line: "" from the guesses,
/// " (from the saved solution and its multipliers)", ...
std::string startNote(const study::ProgramReport& report);

}  // namespace coopt
