// plot_runner.h: `coopt plot DIR` runs the plotting module (apps/plot/coopt_plot.py) on
// DIR/solution.json with Debian's Python and matplotlib. The same for the multi-start's
// distribution (apps/plot/multistart_plot.py) and for `coopt sweep` and `coopt pareto`
// (apps/plot/coopt_study_plot.py on their CSV). The modules, not this program, know
// figures; this only finds them and runs them without a shell.
#pragma once

#include <string>

namespace coopt {

/// The module's path: $COOPT_PLOT_SCRIPT if set, else the installed copy next to the
/// program (../share/coopt/coopt_plot.py), else the source tree's.
std::string plotScript();

/// The same for coopt_study_plot.py, with $COOPT_STUDY_PLOT_SCRIPT.
std::string studyPlotScript();

/// Runs `python plotScript() directory` and returns its exit status: 0 written, 2 a
/// missing or malformed solution.json, 1 anything else (including no Python).
int runPlot(const std::string& directory);

/// Runs apps/plot/multistart_plot.py (found like plotScript(), or $COOPT_MULTISTART_PLOT_SCRIPT)
/// on DIR/multistart.json, writing DIR/multistart.png; the same exit statuses.
int runMultistartPlot(const std::string& directory);

/// Runs `python studyPlotScript() kind directory` (kind "sweep" or "pareto": it reads
/// DIR/KIND.csv and writes DIR/KIND.png); the exit status as runPlot's.
int runStudyPlot(const std::string& kind, const std::string& directory);

}  // namespace coopt
