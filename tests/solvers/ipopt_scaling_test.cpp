// IpoptOptions::scaling: the NLP's scale factors reach Ipopt, and what was used is reported.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "coopt/ipopt_solver.h"

namespace coopt {
namespace {

// The projection of (1, 2) onto z0 + z1 = 1 (optimum (0, 1)) in hopeless units: objective
// and constraint both times 1e-10. Unscaled, the starting point (5, -3) already meets
// Ipopt's tolerances (gradient 1e-9, violation 1e-10); with the factors it proposes (1e10
// each) it is the plain projection again.
class BadlyScaledProjection final : public Nlp {
 public:
  explicit BadlyScaledProjection(bool proposes) : proposes_(proposes) {}
  int numVariables() const override { return 2; }
  int numConstraints() const override { return 1; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setConstant(-std::numeric_limits<double>::infinity());
    hi.setConstant(std::numeric_limits<double>::infinity());
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo(0) = hi(0) = kUnit;
  }
  Eigen::VectorXd initialPoint() const override { return Eigen::Vector2d(5.0, -3.0); }
  const std::vector<int>& jacobianRows() const override { return rows_; }
  const std::vector<int>& jacobianCols() const override { return cols_; }
  bool objective(const double* z, double& f) override {
    f = kUnit * ((z[0] - 1) * (z[0] - 1) + (z[1] - 2) * (z[1] - 2));
    return true;
  }
  bool objectiveGradient(const double* z, double* g) override {
    g[0] = 2 * kUnit * (z[0] - 1);
    g[1] = 2 * kUnit * (z[1] - 2);
    return true;
  }
  bool constraints(const double* z, double* g) override {
    g[0] = kUnit * (z[0] + z[1]);
    return true;
  }
  bool jacobianValues(const double*, double* v) override {
    v[0] = v[1] = kUnit;
    return true;
  }
  bool scaleFactors(double& objective, Eigen::Ref<Eigen::VectorXd> variables,
                    Eigen::Ref<Eigen::VectorXd> constraints) const override {
    if (!proposes_) return false;
    objective = 1 / kUnit;
    variables.setOnes();
    constraints.setConstant(1 / kUnit);
    return true;
  }

 private:
  static constexpr double kUnit = 1e-10;
  bool proposes_;
  std::vector<int> rows_ = {0, 0}, cols_ = {0, 1};
};

bool atOptimum(const SolverResult& r) {
  return r.z.size() == 2 && std::abs(r.z(0)) < 1e-6 && std::abs(r.z(1) - 1.0) < 1e-6;
}

TEST(IpoptScaling, AutoAppliesTheNlpsFactors) {
  BadlyScaledProjection nlp(true);
  const SolverResult scaled = IpoptSolver().solve(nlp);  // "auto" is the default
  ASSERT_TRUE(isSuccess(scaled.status)) << scaled.message;
  EXPECT_EQ(scaled.scaling, "auto");
  EXPECT_TRUE(atOptimum(scaled)) << scaled.z.transpose();
  // Without them Ipopt stops where it starts, the tolerances met in these units.
  for (const char* method : {"off", "gradient-based"}) {
    IpoptOptions o;
    o.scaling = method;
    const SolverResult r = IpoptSolver(o).solve(nlp);
    EXPECT_EQ(r.scaling, method);
    EXPECT_FALSE(atOptimum(r)) << method << ": " << r.z.transpose();
    EXPECT_LT(r.iterations, scaled.iterations) << method;
  }
}

TEST(IpoptScaling, AutoFallsBackToGradientBasedWithoutFactors) {
  BadlyScaledProjection nlp(false);
  EXPECT_EQ(IpoptSolver().solve(nlp).scaling, "gradient-based");
}

TEST(IpoptScaling, AnExplicitIpoptMethodWinsAndIsReported) {
  BadlyScaledProjection nlp(true);
  IpoptOptions o;
  o.raw = {{"nlp_scaling_method", "none"}};  // applied after the fields, like any raw option
  const SolverResult none = IpoptSolver(o).solve(nlp);
  EXPECT_EQ(none.scaling, "off");
  EXPECT_FALSE(atOptimum(none));
  o.scaling = "off";
  o.raw = {{"nlp_scaling_method", "user-scaling"}};  // the NLP's factors after all
  const SolverResult user = IpoptSolver(o).solve(nlp);
  EXPECT_EQ(user.scaling, "auto");
  EXPECT_TRUE(atOptimum(user)) << user.z.transpose();
  o.raw = {{"nlp_scaling_method", "gradient-based"}};  // (not equilibration-based: it needs HSL)
  EXPECT_EQ(IpoptSolver(o).solve(nlp).scaling, "gradient-based");
  // user-scaling with nothing to apply is refused, by name.
  BadlyScaledProjection none_proposed(false);
  o.raw = {{"nlp_scaling_method", "user-scaling"}};
  const SolverResult refused = IpoptSolver(o).solve(none_proposed);
  EXPECT_EQ(refused.status, SolverStatus::kInvalidOption);
  EXPECT_NE(refused.message.find("proposes scale factors"), std::string::npos) << refused.message;
}

TEST(IpoptScaling, RejectsAnUnknownMethodByName) {
  IpoptOptions o;
  o.scaling = "user";
  try {
    IpoptSolver solver(o);
    FAIL() << "accepted scaling 'user'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scaling 'user' is not one of: auto, gradient-based, off"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace coopt
