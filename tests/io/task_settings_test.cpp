// --set on a problem of several tasks: task.NAME.KEY edits task NAME as KEY edits a single
// problem, KEY edits every task, and the shared design's and Ipopt's keys take no prefix.
#include "coopt/io/task_settings.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "bat_perch_budget/bat_perch_budget.h"
#include "bat_perch_robust/bat_perch_robust.h"
#include "coopt/design_collocation.h"

namespace coopt::io {
namespace {

std::vector<Setting> settings(const std::vector<std::string>& texts) {
  std::vector<Setting> out;
  for (const std::string& t : texts) out.push_back(parseSetting(t));
  return out;
}

// The message of the refusal, or "" if the settings were taken.
std::string refusal(const std::vector<std::string>& texts) {
  CoDesignProblem p = bat_perch_robust::makeProblem();
  study::SolveOptions options;
  try {
    applyTaskSettings(settings(texts), p, options);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

TEST(TaskSettings, APrefixedKeyEditsItsTaskAlone) {
  CoDesignProblem p = bat_perch_robust::makeProblem();
  const CoDesignProblem before = p;
  study::SolveOptions options;
  applyTaskSettings(settings({"task.steep.initial.q_y=-1.2", "task.backspin.knots=101"}), p, options);
  EXPECT_EQ(p.tasks[1].problem.initial.b(0), -1.2);  // the rows are q_y and qd_y
  EXPECT_EQ(p.tasks[0].problem.initial.b, before.tasks[0].problem.initial.b);
  EXPECT_EQ(p.tasks[2].problem.initial.b, before.tasks[2].problem.initial.b);
  EXPECT_EQ(p.tasks[2].problem.defaults.knots, 101);
  EXPECT_EQ(p.tasks[0].problem.defaults.knots, before.tasks[0].problem.defaults.knots);
  EXPECT_TRUE(p.tasks[2].problem.defaults.bound_midpoints);  // the task's other defaults kept
  EXPECT_FALSE(options.collocation);  // each task's own, which the shared NLP reads
  EXPECT_EQ(tasksDefaults(p)[2].knots, 101);
}

TEST(TaskSettings, AKeyWithoutPrefixEditsEveryTaskAndIpoptTheSharedSolve) {
  CoDesignProblem p = bat_perch_robust::makeProblem();
  study::SolveOptions options;
  applyTaskSettings(settings({"knots=41", "bounds.alpha_m=0.01:0.02", "param.alpha_t=0.005", "final.b_x=0.01",
                              "ipopt.max_iter=7", "task.thesis.knots=51"}),
                    p, options);
  for (const Task& t : p.tasks) {
    EXPECT_EQ(t.problem.defaults.knots, t.name == "thesis" ? 51 : 41) << t.name;  // in order: the last wins
    EXPECT_EQ(t.problem.param_bounds.upper(2), 0.02) << t.name;
    EXPECT_EQ(t.problem.param_bounds.lower(1), 0.005) << t.name;
    EXPECT_EQ(t.problem.param_bounds.upper(1), 0.005) << t.name;
    EXPECT_EQ(t.problem.final.b(1), 0.01) << t.name;  // the rows are q_y, b_x, ...
  }
  ASSERT_EQ(options.ipopt.raw.size(), 1u);
  EXPECT_EQ(options.ipopt.raw[0], (Setting{"max_iter", "7"}));
  EXPECT_NO_THROW(validate(p));
}

TEST(TaskSettings, ParsesToTypedEditsForTheirTasks) {
  const CoDesignProblem p = bat_perch_robust::makeProblem();
  const std::vector<TaskEdit> edits = parseTaskEdits(settings({"task.steep.final.q_y=free", "duration=0.1:1", "ipopt.tol=1e-9"}), p);
  ASSERT_EQ(edits.size(), 3u);
  EXPECT_EQ(edits[0].tasks, std::vector<size_t>{1});
  const auto* b = std::get_if<study::edit::BoundaryValue>(&edits[0].edit);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->state, "q_y");
  EXPECT_FALSE(b->value);
  EXPECT_EQ(edits[1].tasks, (std::vector<size_t>{0, 1, 2}));
  EXPECT_TRUE(std::holds_alternative<study::edit::Duration>(edits[1].edit));
  EXPECT_TRUE(edits[2].tasks.empty());  // the shared solve's
}

TEST(TaskSettings, RefusesWithTheKeyAndLeavesTheProblemAsItWas) {
  std::string m = refusal({"task.stee.knots=5"});
  EXPECT_NE(m.find("--set task.stee.knots: bat_perch_robust has no task 'stee' (closest: steep"), std::string::npos) << m;
  m = refusal({"task.steep.bounds.alpha_m=0.01:0.02"});
  EXPECT_NE(m.find("--set task.steep.bounds.alpha_m: alpha_m is a design parameter"), std::string::npos) << m;
  EXPECT_NE(m.find("set bounds.alpha_m without the task prefix"), std::string::npos) << m;
  m = refusal({"task.steep.param.alpha_m=0.02"});
  EXPECT_NE(m.find("set param.alpha_m without the task prefix"), std::string::npos) << m;
  m = refusal({"task.thesis.ipopt.max_iter=3"});
  EXPECT_NE(m.find("one Ipopt solve solves the tasks together"), std::string::npos) << m;
  m = refusal({"task.steep.initial.q_z=1"});
  EXPECT_NE(m.find("--set task.steep.initial.q_z: unknown key (closest: initial.q_y"), std::string::npos) << m;
  EXPECT_NE(m.find("coopt describe bat_perch_robust lists"), std::string::npos) << m;
  m = refusal({"task.steep=1"});
  EXPECT_NE(m.find("expected task.NAME.KEY"), std::string::npos) << m;
  m = refusal({"task.steep.knots=1"});
  EXPECT_NE(m.find("--set task.steep.knots: '1' is not a knot count"), std::string::npos) << m;
  m = refusal({"task.steep.initial.q_y=1"});  // above q_y's upper bound
  EXPECT_NE(m.find("task steep: initial.q_y = 1 lies outside the bounds of q_y"), std::string::npos) << m;

  CoDesignProblem p = bat_perch_robust::makeProblem();
  study::SolveOptions options;
  EXPECT_THROW(applyTaskSettings(settings({"knots=41", "ipopt.max_iter=7", "task.nosuch.knots=5"}), p, options),
               std::invalid_argument);
  EXPECT_EQ(p.tasks[0].problem.defaults.knots, bat_perch_robust::makeProblem().tasks[0].problem.defaults.knots);
  EXPECT_TRUE(options.ipopt.raw.empty());
}

// A design constraint lives on the first task only (coopt::validate): its key without the
// prefix edits that task, with a prefix it is refused like the other design keys.
TEST(TaskSettings, ADesignConstraintIsTheFirstTasksAndTakesNoPrefix) {
  CoDesignProblem p;
  p.name = "budgets";
  p.tasks = {{"near", bat_perch_budget::makeProblem(), 1.0}, {"far", bat_perch_budget::makeProblem(), 1.0}};
  p.tasks[1].problem.design_constraints.clear();
  validate(p);
  study::SolveOptions options;
  applyTaskSettings(settings({"constraint.total_mass=0:0.05"}), p, options);
  EXPECT_EQ(p.tasks[0].problem.design_constraints[0].upper(0), 0.05);
  try {
    applyTaskSettings(settings({"task.near.constraint.total_mass=0:0.04"}), p, options);
    ADD_FAILURE() << "a design constraint was edited with a task prefix";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("total_mass constrains the design, which the tasks share"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(sharedOnlyKeys(p).back(), "ipopt.<option>");
  EXPECT_EQ(sharedOnlyKeys(p)[6], "constraint.total_mass");
}

}  // namespace
}  // namespace coopt::io
