#include "sweep_jobs.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "continuation.h"
#include "exit_code.h"
#include "plot_runner.h"
#include "study_table.h"

namespace coopt {
namespace {

const std::string& label(const RunOutcome& o, const std::string& key) {
  const auto it = o.labels.find(key);
  if (it == o.labels.end()) throw std::invalid_argument(o.dir + "/outcome.json: a sweep job without labels." + key);
  return it->second;
}

double number(const RunOutcome& o, const std::string& key) {
  try {
    return std::stod(label(o, key));
  } catch (const std::logic_error&) {
    throw std::invalid_argument(o.dir + "/outcome.json: labels." + key + " '" + label(o, key) + "' is not a number");
  }
}

SweepSpec specOf(const RunOutcome& o) {
  SweepSpec spec;
  spec.param = label(o, "param");
  spec.mode = parseSweepMode(label(o, "mode"));
  spec.from = number(o, "from");
  spec.to = number(o, "to");
  spec.steps = static_cast<int>(number(o, "steps"));
  return spec;
}

PointResult resultOf(const RunOutcome& o, const SweepSpec& spec) {
  PointResult r;
  r.index = static_cast<int>(number(o, "index"));
  r.value = number(o, "value");
  r.status = o.status;
  r.converged = o.converged();
  r.verified = o.verified;
  r.objective = o.objective;
  r.final_time = o.final_time;
  r.params.assign(o.params.data(), o.params.data() + o.params.size());
  r.iterations = o.iterations;
  r.wall_time = o.wall_time;
  r.warm_from = -1;  // every emitted point starts from the guess
  if (r.converged) r.sensitivity = sweptSensitivity(spec, o.sensitivities);
  return r;
}

}  // namespace

std::vector<Job> sweepJobs(const SolveArgs& study, const SweepSpec& spec, const std::vector<StudyPoint>& points) {
  std::vector<Job> jobs;
  for (StudyPoint point : points) {
    point.warm_from = -1;  // independent: a job cannot wait for its neighbour
    const SolveArgs a = pointSolveArgs(study, point, study.out);
    Job job{{"solve"}, a.out};
    for (const std::string& arg : solveArguments(a)) job.args.push_back(arg);
    for (const std::string& l :
         std::vector<std::string>{"study=sweep", "index=" + std::to_string(point.index), settingText("value", point.value),
          "param=" + spec.param, "mode=" + toString(spec.mode), settingText("from", spec.from),
          settingText("to", spec.to), "steps=" + std::to_string(spec.steps)}) {
      job.args.push_back("--label");
      job.args.push_back(l);
    }
    job.args.push_back("--out");
    job.args.push_back(a.out);
    jobs.push_back(std::move(job));
  }
  return jobs;
}

int reportSweep(const std::vector<RunOutcome>& jobs, int missing, const std::string& out, std::ostream& table) {
  std::vector<PointResult> results;
  SweepSpec spec;
  StudyColumns columns;
  try {
    spec = specOf(jobs.front());
    for (const RunOutcome& o : jobs) results.push_back(resultOf(o, spec));
    const RunOutcome& first = jobs.front();
    columns = {first.objective_name, first.objective_display_unit, first.objective_display_scale,
               first.param_names,    first.param_unit,             first.param_display_scale};
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  std::sort(results.begin(), results.end(), [](const PointResult& a, const PointResult& b) { return a.index < b.index; });
  table << "sweep         " << spec.param << " (" << toString(spec.mode) << "), " << results.size() << " of "
        << spec.steps << " points gathered" << (missing ? ", " + std::to_string(missing) + " without an outcome" : "")
        << "\n";
  for (const PointResult& r : results) table << pointLine(r, spec.param + " = " + settingText("", r.value).substr(1)) << "\n";
  try {
    std::filesystem::create_directories(out);
    writeSweepTable(out + "/sweep.csv", columns, spec, results);
  } catch (const std::exception& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  table << "wrote         " << out << "/sweep.csv\n";
  int status = studyExitCode(results);
  if (static_cast<int>(results.size()) < spec.steps && status == kSolved) status = kSolverFailed;
  if (runStudyPlot("sweep", out) != 0) {
    std::cerr << "coopt: " << out << "/sweep.csv is written, but its figure could not be made\n";
    return status == kSolved ? kPlotFailed : status;
  }
  return status;
}

}  // namespace coopt
