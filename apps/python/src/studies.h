// studies.h: the studies of coopt::study run for Python: each returns its table (the text
// the command line writes as sweep.csv or pareto.csv, or the starts of a multi-start) and
// every point's whole report.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coopt/io/solve_request.h"
#include "coopt/study/multistart.h"
#include "coopt/study/sweep_plan.h"
#include "native_result.h"

namespace coopt::python {

struct StudyOutcome {
  std::string table;  ///< CSV text, as the command line writes it (empty for a multi-start)
  std::vector<std::shared_ptr<NativeResult>> results;  ///< per point or start; null where none ran
  std::vector<std::string> notes;                       ///< what the command line says on stderr
  bool interrupted = false;
  std::string failure;  ///< a Pareto front's unconstrained optimum that failed: no front
};

/// `coopt sweep`. Throws std::invalid_argument for a bad spec before anything is solved.
StudyOutcome runSweep(const io::SolveRequest& request, const study::SweepSpec& spec);

/// `coopt pareto` with F1 the problem's objective and F2 `measure` (a parameter, peak:<input>
/// or a named constraint); `to` the last epsilon (default: study::defaultFrontEnd).
StudyOutcome runPareto(const io::SolveRequest& request, const std::string& measure, int points,
                       std::optional<double> to);

struct MultistartOutcome {
  study::MultistartResult result;
  std::vector<std::shared_ptr<NativeResult>> results;  ///< per start; null where none ran
};

/// `coopt solve --multistart N --seed S`, one start after the other in this process.
MultistartOutcome runMultistart(const io::SolveRequest& request, const study::MultistartOptions& options);

}  // namespace coopt::python
