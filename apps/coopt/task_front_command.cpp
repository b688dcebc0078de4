#include "task_front_command.h"

#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

#include "coopt/io/atomic_file.h"
#include "coopt/io/tasks_file.h"
#include "coopt/study/task_front.h"
#include "exit_code.h"
#include "task_files.h"
#include "coopt/io/program_request.h"

namespace coopt {

int runTaskFront(const MultiTaskEntry& entry, const SolveArgs& a, const ParetoSpec& spec) {
  const size_t comma = spec.objectives.find(',');
  const std::string first = spec.objectives.substr(0, comma), second = comma == std::string::npos ? "" : spec.objectives.substr(comma + 1);
  if (second.empty() || first == second || spec.to || !spec.emit_jobs.empty() || spec.resume || !a.init.empty() ||
      a.refine > 0.0) {
    std::cerr << "coopt: pareto of " << entry.name << " takes --objectives A,B with two of its tasks (B's front against "
              << "the others) and --points; --to, --emit-jobs, --resume, --init and --refine are not supported for it yet\n";
    return kBadInput;
  }
  CoDesignProblem problem;
  study::SolveOptions options;
  try {
    io::ProgramSetup setup = io::prepareProgram(entry, a);
    problem = std::move(setup.problem);
    options = std::move(setup.options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  for (const std::string& name : {first, second}) {
    bool known = false;
    for (const Task& t : problem.tasks) known = known || t.name == name;
    if (!known) {
      std::cerr << "coopt: --objectives: " << entry.name << " has no task '" << name << "'\n";
      return kBadInput;
    }
  }
  study::TaskFront front;
  try {
    front = study::taskFront(problem, second, spec.points, options);
  } catch (const std::invalid_argument& e) {  // phases, or fewer than 2 points
    std::cerr << "coopt: pareto of " << entry.name << ": " << e.what() << "\n";
    return kBadInput;
  }
  // An option Ipopt refuses is refused at every point: bad input, found on the first.
  if (!front.points.empty() && front.points.front().report.solver.status == SolverStatus::kInvalidOption) {
    std::cerr << "coopt: " << front.points.front().report.solver.message << "\n";
    return kBadInput;
  }
  std::printf("front of %s against the other tasks (%s first), epsilon-constraint, %zu points\n", second.c_str(),
              first.c_str(), front.points.size());
  std::printf("  %14s %14s %14s  %-8s %5s  %s\n", "epsilon", second.c_str(), "others", "verified", "it", "start");
  int code = kSolved;
  for (size_t i = 0; i < front.points.size(); ++i) {
    const study::TaskFrontPoint& p = front.points[i];
    const study::StartRecord& s = p.report.start;
    std::printf("  %14.8g %14.8g %14.8g  %-8s %5d  %s\n", p.epsilon, p.constrained, p.others, p.good() ? "yes" : "NO",
                p.report.solver.iterations,
                s.fell_back ? "the previous point's failed: guesses" : s.warm ? "the previous point's optimum" : "guesses");
    if (!p.report.solver.converged()) code = kSolverFailed;
    else if (!p.report.verified() && code == kSolved) code = kVerificationFailed;
    char folder[24];  // the widest size_t in %03zu
    std::snprintf(folder, sizeof folder, "%03zu", i);
    for (const study::TaskReport& t : p.report.tasks) {
      const int written = writeTaskFiles(t.report, a.out + "/points/" + folder + "/" + t.name, false);
      if (written != kSolved) code = written;
    }
  }
  try {
    io::makeOutputDirectory(a.out);
    io::writeFileAtomically(a.out + "/pareto.csv", io::taskFrontTable(problem, front));
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kSolverFailed;
  }
  std::printf("table         %s/pareto.csv; each point's tasks in %s/points/NNN/TASK/\n", a.out.c_str(), a.out.c_str());
  return code;
}

}  // namespace coopt
