#include "phases_command.h"

#include <cstdio>
#include <iostream>
#include <string>

#include "coopt/io/tasks_file.h"
#include "coopt/study/solve.h"
#include "exit_code.h"
#include "plot_runner.h"
#include "task_files.h"
#include "program_notes.h"

namespace coopt {

int runPhases(const io::ProgramSetup& setup, const SolveArgs& args, std::ostream& out) {
  const CoDesignProblem& problem = setup.problem;
  const std::string& directory = args.out;
  const bool plot = args.plot;
  const study::ProgramReport r = io::solvePrepared(setup, args);
  const TrajectoryProblem& first = problem.tasks.front().problem;
  char line[256];
  out << "problem       " << problem.name << " (" << problem.tasks.size() << " phases, "
      << first.plant->numParams() << " design parameters)\n";
  out << "status        " << r.solver.message << ", " << r.solver.iterations << " iterations in " << r.solver.wall_time
      << " s" << startNote(r) << "\n";
  if (r.params.size()) {
    const std::vector<std::string> names = first.plant->paramNames();
    out << "design       ";
    for (Eigen::Index j = 0; j < r.params.size(); ++j) {
      std::snprintf(line, sizeof line, " %s = %.6g %s", names[j].c_str(), r.params(j) * first.param_display_scale,
                    first.param_unit.c_str());
      out << line;
    }
    out << "\n";
  }
  std::snprintf(line, sizeof line, "objective     %.9g (the phases' objectives summed)\n", r.solver.objective);
  out << line;
  int code = kSolved;
  for (const study::TaskReport& t : r.tasks) {
    const study::SolveReport& s = t.report;
    std::snprintf(line, sizeof line, "  %-10s t = %.6g s, %s = %.9g, %s %.3g %s of the re-simulation: %s\n",
                  t.name.c_str(), s.hasIterate() ? s.trajectory.duration() : 0.0, s.problem.objective_name.c_str(),
                  s.solver.objective, s.problem.headline_state.c_str(), s.headline_error, s.problem.headline_unit.c_str(),
                  s.verified ? "verified" : "NOT verified");
    out << line;
    const int written = writeTaskFiles(s, directory + "/" + t.name, plot);
    if (written != kSolved) code = written;
  }
  out << refinementNote(r);
  for (const study::LinkCheck& l : r.links) {
    std::snprintf(line, sizeof line, "  link %-6s residual through the re-simulation %.3g (tolerance %.3g): %s\n",
                  l.name.c_str(), l.residual, l.tolerance, l.passed() ? "PASSED" : "FAILED");
    out << line;
  }
  for (const study::ChainedReplay& c : r.chain) {
    std::snprintf(line, sizeof line,
                  "  chained    %s replayed from the earlier phase's replay through the link: %.3g (tolerance %.3g), start moved %.3g: %s\n",
                  c.phase.c_str(), c.deviation, c.tolerance, c.start_change, c.passed() ? "PASSED" : "FAILED");
    out << line;
  }
  // A refinement that stopped short of its tolerance is a failure, however good its last solve.
  const std::string shortfall = refinementShortfall(r, args.refine);
  if (!shortfall.empty()) {
    std::cerr << "coopt: " << shortfall << "; " << directory << "/solution.json left unchanged\n";
    code = kSolverFailed;
  }
  const bool good = r.good() && shortfall.empty();
  try {  // one file with a section per phase, beside each phase's own folder
    io::writeMultiTaskFile(io::phasesDocument(r), good, directory);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    code = kSolverFailed;
  }
  out << "solutions     " << directory << (good ? "/solution.json" : "/failed.json") << " (a section per phase), and "
      << directory << "/PHASE/\n";
  if (plot && good && code == kSolved && runPlot(directory) != 0) {  // the phases side by side
    std::cerr << "coopt: the figure of the phases in " << directory << " failed\n";
    code = kPlotFailed;
  }
  if (r.solver.status == SolverStatus::kInterrupted) return kInterrupted;
  if (!r.solver.converged()) return kSolverFailed;
  if (!r.verified() && code == kSolved) return kVerificationFailed;
  return code;
}

}  // namespace coopt
