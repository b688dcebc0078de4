// The settings parser against what users (and the fuzzer, tests/fuzz) type.
#include "coopt/io/settings.h"

#include <stdexcept>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "mass_rail/mass_rail.h"

namespace coopt::io {
namespace {

using namespace coopt::study;

std::string refusal(const std::string& config) {
  try {
    SolveSetup s{mass_rail::makeProblem(), {}};
    applySettings(parseConfig(config, "test.json"), s);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

TEST(ProblemSettings, AppliesAFileInOrder) {
  SolveSetup s{mass_rail::makeProblem(), {}};
  applySettings(parseConfig(R"({"knots": 11, "bounds": {"mass": [0.8, 2]}, "final": {"v": "free"},
                               "ipopt": {"max_iter": 7}, "transcription": "lgl4"})", "test.json"),
                s);
  const CollocationOptions c = collocationOf(s.problem, s.options);
  EXPECT_EQ(c.knots, 11);
  EXPECT_EQ(c.transcription, Transcription::kLobatto4);
  EXPECT_EQ(s.problem.param_bounds.lower(0), 0.8);
  EXPECT_EQ(s.problem.final.rows(), 1);  // q = d stays, v is free
  ASSERT_EQ(s.options.ipopt.raw.size(), 1u);
  EXPECT_EQ(s.options.ipopt.raw[0], (Setting{"max_iter", "7"}));
}

// Every kind of edit as text and back is the same edit: what an emitted job does is what
// the study would have done.
TEST(ProblemSettings, EveryEditReadsBackFromItsText) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  const std::vector<ProblemEdit> edits = {
      edit::Knots{11}, edit::SetTranscription{Transcription::kLobatto5}, edit::SetFormulation{ParamFormulation::kAugmented},
      edit::SetTimeSteps{TimeSteps::kFree}, edit::SetQuadrature{CostQuadrature::kCollocation}, edit::BoundMidpoints{true}, edit::Duration{0.1, 3.0},
      edit::Step{1e-3, 0.5}, edit::Bounds{"mass", 0.1, 0.30000000000000004}, edit::Bounds{"force", -1.0, 1.0 / 3.0},
      edit::Bounds{"q", -std::numeric_limits<double>::infinity(), 2.0}, edit::FixParameter{"mass", 0.7},
      edit::BoundaryValue{edit::kFinal, "v", 0.25}, edit::BoundaryValue{edit::kInitial, "v", std::nullopt},
      edit::IpoptOption{"mu_strategy", "adaptive"}};
  for (const ProblemEdit& e : edits) {
    const std::string text = settingText(e);
    EXPECT_EQ(settingText(parseEdit(parseSetting(text), p)), text);
  }
  EXPECT_EQ(settingText(edit::FixParameter{"mass", 0.1}), "param.mass=0.10000000000000001");  // reads back exactly
}

TEST(ProblemSettings, NamesTheKeyAndLeavesTheSetupAsItWas) {
  SolveSetup s{mass_rail::makeProblem(), {}};
  try {
    applySettings({{"bounds.mass", "0.8:2"}, {"bounds.mas", "0.1:1"}}, s);
    ADD_FAILURE() << "an unknown key was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--set bounds.mas: unknown key (closest: bounds.mass"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(s.problem.param_bounds.lower(0), 0.5);  // the first, good setting was not applied either
  try {
    applySettings({{"final.v", "free"}, {"final.v", "free"}}, s);
    ADD_FAILURE() << "a condition was freed twice";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--set final.v: has no condition to free"), std::string::npos) << e.what();
  }
}

// Regression (found by tests/fuzz/fuzz_settings): a number beyond double's range made
// nlohmann::json throw out_of_range, which escaped as an uncaught exception.
TEST(ProblemSettings, RefusesNumbersBeyondDoublesRange) {
  EXPECT_NE(refusal(R"({"k": {"ma": 2e410}})").find("test.json: not usable JSON"), std::string::npos);
}

TEST(ProblemSettings, RefusesDeepNestingAndOddValues) {
  EXPECT_NE(refusal(R"({"a": {"b": {"c": {"d": {"e": {"f": 1}}}}}})").find("nests deeper"), std::string::npos);
  EXPECT_NE(refusal(R"({"knots": [1, 2, 3]})").find("knots must be"), std::string::npos);
  EXPECT_NE(refusal(R"([1, 2])").find("must hold a JSON object"), std::string::npos);
  EXPECT_NE(refusal(R"({"final": {"q": "free"}, "initial": {"q": "free"}, "final.q": "free"})").find("no condition to free"),
            std::string::npos);
}

}  // namespace
}  // namespace coopt::io
