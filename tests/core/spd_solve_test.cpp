#include "coopt/spd_solve.h"

#include <gtest/gtest.h>

namespace coopt {
namespace {

// H(z) and r(z) of three variables, H symmetric positive definite near z0: solveSpd's
// implicit derivatives against those of differentiating Eigen's LLT step by step.
template <typename T>
void system(const T* z, Eigen::Matrix<T, 3, 3>& H, Eigen::Matrix<T, 3, 1>& r) {
  H(0, 0) = 4.0 + z[0] * z[0];
  H(1, 1) = 3.0 + sin(z[1]);
  H(2, 2) = 5.0 + z[0] * z[2];
  H(0, 1) = H(1, 0) = 0.5 * cos(z[2]);
  H(0, 2) = H(2, 0) = 0.2 * z[1];
  H(1, 2) = H(2, 1) = -0.3 * z[0] * z[1];
  r(0) = z[0] * z[1];
  r(1) = exp(0.1 * z[2]);
  r(2) = z[2] - z[0];
}

template <typename T>
Eigen::Matrix<T, 3, 1> solved(bool implicit) {
  const double z0[3] = {0.7, -0.4, 1.3};
  T z[3] = {T(z0[0], 0), T(z0[1], 1), T(z0[2], 2)};
  Eigen::Matrix<T, 3, 3> H;
  Eigen::Matrix<T, 3, 1> r;
  system(z, H, r);
  if (implicit) return solveSpd(H, r);
  return H.llt().solve(r);
}

TEST(SolveSpd, JetDerivativesMatchTheDifferentiatedFactorisation) {
  using J = ceres::Jet<double, 3>;
  const Eigen::Matrix<J, 3, 1> a = solved<J>(true), b = solved<J>(false);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a(i).a, b(i).a, 1e-14);
    EXPECT_LT((a(i).v - b(i).v).cwiseAbs().maxCoeff(), 1e-13) << i;
  }
}

TEST(SolveSpd, HessianJetSecondDerivativesMatchTheDifferentiatedFactorisation) {
  using HJ = HessianJet<3>;
  const Eigen::Matrix<HJ, 3, 1> a = solved<HJ>(true), b = solved<HJ>(false);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a(i).a, b(i).a, 1e-14);
    EXPECT_LT((a(i).v - b(i).v).cwiseAbs().maxCoeff(), 1e-13) << i;
    EXPECT_LT((a(i).hessian() - b(i).hessian()).cwiseAbs().maxCoeff(), 1e-12) << i;
    EXPECT_GT(a(i).hessian().cwiseAbs().maxCoeff(), 1e-3) << i;  // the check is not vacuous
  }
}

TEST(SolveSpd, DoublesAreEigensCholesky) {
  Eigen::Matrix3d H;
  H << 4, 1, 0, 1, 3, 0.5, 0, 0.5, 2;
  const Eigen::Vector3d r(1, -2, 0.5);
  EXPECT_LT((H * solveSpd(H, r) - r).cwiseAbs().maxCoeff(), 1e-14);
}

}  // namespace
}  // namespace coopt
