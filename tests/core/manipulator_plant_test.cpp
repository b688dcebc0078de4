// ManipulatorPlant (core/include/coopt/manipulator_plant.h) against AutoDiffPlant on the same
// dynamics composed into xdot = f(x, u, p): the two differentiate different functions (H, N
// and tau separately, with the adjoint formula for the Hessian, against the whole of f
// through solveSpd), so agreement to rounding checks the adapter's chain rule.
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "coopt/autodiff_plant.h"
#include "coopt/manipulator_plant.h"

namespace coopt {
namespace {

// A two-link arm hanging from a cart on a rail (q = [cart, shoulder, elbow]): the cart's
// position enters nothing, as the bat's trunk position does not. Its elbow is driven
// through a cable whose moment arm depends on the elbow angle, so tau depends on q as well
// as on u; the joints have viscous friction c, so N depends on v linearly as well as
// quadratically. With kDesign the second link's mass is a design parameter; without it
// the plant has no parameters at all.
template <bool kDesign>
struct CartArm {
  static constexpr int kDof = 3, kInputs = 2, kParams = kDesign ? 1 : 0;
  static constexpr int kStates = 2 * kDof;
  double m0 = 2.0, m1 = 1.0, fixed_m2 = 0.7, l1 = 0.8, l2 = 0.6, c = 0.05, g = 9.81;

  std::vector<std::string> stateNames() const {
    return {"x", "q1", "q2", "x_dot", "q1_dot", "q2_dot"};
  }
  std::vector<std::string> inputNames() const { return {"push", "cable"}; }
  std::vector<std::string> paramNames() const {
    return kDesign ? std::vector<std::string>{"m2"} : std::vector<std::string>{};
  }

  template <typename T>
  T link2Mass(const T* p) const {
    if constexpr (kDesign) return p[0];
    return T(fixed_m2);
  }

  // Point masses at the links' ends; angles from hanging down, q2 relative to q1.
  template <typename T>
  void massMatrix(const T* q, const T* p, Eigen::Matrix<T, 3, 3>& H) const {
    using std::cos;
    const T m2 = link2Mass(p);
    const T c1 = cos(q[1]), c12 = cos(q[1] + q[2]), c2 = cos(q[2]);
    H(0, 0) = T(m0 + m1) + m2;
    H(0, 1) = m1 * l1 * c1 + m2 * (l1 * c1 + l2 * c12);
    H(0, 2) = m2 * l2 * c12;
    H(1, 1) = m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * c2);
    H(1, 2) = m2 * (l2 * l2 + l1 * l2 * c2);
    H(2, 2) = m2 * l2 * l2;
    for (int r = 1; r < 3; ++r)
      for (int k = 0; k < r; ++k) H(r, k) = H(k, r);
  }

  template <typename T>
  void biasForces(const T* q, const T* v, const T* p, Eigen::Matrix<T, 3, 1>& N) const {
    using std::cos;
    using std::sin;
    const T m2 = link2Mass(p);
    const T s1 = sin(q[1]), s12 = sin(q[1] + q[2]), s2 = sin(q[2]);
    const T w1 = v[1], w12 = v[1] + v[2];
    N(0) = -(m1 * l1 * s1 + m2 * l1 * s1) * w1 * w1 - m2 * l2 * s12 * w12 * w12;
    N(1) = -m2 * l1 * l2 * s2 * (2.0 * w1 * v[2] + v[2] * v[2]) +
           g * ((m1 + m2) * l1 * s1 + m2 * l2 * s12) + c * v[1];
    N(2) = m2 * l1 * l2 * s2 * w1 * w1 + g * m2 * l2 * s12 + c * v[2];
  }

  template <typename T>
  void inputForces(const T* q, const T*, const T* u, const T*, Eigen::Matrix<T, 3, 1>& tau) const {
    using std::cos;
    tau(0) = u[0];
    tau(1) = T(0.0);
    tau(2) = (0.05 + 0.01 * cos(q[2])) * u[1];
  }

  template <typename T>
  void operator()(const T* x, const T* u, const T* p, T* xdot) const {
    manipulatorDynamics(*this, x, u, p, xdot);
  }
};

template <typename Functor>
void expectAdaptersAgree() {
  const ManipulatorPlant<Functor> plant;
  const AutoDiffPlant<Functor> reference;
  constexpr int n = Functor::kStates, cols = n + Functor::kInputs + Functor::kParams;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 25; ++trial) {
    std::array<double, n> x;
    for (double& xi : x) xi = normal(rng);
    const std::array<double, 2> u = {normal(rng), normal(rng)};
    const std::array<double, 1> p = {0.5 + 0.5 * std::abs(normal(rng))};
    std::array<double, n> w, f, fref;
    for (double& wi : w) wi = normal(rng);
    Eigen::MatrixXd J(n, cols), Jref(n, cols), G(cols, cols), Gref(cols, cols);
    plant.dynamics(x.data(), u.data(), p.data(), f.data());
    reference.dynamics(x.data(), u.data(), p.data(), fref.data());
    for (int i = 0; i < n; ++i) EXPECT_NEAR(f[i], fref[i], 1e-12 * (1 + std::abs(fref[i])));
    plant.dynamicsJacobian(x.data(), u.data(), p.data(), f.data(), J);
    reference.dynamicsJacobian(x.data(), u.data(), p.data(), fref.data(), Jref);
    EXPECT_LT((J - Jref).cwiseAbs().maxCoeff(), 1e-12 * (1 + Jref.cwiseAbs().maxCoeff()));
    plant.dynamicsHessian(x.data(), u.data(), p.data(), w.data(), G);
    reference.dynamicsHessian(x.data(), u.data(), p.data(), w.data(), Gref);
    EXPECT_LT((G - Gref).cwiseAbs().maxCoeff(), 1e-11 * (1 + Gref.cwiseAbs().maxCoeff()))
        << "trial " << trial;
  }
}

