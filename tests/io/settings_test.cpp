// The settings parser against what users (and the fuzzer, tests/fuzz) type.
#include "problem_settings.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "mass_rail/mass_rail.h"

namespace coopt {
namespace {

std::string refusal(const std::string& config) {
  try {
    TrajectoryProblem p = mass_rail::makeProblem();
    CollocationOptions c = p.defaults;
    IpoptOptions ipopt;
    applySettings(parseConfig(config, "test.json"), p, c, ipopt);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

TEST(ProblemSettings, AppliesAFileInOrder) {
  TrajectoryProblem p = mass_rail::makeProblem();
  CollocationOptions c = p.defaults;
  IpoptOptions ipopt;
  applySettings(parseConfig(R"({"knots": 11, "bounds": {"mass": [0.8, 2]}, "final": {"v": "free"},
                               "ipopt": {"max_iter": 7}, "transcription": "lgl4"})", "test.json"),
                p, c, ipopt);
  EXPECT_EQ(c.knots, 11);
  EXPECT_EQ(c.transcription, Transcription::kLobatto4);
  EXPECT_EQ(p.param_bounds.lower(0), 0.8);
  EXPECT_EQ(p.final.rows(), 1);  // q = d stays, v is free
  ASSERT_EQ(ipopt.raw.size(), 1u);
  EXPECT_EQ(ipopt.raw[0], (Setting{"max_iter", "7"}));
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
}  // namespace coopt
