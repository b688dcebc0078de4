// plot_runner.h: `coopt plot DIR` runs the plotting module (apps/plot/coopt_plot.py) on
// DIR/solution.json with Debian's Python and matplotlib. The module, not this program,
// knows figures; this only finds it and runs it without a shell. The same for the
// multi-start's distribution (apps/plot/multistart_plot.py).
#pragma once

#include <string>

namespace coopt {

/// The module's path: $COOPT_PLOT_SCRIPT if set, else the installed copy next to the
/// program (../share/coopt/coopt_plot.py), else the source tree's.
std::string plotScript();

/// Runs `python plotScript() directory` and returns its exit status: 0 written, 2 a
/// missing or malformed solution.json, 1 anything else (including no Python).
int runPlot(const std::string& directory);

/// Runs apps/plot/multistart_plot.py (found like plotScript(), or $COOPT_MULTISTART_PLOT_SCRIPT)
/// on DIR/multistart.json, writing DIR/multistart.png; the same exit statuses.
int runMultistartPlot(const std::string& directory);

}  // namespace coopt
