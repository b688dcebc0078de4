// coopt/io/multistart_file.h: DIR/multistart.json, what a multi-start found: the study's
// problem and units, the clustering tolerance, how many starts solved, failed or were not
// verified, the distinct optima (objective, design, members, verified count, best verified
// start) and every start (folder, labels, status, exit code, objective, t_f, iterations,
// wall time, design, optimum). apps/plot/multistart_plot.py draws it.
#pragma once

#include <string>
#include <vector>

#include "coopt/io/outcome_file.h"
#include "coopt/study/optimum_clusters.h"

namespace coopt::io {

/// The starts by how their command ended: exit 0 solved (and verified), 3 solved but not
/// verified, anything else failed.
struct StartCounts {
  int solved = 0, failed = 0, unverified = 0;
};

StartCounts countStarts(const std::vector<RunOutcome>& starts);

/// Writes the file atomically; `optima` index into `starts`, `best` is the best verified
/// start or -1, `missing` the starts without an outcome. Throws std::runtime_error naming
/// the path that failed.
void writeMultistartFile(const std::string& path, const std::vector<RunOutcome>& starts,
                         const std::vector<study::Optimum>& optima, const StartCounts& counts, int missing,
                         const study::ClusterTolerance& tolerance, int best);

}  // namespace coopt::io