TEST(ManipulatorPlant, AgreesWithAutoDiffOfTheComposedDynamics) { expectAdaptersAgree<CartArm<true>>(); }

TEST(ManipulatorPlant, AgreesWithoutDesignParameters) { expectAdaptersAgree<CartArm<false>>(); }

TEST(ManipulatorPlant, DetectsEachFunctionsArguments) {
  const ManipulatorPlant<CartArm<true>> plant;
  auto indices = [](const auto& active) {
    return std::vector<int>(active.index.begin(), active.index.begin() + active.count);
  };
  EXPECT_EQ(indices(plant.massMatrixArguments()), (std::vector<int>{1, 2, 3}));  // [q | p]
  EXPECT_EQ(indices(plant.biasForceArguments()), (std::vector<int>{1, 2, 4, 5, 6}));  // [q v p]
  EXPECT_EQ(indices(plant.inputForceArguments()), (std::vector<int>{2, 6, 7}));  // [x u p]
}

// The active arguments are traced from the code (active_arguments.h): found whatever the
// point, and a branch on an argument makes the function depend on all of them. Here the
// cable's moment arm switches at q2 = 1.5, a value sampling at points in [-1.7, 1.7] could
// miss on either side; the adapters still agree on both sides.
struct SwitchedCableArm : CartArm<true> {
  template <typename T>
  void inputForces(const T* q, const T*, const T* u, const T*, Eigen::Matrix<T, 3, 1>& tau) const {
    tau(0) = u[0];
    tau(1) = T(0.0);
    tau(2) = q[2] > 1.5 ? 0.02 * q[2] * u[1] : 0.05 * u[1];
  }
  template <typename T>
  void operator()(const T* x, const T* u, const T* p, T* xdot) const {
    manipulatorDynamics(*this, x, u, p, xdot);
  }
};

TEST(ManipulatorPlant, ABranchMakesAFunctionDependOnAllItsArguments) {
  const ManipulatorPlant<SwitchedCableArm> plant;
  EXPECT_EQ(plant.inputForceArguments().count, 9);
  EXPECT_EQ(plant.massMatrixArguments().count, 3);  // unchanged: H does not branch
  EXPECT_TRUE(plant.dynamicsPattern().hessian.all());
  expectAdaptersAgree<SwitchedCableArm>();
}

// dynamicsPattern() traces the composed dynamics: for this arm it is exactly the non-zeros
// of the exact derivatives at a random point (the top rows are qd: the identity).
TEST(ManipulatorPlant, PatternIsTheStructureOfTheComposedDynamics) {
  const ManipulatorPlant<CartArm<true>> plant;
  const DerivativePattern pattern = plant.dynamicsPattern();
  const std::array<double, 6> x = {0.3, -0.4, 0.9, 0.2, -0.7, 0.5};
  const std::array<double, 2> u = {0.6, -1.1};
  const std::array<double, 1> p = {0.8};
  const std::array<double, 6> w = {0.3, -0.2, 0.7, 1.1, -0.6, 0.4};
  std::array<double, 6> f;
  Eigen::MatrixXd J(6, 9), G(9, 9);
  plant.dynamicsJacobian(x.data(), u.data(), p.data(), f.data(), J);
  plant.dynamicsHessian(x.data(), u.data(), p.data(), w.data(), G);
  EXPECT_TRUE((pattern.jacobian == (J.array() != 0.0)).all()) << pattern.jacobian << "\n\n" << J;
  EXPECT_TRUE((pattern.hessian == (G.array() != 0.0)).all()) << pattern.hessian << "\n\n" << G;
  EXPECT_FALSE(pattern.jacobian.col(0).any());  // the cart's position enters nothing
}

// An indefinite mass matrix has no dynamics: every value is NaN, so the collocation's
// finiteness check reports it, instead of a number from a failed factorisation.
TEST(ManipulatorPlant, IndefiniteMassMatrixGivesNaN) {
  const ManipulatorPlant<CartArm<true>> plant;
  const std::array<double, 6> x = {0.1, 0.2, 0.3, 0.0, 0.0, 0.0};
  const std::array<double, 2> u = {1.0, 1.0};
  const std::array<double, 1> negative_mass = {-3.0};
  std::array<double, 6> f;
  Eigen::MatrixXd J(6, 9);
  plant.dynamics(x.data(), u.data(), negative_mass.data(), f.data());
  for (int i = 3; i < 6; ++i) EXPECT_TRUE(std::isnan(f[i])) << i;
  plant.dynamicsJacobian(x.data(), u.data(), negative_mass.data(), f.data(), J);
  for (int i = 3; i < 6; ++i) EXPECT_TRUE(std::isnan(f[i])) << i;
  EXPECT_FALSE(J.bottomRows(3).allFinite());
}

}  // namespace
}  // namespace coopt
