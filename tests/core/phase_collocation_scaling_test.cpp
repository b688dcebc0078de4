// PhaseCollocation::scaleFactors against the rule, computed here by hand for a small
// problem whose quantities are badly matched to their SI units.
#include <limits>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "coopt/phase_collocation.h"
#include "core/test_plants.h"

namespace coopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDistance = 0.02;

// A 2 cm move of a 10-30 g mass with a 0.2 mN force, in 0.1 to 10 s: q in [-4, 3] cm,
// v unbounded; the guess is 1 s long with v = 0 and the mass at 20 g.
TrajectoryProblem smallMove() {
  TrajectoryProblem p = testing::minimumTime(kDistance, 0.01, 0.03);
  p.state_bounds = Box{Eigen::Vector2d(-0.04, -kInf), Eigen::Vector2d(0.03, kInf)};
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -2e-4), Eigen::VectorXd::Constant(1, 2e-4)};
  p.initial_guess = [](int knots) {
    return linearGuess(knots, 1.0, Eigen::Vector2d::Zero(), Eigen::Vector2d(kDistance, 0.0), 1,
                       Eigen::VectorXd::Constant(1, 0.02));
  };
  return p;
}

struct Scales {
  double objective = 0.0;
  Eigen::VectorXd variables, constraints;
};

Scales scalesOf(const PhaseCollocation& nlp) {
  Scales s;
  s.variables.setZero(nlp.numVariables());
  s.constraints.setZero(nlp.numConstraints());
  EXPECT_TRUE(nlp.scaleFactors(s.objective, s.variables, s.constraints));
  return s;
}

TEST(PhaseCollocationScaling, FollowsTheRuleOfBoundsAndGuess) {
  CollocationOptions options{5};  // 4 equal steps, hermite-simpson: one node per knot
  PhaseCollocation nlp(smallMove(), options);
  const Scales s = scalesOf(nlp);
  // Typical magnitudes: q max(4 cm, 3 cm, 2 cm guess); v nothing known; u its bound; the mass
  // its upper bound (above the 20 g guess); the step max(10 s / 4, 0.1 s / 4, 1 s / 4).
  const double q = 0.04, v = 1.0, u = 2e-4, m = 0.03, h = 10.0 / 4;
  for (int k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(s.variables(3 * k), 1 / q) << "knot " << k;
    EXPECT_DOUBLE_EQ(s.variables(3 * k + 1), 1 / v);
    EXPECT_DOUBLE_EQ(s.variables(3 * k + 2), 1 / u);
  }
  EXPECT_DOUBLE_EQ(s.variables(15), 1 / m);
  EXPECT_DOUBLE_EQ(s.variables(16), 1 / h);
  // Defects (rates): the state's scale times a typical step; boundary rows: the state's.
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(s.constraints(2 * i), h / q) << "interval " << i;
    EXPECT_DOUBLE_EQ(s.constraints(2 * i + 1), h / v);
  }
  for (int r = 8; r < 12; ++r) EXPECT_DOUBLE_EQ(s.constraints(r), r % 2 ? 1 / v : 1 / q) << "row " << r;
  EXPECT_EQ(s.objective, 1.0);
}

TEST(PhaseCollocationScaling, FreeStepsWithoutBoundsTakeTheGuessedStep) {
  CollocationOptions options{5};
  options.time_steps = TimeSteps::kFree;  // steps in [0, 1e20]: no bound, so the guess's 1/4 s
  PhaseCollocation nlp(smallMove(), options);
  const Scales s = scalesOf(nlp);
  EXPECT_TRUE((s.variables.tail(4).array() == 4.0).all()) << s.variables.tail(4).transpose();
  EXPECT_DOUBLE_EQ(s.constraints(0), 0.25 / 0.04);
  EXPECT_DOUBLE_EQ(s.constraints(nlp.numConstraints() - 1), 1.0 / (4 * 0.25));  // the duration
}

// Each defect row, whatever the transcription and formulation, takes the scale of the state
// it is the defect of (named by constraintLabel) times the typical step.
TEST(PhaseCollocationScaling, DefectRowsTakeTheirStatesScale) {
  for (const Transcription t : {Transcription::kHermiteSimpson, Transcription::kLobatto4})
    for (const ParamFormulation f : {ParamFormulation::kShared, ParamFormulation::kAugmented}) {
      CollocationOptions options{5};
      options.transcription = t;
      options.formulation = f;
      PhaseCollocation nlp(smallMove(), options);
      const Scales s = scalesOf(nlp);
      const std::vector<std::string> states = nlp.transcribedPlant().stateNames();
      std::map<std::string, double> state_scale;
      for (int j = 0; j < static_cast<int>(states.size()); ++j) state_scale[states[j]] = s.variables(j);
      const double step_scale = s.variables(nlp.numVariables() - 1);
      int defects = 0;
      const Eigen::VectorXd z = nlp.initialPoint();
      for (int r = 0; r < nlp.numConstraints(); ++r) {
        const std::string label = nlp.constraintLabel(r, z.data());
        if (label.rfind("defect of ", 0) != 0) continue;
        const std::string state = label.substr(10, label.find(',') - 10);
        ASSERT_EQ(state_scale.count(state), 1u) << label;
        EXPECT_DOUBLE_EQ(s.constraints(r), state_scale[state] / step_scale) << label;
        ++defects;
      }
      EXPECT_EQ(defects, (nlp.numNodes() - 1) * static_cast<int>(states.size()));
    }
}

}  // namespace
}  // namespace coopt
