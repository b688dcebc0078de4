// The multi-task solution.json: a section per phase in time order, each the phase's own
// solution document, beside the shared design and the links.
#include "coopt/io/tasks_file.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

}  // namespace
}  // namespace coopt
