// sweep_jobs.h: a design sweep as independent jobs, for machines other than this one:
// `coopt sweep ... --emit-jobs FILE` writes one `coopt solve` per point (job_list.h), and
// `coopt merge` gathers their outcome.json files back into the same DIR/sweep.csv and
// DIR/sweep.png a local run writes.
//
// Pitfall: a local sweep warm-starts each point from its neighbour (continuation); an
// emitted point starts from the problem's guess (or the sweep's --init), so on a problem
// with several local optima a point may land on another branch than the local run's.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "job_list.h"
#include "run_outcome.h"
#include "solve_args.h"
#include "study_point.h"
#include "sweep_plan.h"

namespace coopt {

/// One job per point, each writing DIR/points/NNN, labelled study=sweep with its index,
/// value and the sweep's own parameters (so a merge can rebuild the table alone).
std::vector<Job> sweepJobs(const SolveArgs& study, const SweepSpec& spec, const std::vector<StudyPoint>& points);

/// coopt merge's report for study=sweep: the table and the figure from the jobs' outcomes.
/// Returns the exit status (as a local sweep's).
int reportSweep(const std::vector<RunOutcome>& jobs, int missing, const std::string& out, std::ostream& table);

}  // namespace coopt
