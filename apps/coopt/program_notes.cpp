#include "program_notes.h"

#include <cstdio>
#include <string>
#include <vector>

#include "coopt/study/mesh_refinement.h"

namespace coopt {

std::string refinementShortfall(const study::ProgramReport& r, double tolerance) {
  for (const study::TaskReport& t : r.tasks)
    if (study::stoppedShort(t.report, tolerance)) return "task " + t.name + ": " + study::shortfall(t.report, tolerance);
  return "";
}

std::string refinementNote(const study::ProgramReport& r) {
  std::string text;
  for (const study::TaskReport& t : r.tasks) {
    const std::vector<study::RefinementPass>& passes = t.report.refinement;
    if (passes.empty()) continue;
    char line[160];
    std::snprintf(line, sizeof line, "  %-10s refined: %zu solves, intervals %d to %d, largest estimate %.2g\n",
                  t.name.c_str(), passes.size(), passes.front().intervals, passes.back().intervals, passes.back().worst);
    text += line;
  }
  return text;
}

std::string startNote(const study::ProgramReport& report) {
  const study::StartRecord& start = report.start;
  if (!report.tasks.empty() && report.tasks.front().report.refinement.size() > 1)
    return " (the refinement's last solve, from the one before)";
  if (start.fell_back) return " (the saved start failed: solved again from the guesses)";
  if (!start.warm) return "";
  return start.with_multipliers ? " (from the saved solution and its multipliers)" : " (from the saved solution)";
}

}  // namespace coopt
