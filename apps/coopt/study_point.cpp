#include "study_point.h"

#include <cstdio>

namespace coopt {

std::string settingText(const std::string& key, double value) { return key + "=" + exactText(value); }

std::string rangeSettingText(const std::string& key, double lo, double hi) {
  return key + "=" + exactText(lo) + ":" + exactText(hi);
}

std::string pointDirectory(const std::string& study_directory, int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%03d", index);
  return study_directory + "/points/" + buf;
}

SolveArgs pointSolveArgs(const SolveArgs& study, const StudyPoint& point, const std::string& study_directory) {
  SolveArgs a = study;
  a.set.insert(a.set.end(), point.settings.begin(), point.settings.end());
  a.out = pointDirectory(study_directory, point.index);
  a.plot = false;
  if (point.warm_from >= 0) a.init = pointDirectory(study_directory, point.warm_from) + "/solution.json";
  return a;
}

SolveOutcome solvePoint(const ProblemRegistry& registry, const SolveArgs& study, const StudyPoint& point,
                        const Trajectory* warm_start) {
  SolveArgs a = study;
  a.set.insert(a.set.end(), point.settings.begin(), point.settings.end());
  if (warm_start) a.init.clear();  // the neighbour's solution replaces --init; don't read it again
  const PreparedSolve s = prepareSolve(registry, a);
  if (!warm_start && s.warm_start) warm_start = &*s.warm_start;
  return solveProblem(s.problem, s.collocation, s.ipopt, VerificationOptions{}, warm_start);
}

PointResult pointResult(const StudyPoint& point, const SolveOutcome& outcome, int warm_from) {
  const SolutionRecord& r = outcome.record;
  PointResult p;
  p.converged = isSuccess(outcome.solver.status);
  p.index = point.index;
  p.value = point.value;
  p.status = r.status;
  p.verified = p.converged && r.verified;
  p.iterations = r.iterations;
  p.wall_time = r.wall_time;
  p.warm_from = warm_from;
  if (r.trajectory.numKnots() == 0) return p;  // the solver stopped before its first iterate
  p.objective = r.objective;
  p.final_time = r.trajectory.duration();
  p.params.assign(r.trajectory.p.data(), r.trajectory.p.data() + r.trajectory.p.size());
  return p;
}

}  // namespace coopt
