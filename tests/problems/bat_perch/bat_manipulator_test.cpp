// The bat plant as the problem uses it, ManipulatorPlant<BatDynamics>, against
// AutoDiffPlant<BatDynamics>, which differentiates the composed dynamics xdot = f(x, u, p)
// through coopt::solveSpd instead: two independent derivative paths of the same model.
#include <array>
#include <cmath>
#include <random>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "bat_perch/bat_plant.h"
#include "coopt/autodiff_plant.h"
#include "coopt/manipulator_plant.h"

namespace coopt::bat_perch {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Point {
  std::array<double, 12> x;
  std::array<double, 3> u, alpha;
};

// Inside Tables 4.1 and 4.2, with the design masses of section 4.2 in kg.
Point randomPoint(std::mt19937& rng) {
  auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); };
  Point s;
  s.x = {uni(-1.5 * kPi, 0.3), uni(-0.2, 0.2), uni(-50, 0), uni(-1.5, 1.5), uni(-1.5, 1.5),
         uni(-0.04, 0.04),     uni(-10, 10),   uni(-5, 5),  uni(-5, 5),     uni(-20, 20),
         uni(-20, 20),         uni(-1, 1)};
  s.u = {uni(-0.036, 0.036), uni(-0.0002, 0.0002), uni(-0.021, 0.021)};
  s.alpha = {uni(0.010, 0.040), uni(0.0025, 0.010), uni(0.010, 0.030)};
  return s;
}

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

TEST(BatManipulatorPlant, JacobianEqualsTheComposedDynamicsOne) {
  const ManipulatorPlant<BatDynamics> plant;
  const AutoDiffPlant<BatDynamics> reference;
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Point s = randomPoint(rng);
    Eigen::MatrixXd J(12, 18), Jref(12, 18);
    std::array<double, 12> f, fref;
    plant.dynamicsJacobian(s.x.data(), s.u.data(), s.alpha.data(), f.data(), J);
    reference.dynamicsJacobian(s.x.data(), s.u.data(), s.alpha.data(), fref.data(), Jref);
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(f[i], fref[i], 1e-12 * (1.0 + std::abs(fref[i])));
    EXPECT_LT(relativeError(J, Jref), 1e-12) << "trial " << trial;
  }
}

TEST(BatManipulatorPlant, WeightedHessianEqualsTheComposedDynamicsOne) {
  const ManipulatorPlant<BatDynamics> plant;
  const AutoDiffPlant<BatDynamics> reference;
  std::mt19937 rng(4);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    const Point s = randomPoint(rng);
    std::array<double, 12> w;
    for (double& wi : w) wi = normal(rng);
    if (trial == 0) std::fill(w.begin() + 6, w.end(), 0.0);  // only the linear rows weighted
    Eigen::MatrixXd G(18, 18), Gref(18, 18);
    plant.dynamicsHessian(s.x.data(), s.u.data(), s.alpha.data(), w.data(), G);
    reference.dynamicsHessian(s.x.data(), s.u.data(), s.alpha.data(), w.data(), Gref);
    EXPECT_LT(relativeError(G, Gref), 1e-11) << "trial " << trial;
    EXPECT_TRUE(G.isApprox(G.transpose(), 1e-14) || G.isZero(0.0)) << "trial " << trial;
  }
}

// Translation invariance and B = [0; I] are what make the plant cheap: the detection must
// find exactly the arguments appendix A's closed forms contain.
TEST(BatManipulatorPlant, DetectsTheArgumentsAppendixAUses) {
  const ManipulatorPlant<BatDynamics> plant;
  auto indices = [](const auto& active) {
    return std::vector<int>(active.index.begin(), active.index.begin() + active.count);
  };
  // [q | alpha]: q_y, q_fl, q_t, q_m and the three masses; not b_x, b_z.
  EXPECT_EQ(indices(plant.massMatrixArguments()), (std::vector<int>{0, 3, 4, 5, 6, 7, 8}));
  // [q | qd | alpha]: also qd_y, qd_fl, qd_t, qd_m; not the trunk's position or velocity.
  EXPECT_EQ(indices(plant.biasForceArguments()),
            (std::vector<int>{0, 3, 4, 5, 6, 9, 10, 11, 12, 13, 14}));
  // [x | u | alpha]: the inputs only.
  EXPECT_EQ(indices(plant.inputForceArguments()), (std::vector<int>{12, 13, 14}));
}

}  // namespace
}  // namespace coopt::bat_perch
