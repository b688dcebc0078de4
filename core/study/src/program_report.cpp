#include "coopt/study/program_report.h"

#include <algorithm>

namespace coopt::study {

bool ProgramReport::verified() const {
  return !tasks.empty() && std::all_of(tasks.begin(), tasks.end(), [](const TaskReport& t) { return t.report.verified; }) &&
         std::all_of(links.begin(), links.end(), [](const LinkCheck& l) { return l.passed(); }) &&
         std::all_of(chain.begin(), chain.end(), [](const ChainedReplay& c) { return c.passed(); });
}

}  // namespace coopt::study
