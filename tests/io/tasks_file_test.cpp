// The multi-task solution.json: a section per phase in time order, each the phase's own
// solution document, beside the shared design and the links.
#include "coopt/io/tasks_file.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bat_perch_robust/bat_perch_robust.h"
#include "coopt/io/program_solution_reader.h"
#include "coopt/io/solution_files.h"
#include "hopper_jump/hopper_jump.h"

namespace coopt {
namespace {

TEST(TasksFile, APhasedSolveIsOneDocumentWithASectionPerPhaseInTimeOrder) {
  const study::ProgramReport r = study::solve(hopper_jump::makeProblem());
  ASSERT_TRUE(r.good());
  const nlohmann::json doc = nlohmann::json::parse(io::phasesDocument(r));
  EXPECT_EQ(doc["kind"], "phases");
  EXPECT_EQ(doc["design"]["motor_mass"].get<double>(), r.params(0));
  EXPECT_EQ(doc["objective"].get<double>(), r.solver.objective);
  ASSERT_EQ(doc["phases"].size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(doc["phases"][k]["name"], r.tasks[k].name);
    nlohmann::json own = nlohmann::json::parse(io::solutionDocument(r.tasks[k].report));
    nlohmann::json section = doc["phases"][k];
    for (const char* added : {"name", "weight", "resolved_at_design"}) section.erase(added);
    EXPECT_EQ(section, own) << "phase " << r.tasks[k].name << " is not its own document";
  }
  ASSERT_EQ(doc["links"].size(), 1u);
  EXPECT_EQ(doc["links"][0]["name"], "lift_off");
  EXPECT_TRUE(doc["links"][0]["passed"].get<bool>());
}

// The document read back is the program's start at its own optimum: every phase's trajectory
// and multipliers and the link's, so a solve from it stays where it is (0 iterations) on the
// same design. Another problem's document is refused by name.
TEST(TasksFile, APhasedSolutionReadBackStartsThePhasesAtTheirOptimum) {
  const CoDesignProblem problem = hopper_jump::makeProblem();
  const study::ProgramReport r = study::solve(problem);
  ASSERT_TRUE(r.good());
  const study::ProgramStart start = io::parseProgramSolution(io::phasesDocument(r), "the saved phases", problem);
  ASSERT_EQ(start.tasks.size(), 2u);
  ASSERT_EQ(start.link_multipliers.size(), 1u);
  EXPECT_EQ(start.link_multipliers[0], r.links[0].multipliers);
  EXPECT_EQ(start.tasks[1].trajectory.x, r.tasks[1].report.trajectory.x);
  const study::ProgramReport again = study::solve(problem, {}, &start);
  ASSERT_TRUE(again.good());
  EXPECT_TRUE(again.start.warm && again.start.with_multipliers);
  EXPECT_LE(again.solver.iterations, 1);
  EXPECT_NEAR(again.params(0), r.params(0), 1e-9);
  EXPECT_NEAR(again.solver.objective, r.solver.objective, 1e-9);
  try {
    io::parseProgramSolution(io::phasesDocument(r), "the saved phases", bat_perch_robust::makeProblem());
    FAIL() << "read hopper_jump's phases as bat_perch_robust's";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is not a solution of 'bat_perch_robust'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coopt
