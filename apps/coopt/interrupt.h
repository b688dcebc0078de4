// interrupt.h: Ctrl-C (SIGINT) and a scheduler's SIGTERM, for the commands that solve. The
// first signal requests a stop on the token the solves hold (Ipopt stops at its next
// iteration, a study after its running points); a second ends the program at once, exit 130.
#pragma once

#include "coopt/stop_token.h"

namespace coopt {

/// Installs the handlers (once per process) and returns the token they request a stop on.
StopToken installInterruptHandlers();

}  // namespace coopt
