// native_result.h: one solve's report as Python holds it: the report itself (for files and
// figures) and its solution.json text, from which the Python class coopt.Result reads every
// number, so that a result in memory and one read back by coopt.load agree to the bit.
#pragma once

#include <memory>
#include <string>

#include "coopt/study/solve_report.h"

namespace coopt::python {

class NativeResult {
 public:
  /// `refinement_tolerance` > 0: the report ends a mesh refinement to that tolerance, and
  /// is a failure unless every interval meets it (as `coopt solve --refine`).
  explicit NativeResult(std::shared_ptr<const study::SolveReport> report, double refinement_tolerance = 0.0);

  const study::SolveReport& report() const { return *report_; }
  /// io::solutionDocument of the report: solution.json's text (failed.json's for a failure).
  const std::string& document() const { return document_; }
  /// What `coopt solve` would exit with (io::solveExitCode).
  int exitCode() const;
  /// The lines `coopt solve` prints (io::printSummary).
  std::string summary() const;
  /// Why the result is not good, in one paragraph with the largest violations; empty if good.
  std::string failure() const;
  /// As `coopt solve --out DIR` does: solution.json and trajectory.csv if good, else
  /// failed.json (solution.json kept), and outcome.json either way. Throws
  /// std::runtime_error naming a path that cannot be written.
  void save(const std::string& directory) const;

 private:
  std::shared_ptr<const study::SolveReport> report_;
  std::string document_;
  double refinement_tolerance_;
};

}  // namespace coopt::python
