#include "tasks_command.h"

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "coopt/io/program_request.h"
#include "coopt/io/program_solution_reader.h"
#include "coopt/io/solve_request.h"
#include "coopt/io/tasks_file.h"
#include "coopt/study/price_of_sharing.h"
#include "coopt/study/solve.h"
#include "exit_code.h"
#include "phases_command.h"
#include "task_files.h"
#include "program_notes.h"

namespace coopt {
namespace {

std::string shown(const TrajectoryProblem& p, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6f %s", value * p.objective_display_scale, p.objective_display_unit.c_str());
  return text;
}

std::string signedShown(const TrajectoryProblem& p, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%+.6f %s", value * p.objective_display_scale, p.objective_display_unit.c_str());
  return text;
}

std::string design(const TrajectoryProblem& p, const Eigen::VectorXd& params) {
  const std::vector<std::string> names = p.plant->paramNames();
  std::string text;
  for (Eigen::Index j = 0; j < params.size(); ++j) {
    char v[64];
    std::snprintf(v, sizeof v, "%s%s = %.4f %s", j ? ", " : "", names[j].c_str(), params(j) * p.param_display_scale,
                  p.param_unit.c_str());
    text += v;
  }
  return text;
}

}  // namespace

int runTasks(const MultiTaskEntry& entry, const SolveArgs& a, std::ostream& out) {
  io::ProgramSetup setups[2];  // weighted and worst case, each with --init's start of its own section
  try {
    setups[0] = io::prepareProgram(entry, a);
    for (int c = 0; c < 2; ++c) {
      if (c == 1) setups[1] = setups[0];
      setups[c].problem.combination = c == 0 ? TaskCombination::kWeightedSum : TaskCombination::kWorstCase;
      if (!a.init.empty() && (c == 0 || !setups[0].problem.phased()))
        setups[c].start = io::readProgramSolution(a.init, setups[c].problem);
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  CoDesignProblem& problem = setups[0].problem;
  const study::SolveOptions& options = setups[0].options;
  if (problem.phased()) return runPhases(setups[0], a, out);  // one trajectory: no price of sharing
  const TrajectoryProblem& first = problem.tasks.front().problem;
  out << "problem       " << problem.name << " (" << problem.tasks.size() << " tasks sharing "
      << first.plant->numParams() << " design parameters)\n";
  int code = kSolved;
  bool short_of_tolerance = false;  // a refinement stopped at its limit: no solution.json
  study::ProgramReport reports[2];
  for (int c = 0; c < 2; ++c) {
    problem.combination = setups[c].problem.combination;  // the one printed and priced below
    study::ProgramReport& r = reports[c];
    r = io::solvePrepared(setups[c], a);
    out << toString(problem.combination) << (c == 0 ? "      " : "    ") << r.solver.message << ", "
        << r.solver.iterations << " iterations in " << r.solver.wall_time << " s" << startNote(r) << "\n";
    if (r.params.size()) out << "  design      " << design(first, r.params) << "\n";
    for (size_t k = 0; k < r.tasks.size(); ++k) {
      const study::TaskReport& t = r.tasks[k];
      const TrajectoryProblem& own = problem.tasks[k].problem;  // its objective's name and unit
      out << "  " << t.name << std::string(t.name.size() < 12 ? 12 - t.name.size() : 1, ' ')
          << own.objective_name << " = " << shown(own, t.report.solver.objective) << "  verified: "
          << (t.report.verified ? "yes" : "NO")
          << (t.resolved_at_design ? " (re-solved at the shared design)" : "") << "\n";
      const int written = writeTaskFiles(t.report, a.out + "/" + toString(problem.combination) + "/" + t.name, a.plot);
      if (written != kSolved) code = written;
    }
    out << refinementNote(r);
    if (r.solver.status == SolverStatus::kInterrupted) return kInterrupted;
    if (const std::string shortfall = refinementShortfall(r, a.refine); !shortfall.empty()) {
      std::cerr << "coopt: " << toString(problem.combination) << ", " << shortfall << "\n";
      short_of_tolerance = true;
      code = kSolverFailed;
    }
    if (!r.solver.converged()) code = kSolverFailed;
    else if (!r.verified() && code == kSolved) code = kVerificationFailed;
  }
  // The price of sharing: each task alone, at its own best design.
  const study::RefinementOptions refinement = io::refinementOf(a);  // with --refine, each task alone refined too
  const std::vector<study::SharingPrice> prices =
      study::priceOfSharing(problem, reports[0], options, a.refine > 0.0 ? &refinement : nullptr);
  out << "price of sharing (each task's objective at the shared design minus at its own best, "
      << "each task solved alone):\n";
  for (size_t k = 0; k < prices.size(); ++k) {
    const study::SharingPrice& p = prices[k];
    const double worst_case = reports[1].tasks.size() > k ? reports[1].tasks[k].report.solver.objective : 0.0;
    const TrajectoryProblem& own = problem.tasks[k].problem;
    out << "  " << p.task << ": own best " << own.objective_name << " = " << shown(own, p.own) << " at "
        << design(first, p.own_params) << (p.own_good ? "" : " (NOT verified)") << "\n"
        << "      weighted " << shown(own, p.shared) << " (" << signedShown(own, p.price()) << "), worst-case "
        << shown(own, worst_case) << " (" << signedShown(own, worst_case - p.own) << ")\n";
  }
  // One file with a section per task and combination, beside each task's own folder.
  bool all_good = reports[0].good() && reports[1].good() && !short_of_tolerance;
  for (const study::SharingPrice& p : prices) all_good = all_good && p.own_good;
  try {
    io::writeMultiTaskFile(io::tasksDocument({reports[0], reports[1]}, prices), all_good, a.out);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    code = kSolverFailed;
  }
  out << "solutions     " << a.out << (all_good ? "/solution.json" : "/failed.json")
      << " (a section per task), and " << a.out << "/{weighted,worst-case}/TASK/\n";
  return code;
}

}  // namespace coopt
