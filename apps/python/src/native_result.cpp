#include "native_result.h"

#include <sstream>

#include "coopt/io/outcome_file.h"
#include "coopt/io/solution_files.h"
#include "coopt/io/solve_summary.h"
#include "coopt/study/mesh_refinement.h"

namespace coopt::python {

NativeResult::NativeResult(std::shared_ptr<const study::SolveReport> report, double refinement_tolerance)
    : report_(std::move(report)),
      document_(report_->hasIterate() ? io::solutionDocument(*report_) : ""),
      refinement_tolerance_(refinement_tolerance) {}

int NativeResult::exitCode() const { return study::stoppedShort(*report_, refinement_tolerance_) ? 1 : io::solveExitCode(*report_); }

std::string NativeResult::summary() const {
  std::ostringstream out;
  io::printSummary(out, *report_);
  return out.str();
}

std::string NativeResult::failure() const {
  const study::SolveReport& r = *report_;
  std::ostringstream out;
  switch (exitCode()) {
    case 0:
      return "";
    case 130:
      out << "interrupted at iteration " << r.solver.iterations;
      break;
    case 3:
      out << io::whyNotVerified(r);
      break;
    default:
      if (study::stoppedShort(*report_, refinement_tolerance_))
        out << study::shortfall(r, refinement_tolerance_);
      else if (!r.solver.converged())
        out << "the solver failed (" << statusName(r.solver.status) << "): " << r.solver.message;
      else
        out << "the NLP's derivatives disagree with finite differences";
  }
  if (!r.first_non_finite.empty()) out << "\n  first non-finite value: " << r.first_non_finite;
  if (!r.violations.empty()) out << "\n  largest violations at the solver's last point:";
  for (const Violation& v : r.violations) out << "\n    " << v.amount << "  " << v.what;
  return out.str();
}

void NativeResult::save(const std::string& directory) const {
  const int code = exitCode();
  if (code == 0)
    io::writeSolutionFiles(*report_, directory);
  else if (report_->hasIterate())
    io::writeFailedSolution(*report_, directory);
  io::writeOutcomeFile(study::summarize(*report_), code, {}, directory);
}

}  // namespace coopt::python
