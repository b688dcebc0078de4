#include "tasks.h"

#include <optional>
#include <stdexcept>
#include <utility>

#include "coopt/io/program_request.h"
#include "coopt/io/program_solution_reader.h"
#include "coopt/solver_status.h"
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

// The registry's problem prepared by the request, as the command line prepares it
// (io::prepareProgram).
io::ProgramSetup prepared(const io::SolveRequest& request, const StopToken& stop) {
  const MultiTaskEntry* entry = registry().findTasks(request.problem);
  if (!entry && registry().find(request.problem))
    throw std::invalid_argument(request.problem + " is a problem of one task: coopt.solve solves it");
  if (!entry)
    throw std::invalid_argument("unknown problem of several tasks '" + request.problem +
                                "' (coopt.co_design_problems() lists them)");
  io::SolveRequest with_stop = request;
  with_stop.stop = stop;
  return io::prepareProgram(*entry, with_stop);
}

}  // namespace

std::shared_ptr<NativeTasks> solve(const io::SolveRequest& request, const std::string& combination,
                                        const StopToken& stop) {
  io::ProgramSetup s = prepared(request, stop);
  if (combination == "weighted") s.problem.combination = TaskCombination::kWeightedSum;
  else if (combination == "worst-case") s.problem.combination = TaskCombination::kWorstCase;
  else throw std::invalid_argument("combination '" + combination + "': expected weighted or worst-case");
  validate(s.problem);
  if (!request.init.empty()) s.start = io::readProgramSolution(request.init, s.problem);  // the combination's section
  study::ProgramReport report = io::solvePrepared(s, request);
  if (report.solver.status == SolverStatus::kInvalidOption) throw std::invalid_argument(report.solver.message);
  return std::make_shared<NativeTasks>(std::move(s.problem), std::move(s.options), std::move(report));
}

std::vector<NativeFrontPoint> taskFront(const io::SolveRequest& request, const std::string& task, int points,
                                        bool continuation, const StopToken& stop) {
  auto [problem, options, start] = prepared(request, stop);
  const study::TaskFront front = study::taskFront(problem, task, points, options, continuation);
  std::vector<NativeFrontPoint> out;
  for (const study::TaskFrontPoint& p : front.points) {
    if (p.report.solver.status == SolverStatus::kInvalidOption) throw std::invalid_argument(p.report.solver.message);
    out.push_back({p.epsilon, p.constrained, p.others, std::make_shared<NativeTasks>(problem, options, p.report)});
  }
  return out;
}

}  // namespace coopt::python
