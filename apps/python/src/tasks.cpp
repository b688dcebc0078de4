#include "tasks.h"

#include <optional>
#include <stdexcept>
#include <utility>

#include "coopt/io/settings.h"
#include "coopt/io/task_settings.h"
#include "coopt/ipopt_options.h"
#include "coopt/solver_status.h"
#include "coopt/io/program_solution_reader.h"
#include "coopt/io/solve_request.h"
#include "coopt/study/mesh_refinement.h"
#include "coopt/study/task_front.h"
#include "problems.h"

namespace coopt::python {

NativeTasks::NativeTasks(CoDesignProblem problem, study::SolveOptions options, study::ProgramReport report)
    : problem_(std::move(problem)),
      options_(std::move(options)),
      report_(std::make_shared<const study::ProgramReport>(std::move(report))) {
  // Aliasing pointers: each task's result keeps the whole report alive.
  for (const study::TaskReport& t : report_->tasks)
    results_.push_back(std::make_shared<NativeResult>(std::shared_ptr<const study::SolveReport>(report_, &t.report)));
}

std::vector<std::string> NativeTasks::paramNames() const {
  return problem_.tasks.empty() ? std::vector<std::string>{} : problem_.tasks.front().problem.plant->paramNames();
}

namespace {

// The registry's problem with the request's settings, and the options of its shared solves,
// as the command line builds them: collocation unset (each task's own defaults, the
// settings' edits among them), the settings, then the raw Ipopt options after them.
std::pair<CoDesignProblem, study::SolveOptions> prepared(const io::SolveRequest& request, const StopToken& stop) {
  const MultiTaskEntry* entry = registry().findTasks(request.problem);
  if (!entry && registry().find(request.problem))
    throw std::invalid_argument(request.problem + " is a problem of one task: coopt.solve solves it");
  if (!entry)
    throw std::invalid_argument("unknown problem of several tasks '" + request.problem +
                                "' (coopt.co_design_problems() lists them)");
  CoDesignProblem problem = entry->make();
  validate(problem);
  study::SolveOptions options;
  options.ipopt = request.ipopt;
  if (request.threads < 0) throw std::invalid_argument("threads must be 0 (the hardware's) or more");
  options.threads = request.threads;
  std::vector<io::Setting> settings;
  for (const std::string& text : request.set) settings.push_back(io::parseSetting(text));
  io::applyTaskSettings(settings, problem, options);
  for (const std::string& r : request.raw) options.ipopt.raw.push_back(parseRawOption(r));
  options.stop = stop;
  return {std::move(problem), std::move(options)};
}

}  // namespace

std::shared_ptr<NativeTasks> solve(const io::SolveRequest& request, const std::string& combination,
                                        const StopToken& stop) {
  auto [problem, options] = prepared(request, stop);
  if (combination == "weighted") problem.combination = TaskCombination::kWeightedSum;
  else if (combination == "worst-case") problem.combination = TaskCombination::kWorstCase;
  else throw std::invalid_argument("combination '" + combination + "': expected weighted or worst-case");
  // init= of a saved solution.json (coopt/io/program_solution_reader.h), refine= as --refine.
  if (!request.init_document.empty())
    throw std::invalid_argument("init: " + request.problem + " starts from a saved solution.json of its own (a path)");
  if (request.refine > 0.0 && !request.init.empty())
    throw std::invalid_argument("init with refine: not supported for a problem of several tasks yet");
  std::optional<study::ProgramStart> start;
  if (!request.init.empty()) start = io::readProgramSolution(request.init, problem);
  study::ProgramReport report = request.refine > 0.0 ? study::refineMesh(problem, options, io::refinementOf(request))
                                                     : study::solve(problem, options, start ? &*start : nullptr);
  if (report.solver.status == SolverStatus::kInvalidOption) throw std::invalid_argument(report.solver.message);
  return std::make_shared<NativeTasks>(std::move(problem), std::move(options), std::move(report));
}

std::vector<NativeFrontPoint> taskFront(const io::SolveRequest& request, const std::string& task, int points,
                                        bool continuation, const StopToken& stop) {
  auto [problem, options] = prepared(request, stop);
  const study::TaskFront front = study::taskFront(problem, task, points, options, continuation);
  std::vector<NativeFrontPoint> out;
  for (const study::TaskFrontPoint& p : front.points) {
    if (p.report.solver.status == SolverStatus::kInvalidOption) throw std::invalid_argument(p.report.solver.message);
    out.push_back({p.epsilon, p.constrained, p.others, std::make_shared<NativeTasks>(problem, options, p.report)});
  }
  return out;
}

}  // namespace coopt::python
