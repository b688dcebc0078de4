#include "job_hint.h"

#include <filesystem>

#include "coopt/io/job_list.h"

namespace coopt {

using io::currentProgram;
using io::shellQuote;

void printHowToRunJobs(std::ostream& out, const std::string& file, size_t jobs, const std::string& dir) {
  const std::string list = shellQuote(std::filesystem::absolute(file).string());
  out << "wrote         " << file << ": " << jobs << " jobs, one shell command a line. Run them with GNU parallel,\n"
      << "                parallel -j 8 < " << list << "\n"
      << "              or as a Slurm job array,\n"
      << "                sbatch --array=1-" << jobs << " --wrap 'sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << list
      << " | bash'\n"
      << "              then gather them:\n"
      << "                " << shellQuote(currentProgram()) << " merge " << shellQuote(dir) << " --out " << shellQuote(dir) << "\n";
}

}  // namespace coopt
