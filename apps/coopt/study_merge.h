// study_merge.h: `coopt merge DIRS... --out DIR`: the outcome.json of jobs run anywhere
// (GNU parallel, a Slurm array, or here), gathered and reported as the study that made them
// would have reported them, by the study named in each job's labels.study.
#pragma once

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "coopt/io/outcome_file.h"

namespace coopt {

/// A study's report from its jobs' outcomes (one problem); missing counts the job folders
/// without an outcome.json. Returns the exit status.
using StudyReport =
    std::function<int(const std::vector<io::RunOutcome>& jobs, int missing, const std::string& out, std::ostream& table)>;

/// The studies `coopt merge` knows, by the labels.study their jobs carry ("multistart").
/// A new study (sweep, pareto) is one more entry.
const std::map<std::string, StudyReport>& knownStudies();

/// Reads the outcomes of each folder (collectOutcomes: its starts/*, else its own), groups them by
/// labels.study and runs each study's report into out. Bad input (a folder without any
/// outcome.json, an unknown or missing study, mixed problems) is said on stderr and returns
/// 2 before anything is written; otherwise the worst of the reports' statuses.
int mergeStudies(const std::vector<std::string>& directories, const std::string& out, std::ostream& table);

}  // namespace coopt
