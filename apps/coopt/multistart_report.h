// multistart_report.h: what a multi-start found, from its starts' outcome.json files,
// the same whether they ran here or elsewhere and were merged (`coopt merge`): the table of
// distinct local optima, DIR/multistart.json, the best verified start's solution.json and
// trajectory.csv copied to DIR, and DIR/multistart.png.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "coopt/io/outcome_file.h"
#include "coopt/study/optimum_clusters.h"

namespace coopt {

/// starts: every start's outcome, of one problem; missing: starts that wrote none (bad
/// input, e.g. dynamics not finite at their guess). Returns the exit status: 0 written,
/// 1 no start was solved and verified (DIR/solution.json is then left as it was), 4 all
/// written but the figure. Throws std::runtime_error if a file cannot be written.
int reportMultistart(const std::vector<io::RunOutcome>& starts, int missing, const std::string& out, std::ostream& table,
                     const study::ClusterTolerance& tolerance = {});

}  // namespace coopt
