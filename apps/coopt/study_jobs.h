// study_jobs.h: design sweeps and Pareto fronts as independent jobs, for machines other
// than this one. `--emit-jobs FILE` writes one `coopt solve` per point (job_list.h), each
// labelled with what the study's report needs; `coopt merge` gathers their outcome.json
// files back into the same CSV and figure a local run writes.
//
// Pitfall: a local study warm-starts each point from its neighbour (continuation). An
// emitted sweep point starts from the problem's guess (or the sweep's --init), an emitted
// Pareto point from the unconstrained optimum, solved here first; on a problem with several
// local optima a point may then land on another branch than the local run's.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "coopt/io/job_list.h"
#include "coopt/io/outcome_file.h"
#include "coopt/study/pareto_measure.h"
#include "coopt/study/study_point.h"
#include "coopt/study/sweep_plan.h"
#include "solve_args.h"

namespace coopt {

/// The labels of a sweep's point: study=sweep, its index and value, the sweep's parameters.
io::Labels sweepLabels(const study::SweepSpec& spec, const study::StudyPoint& point);

/// One job per point, each writing DIR/points/NNN, labelled study=sweep with its index,
/// value and the sweep's own parameters (so a merge can rebuild the table alone).
std::vector<io::Job> sweepJobs(const SolveArgs& study, const study::SweepSpec& spec,
                              const std::vector<study::StudyPoint>& points);

/// The labels of Pareto point `index` (epsilon NaN for point 0, the unconstrained optimum).
io::Labels paretoLabels(const study::ParetoMeasure& measure, int index, double epsilon, int points);

/// One job per constrained point (points[1..]), each warm-started from point 0's
/// DIR/points/000/solution.json, labelled study=pareto.
std::vector<io::Job> paretoJobs(const SolveArgs& study, const study::ParetoMeasure& measure,
                               const std::vector<study::StudyPoint>& points);

/// coopt merge's reports for study=sweep and study=pareto: the table and the figure from the
/// jobs' outcomes. Each returns the exit status (as the local study's).
int reportSweep(const std::vector<io::RunOutcome>& jobs, int missing, const std::string& out, std::ostream& table);
int reportPareto(const std::vector<io::RunOutcome>& jobs, int missing, const std::string& out, std::ostream& table);

}  // namespace coopt
