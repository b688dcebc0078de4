// coopt/study/task_front.h: the Pareto front of one task against the others, for tasks that
// share a design (coopt/co_design_problem.h), by the epsilon-constraint method:
//
//   coopt::study::TaskFront f = coopt::study::taskFront(sprint_cruise, "cruise", 5);
//   for (const auto& p : f.points) std::cout << p.others << " " << p.constrained << "\n";
//
// Task B (the constrained one) gets weight 0 and the bound J_B <= eps; the others keep their
// weights and are minimised: others = sum_{k != B} w_k J_k. The first point leaves J_B free
// (the others' best design), the last is B's own best design (B solved alone, the others at
// that design); between them eps runs evenly from the first's J_B to the last's. The first
// point between them starts from the first end's optimum (its point: that program has no
// eps row, so no multipliers), each later one from the point before it (a ProgramStart: its
// optimum and multipliers, the same program with another eps), falling back to the guesses
// when that fails; with continuation = false every point starts from the guesses. At the two ends J_B is B re-solved at the design (with weight 0 B's trajectory in
// the shared solve is only feasible, not best).
//
// Pitfall: the epsilon-constraint finds non-convex parts of a front that a weight sweep
// misses, but each point is a local optimum: a point whose others exceed a later point's
// (with a smaller eps) shows the solver found a worse local optimum there.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "coopt/co_design_problem.h"
#include "coopt/study/solve.h"

namespace coopt::study {

struct TaskFrontPoint {
  double epsilon = std::numeric_limits<double>::infinity();  ///< J_B's bound (infinite: none)
  ProgramReport report;  ///< the shared solve (at the last point: with the design fixed at B's own)
  double constrained = std::numeric_limits<double>::quiet_NaN();  ///< J_B
  double others = std::numeric_limits<double>::quiet_NaN();       ///< sum_{k != B} w_k J_k
  bool good() const { return report.good(); }
};

struct TaskFront {
  std::string task;  ///< B
  std::vector<TaskFrontPoint> points;
};

/// `points` >= 2 points of B's front against the others (see the file comment). Throws
/// std::invalid_argument for an unknown task, fewer than 2 points, a single task or phases.
TaskFront taskFront(const CoDesignProblem& problem, const std::string& task, int points,
                    const SolveOptions& options = {}, bool continuation = true);

}  // namespace coopt::study
