// job_hint.h: what `--emit-jobs` prints after writing a job list: how to run it (GNU
// parallel, a Slurm array) and how to gather its folders with coopt merge.
#pragma once

#include <ostream>
#include <string>

namespace coopt {

void printHowToRunJobs(std::ostream& out, const std::string& file, size_t jobs, const std::string& dir);

}  // namespace coopt
