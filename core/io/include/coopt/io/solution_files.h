// coopt/io/solution_files.h: a solve's report as files: DIR/solution.json and
// DIR/trajectory.csv, or DIR/failed.json for a failed one. Each is written to a temporary
// file in DIR and renamed over the old one (coopt/io/atomic_file.h), so an interrupted or
// failed run never leaves a half-written or mixed result.
//
//   coopt::study::SolveReport r = coopt::study::solve(problem, options);
//   if (r.good()) coopt::io::writeSolutionFiles(r, "results");
//   else if (r.hasIterate()) coopt::io::writeFailedSolution(r, "results");  // solution.json stays
#pragma once

#include <string>

#include "coopt/study/solve_report.h"

namespace coopt::io {

/// The text of DIR/solution.json (or failed.json) for `report`, byte for byte: what
/// Python's coopt.Result holds and a warm start reads back (solution_reader.h).
std::string solutionDocument(const study::SolveReport& report);

/// Creates DIR if needed; throws std::runtime_error naming the path that failed.
void writeSolutionFiles(const study::SolveReport& report, const std::string& directory);

/// A failed solve's last point as DIR/failed.json (the same fields, with "failure"), so
/// that DIR/solution.json, if any, stays the last good result. Throws like writeSolutionFiles.
void writeFailedSolution(const study::SolveReport& report, const std::string& directory);

}  // namespace coopt::io
