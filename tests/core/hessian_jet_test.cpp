// HessianJet against closed-form first and second derivatives, through Eigen's LLT, against
// finite differences for the functions it shares with ceres::Jet, and against ceres::Jet.
#include "coopt/hessian_jet.h"

#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "coopt/augmented_problem.h"
#include "coopt/cost.h"
#include "core/test_plants.h"

namespace coopt {
namespace {

using J = HessianJet<2>;
using Vec = Eigen::Vector2d;
using Mat = Eigen::Matrix2d;

// A jet from its closed form, built without any HessianJet arithmetic.
J make(double a, const Vec& v, const Mat& h) {
  J j;
  j.a = a;
  j.v = v;
  j.h = h;
  return j;
}

void expectJet(const J& j, double a, const Vec& v, const Mat& h, const char* what) {
  const double tol = 1e-12 * (1.0 + std::abs(a) + v.cwiseAbs().maxCoeff() + h.cwiseAbs().maxCoeff());
  EXPECT_NEAR(j.a, a, tol) << what;
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(j.v(i), v(i), tol) << what << ", d/dz_" << i;
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(j.hessian()(i, k), h(i, k), tol) << what << ", h(" << i << "," << k << ")";
}

Mat sym(double xx, double xy, double yy) { return (Mat() << xx, xy, xy, yy).finished(); }

// Two points (x, y); F = x^2 y and G = 1 + x^2 in closed form.
class HessianJetAt : public ::testing::TestWithParam<Vec> {
 protected:
  double x = GetParam()(0), y = GetParam()(1);
  J X{x, 0}, Y{y, 1};
  J F = make(x * x * y, Vec(2 * x * y, x * x), sym(2 * y, 2 * x, 0));
  J G = make(1 + x * x, Vec(2 * x, 0), sym(2, 0, 0));
};

TEST_P(HessianJetAt, ConstructorsSeedValueAndDirection) {
  expectJet(J(), 0, Vec::Zero(), Mat::Zero(), "default");
  expectJet(J(3.5), 3.5, Vec::Zero(), Mat::Zero(), "constant");
  expectJet(X, x, Vec(1, 0), Mat::Zero(), "variable 0");
  expectJet(Y, y, Vec(0, 1), Mat::Zero(), "variable 1");
  expectJet(X * X * Y, x * x * y, F.v, F.hessian(), "x * x * y");
}

TEST_P(HessianJetAt, ArithmeticMatchesClosedForms) {
  expectJet(+F, F.a, F.v, F.hessian(), "+F");
  expectJet(-F, -F.a, -F.v, -F.hessian(), "-F");
  expectJet(F + G, F.a + G.a, F.v + G.v, F.hessian() + G.hessian(), "F + G");
  expectJet(F - G, F.a - G.a, F.v - G.v, F.hessian() - G.hessian(), "F - G");
  // F G = x^2 y + x^4 y.
  expectJet(F * G, x * x * y + std::pow(x, 4) * y,
            Vec(2 * x * y + 4 * std::pow(x, 3) * y, x * x + std::pow(x, 4)),
            sym(2 * y + 12 * x * x * y, 2 * x + 4 * std::pow(x, 3), 0), "F * G");
  // F / G = y (1 - s), s = 1 / (1 + x^2).
  const double s = 1 / (1 + x * x);
  expectJet(F / G, y * (1 - s), Vec(2 * x * y * s * s, 1 - s),
            sym(y * (2 * s * s - 8 * x * x * s * s * s), 2 * x * s * s, 0), "F / G");
  expectJet(F + 2.0, F.a + 2, F.v, F.hessian(), "F + 2");
  expectJet(2.0 + F, F.a + 2, F.v, F.hessian(), "2 + F");
  expectJet(F - 2.0, F.a - 2, F.v, F.hessian(), "F - 2");
  expectJet(2.0 - F, 2 - F.a, -F.v, -F.hessian(), "2 - F");
  expectJet(F * 3.0, 3 * F.a, 3 * F.v, 3 * F.hessian(), "F * 3");
  expectJet(3.0 * F, 3 * F.a, 3 * F.v, 3 * F.hessian(), "3 * F");
  expectJet(F / 4.0, F.a / 4, F.v / 4, F.hessian() / 4, "F / 4");
  expectJet(4.0 / G, 4 * s, Vec(-8 * x * s * s, 0), sym(-8 * s * s + 32 * x * x * s * s * s, 0, 0), "4 / G");
}

TEST_P(HessianJetAt, CompoundAssignmentsEqualTheirOperatorsAndMayAlias) {
  const auto same = [](const J& a, const J& b, const char* what) { expectJet(a, b.a, b.v, b.hessian(), what); };
  J r = F;
  same(r += G, F + G, "+=");
  same((r = F) -= G, F - G, "-=");
  same((r = F) *= G, F * G, "*=");
  same((r = F) /= G, F / G, "/=");
  same((r = F) += 2.0, F + 2.0, "+= 2");
  same((r = F) -= 2.0, F - 2.0, "-= 2");
  same((r = F) *= 3.0, F * 3.0, "*= 3");
  same((r = F) /= 4.0, F / 4.0, "/= 4");
  same((r = F) *= r, F * F, "r *= r");
  same((r = F) /= r, J(1.0), "r /= r");
  same((r = F) -= r, J(0.0), "r -= r");
}

TEST_P(HessianJetAt, ComparisonsUseTheValue) {
  const J lo(1.0), hi(2.0, 0);
  EXPECT_TRUE(lo < hi && hi > lo && lo <= hi && hi >= lo && lo != hi && !(lo == hi));
  EXPECT_TRUE(lo == J(1.0, 1) && lo <= J(1.0) && lo >= J(1.0));
  EXPECT_TRUE(lo < 1.5 && 1.5 < hi && hi > 1.5 && 1.5 > lo && lo <= 1.0 && 1.0 <= lo);
  EXPECT_TRUE(hi >= 2.0 && 2.0 >= hi && lo == 1.0 && 1.0 == lo && lo != 2.0 && 2.0 != lo);
  EXPECT_FALSE(lo > 1.0 || 1.0 > lo || lo < 1.0 || 1.0 < lo);
}

// phi(U) by the chain rule with phi', phi'' written independently of the header, for
// U = x y + x / 2 (|U| < 1 at both points) and W = 2 + x^2 + y^2 (> 1).
TEST_P(HessianJetAt, FunctionsFollowTheChainRule) {
  const J U = make(x * y + 0.5 * x, Vec(y + 0.5, x), sym(0, 1, 0));
  const J W = make(2 + x * x + y * y, Vec(2 * x, 2 * y), sym(2, 0, 2));
  const auto expectPhi = [](const J& j, const J& u, double phi, double d1, double d2, const char* what) {
    expectJet(j, phi, d1 * u.v, d1 * u.hessian() + d2 * u.v * u.v.transpose(), what);
  };
  const double u = U.a, w = W.a;
  expectPhi(sin(U), U, std::sin(u), std::cos(u), -std::sin(u), "sin");
  expectPhi(cos(U), U, std::cos(u), -std::sin(u), -std::cos(u), "cos");
  expectPhi(tan(U), U, std::tan(u), 1 / std::pow(std::cos(u), 2),
            2 * std::sin(u) / std::pow(std::cos(u), 3), "tan");
  expectPhi(asin(U), U, std::asin(u), std::pow(1 - u * u, -0.5), u * std::pow(1 - u * u, -1.5), "asin");
  expectPhi(acos(U), U, std::acos(u), -std::pow(1 - u * u, -0.5), -u * std::pow(1 - u * u, -1.5), "acos");
  expectPhi(atan(U), U, std::atan(u), 1 / (1 + u * u), -2 * u / std::pow(1 + u * u, 2), "atan");
  expectPhi(sinh(U), U, std::sinh(u), std::cosh(u), std::sinh(u), "sinh");
  expectPhi(cosh(U), U, std::cosh(u), std::sinh(u), std::cosh(u), "cosh");
  expectPhi(tanh(U), U, std::tanh(u), 1 / std::pow(std::cosh(u), 2),
            -2 * std::sinh(u) / std::pow(std::cosh(u), 3), "tanh");
  expectPhi(exp(U), U, std::exp(u), std::exp(u), std::exp(u), "exp");
  expectPhi(log(W), W, std::log(w), 1 / w, -1 / (w * w), "log");
  expectPhi(sqrt(W), W, std::sqrt(w), 0.5 / std::sqrt(w), -0.25 * std::pow(w, -1.5), "sqrt");
  const double sign = u < 0 ? -1 : 1;
  expectPhi(abs(U), U, std::abs(u), sign, 0, "abs");
  expectPhi(fabs(U), U, std::abs(u), sign, 0, "fabs");
  expectPhi(pow(W, 2.5), W, std::pow(w, 2.5), 2.5 * std::pow(w, 1.5), 3.75 * std::pow(w, 0.5),
            "pow(W, 2.5)");
  expectPhi(pow(U, 2.0), U, u * u, 2 * u, 2, "pow(U, 2)");
  expectPhi(pow(J(0.0, 0), 1.0), J(0.0, 0), 0, 1, 0, "pow(0, 1)");
}

// Two-argument functions of the variables themselves: their Hessian is the partials matrix.
TEST_P(HessianJetAt, TwoArgumentFunctionsMatchClosedForms) {
  const double r2 = x * x + y * y, r = std::sqrt(r2);
  expectJet(atan2(Y, X), std::atan2(y, x), Vec(-y / r2, x / r2),
            sym(2 * x * y / (r2 * r2), (y * y - x * x) / (r2 * r2), -2 * x * y / (r2 * r2)), "atan2(y, x)");
  expectJet(hypot(X, Y), r, Vec(x / r, y / r), sym(y * y / (r * r2), -x * y / (r * r2), x * x / (r * r2)),
            "hypot");
  // W^Y with W = 2 + x^2 + y^2 > 0 tests pow(J, J) with a curved base too.
  const J W = make(2 + x * x + y * y, Vec(2 * x, 2 * y), sym(2, 0, 2));
  const double w = W.a, p = std::pow(w, y), l = std::log(w);
  // d/dx = p y 2x / w; d/dy = p (l + 2 y^2 / w) =: p m.
  const double m = l + 2 * y * y / w;
  const double pxx = p * (2 * y / w + 4 * x * x * y * (y - 1) / (w * w));
  const double pxy = p * (2 * x / w) * (y * m + 1 - 2 * y * y / w);
  const double pyy = p * (m * m + 2 * y / w + 4 * y / w - 4 * y * y * y / (w * w));
  expectJet(pow(W, Y), p, Vec(p * 2 * x * y / w, p * m), sym(pxx, pxy, pyy), "pow(W, y)");
}

// f = sin(x y) / (1 + x^2), the header's example, with its Hessian worked by hand.
TEST_P(HessianJetAt, ExampleFunctionMatchesItsHessian) {
  const double s = std::sin(x * y), c = std::cos(x * y), g = 1 / (1 + x * x);
  const double gx = -2 * x * g * g, gxx = -2 * g * g + 8 * x * x * g * g * g;
  const J f = sin(X * Y) / (1.0 + X * X);
  expectJet(f, s * g, Vec(y * c * g + s * gx, x * c * g),
            sym(-y * y * s * g + 2 * y * c * gx + s * gxx, (c - x * y * s) * g + x * c * gx, -x * x * s * g),
            "sin(x y) / (1 + x^2)");
}

// Only h's lower triangle is kept (pitfall 10): a NaN above the diagonal of every argument
// changes no operation's result.
TEST_P(HessianJetAt, NoOperationReadsTheUpperTriangle) {
  J f = F, g = G;
  f.h(0, 1) = g.h(0, 1) = std::nan("");
  const std::vector<std::pair<const char*, J (*)(const J&, const J&)>> ops = {
      {"f + g", [](const J& a, const J& b) { return a + b; }},
      {"f - g", [](const J& a, const J& b) { return a - b; }},
      {"f * g", [](const J& a, const J& b) { return a * b; }},
      {"f / g", [](const J& a, const J& b) { return a / b; }},
      {"-f + 2 g / 3", [](const J& a, const J& b) { return -a + 2.0 * b / 3.0 - 1.0; }},
      {"sin f, exp g", [](const J& a, const J& b) { return sin(a) + exp(b); }},
      {"pow(g, f)", [](const J& a, const J& b) { return pow(b, a); }},
      {"atan2, hypot", [](const J& a, const J& b) { return atan2(a, b) + hypot(a, b) + hypot(a, b, a); }},
      {"fma", [](const J& a, const J& b) { return fma(a, b, a); }},
      {"compound", [](const J& a, const J& b) {
         J r = a;
         r += b;
         r *= b;
         r -= a;
         r /= b;
         r *= 2.0;
         r /= 3.0;
         return r;
       }},
  };
  for (const auto& [what, op] : ops) {
    const J clean = op(F, G), dirty = op(f, g);
    EXPECT_TRUE(isfinite(dirty)) << what;
    EXPECT_TRUE(dirty.hessian() == clean.hessian()) << what;
  }
}

// Copies, assignments and constants carry the lower triangle (all that is kept) whole,
// written column by column with fixed-size segments.
TEST_P(HessianJetAt, CopiesAndConstantsCarryTheKeptTriangle) {
  J f = F;
  f.h(0, 1) = std::nan("");  // above the diagonal: not kept, not carried
  const J copied(f);
  J assigned(3.0);
  assigned = f;
  EXPECT_TRUE(copied.hessian() == F.hessian());
  EXPECT_TRUE(assigned.hessian() == F.hessian());
  EXPECT_EQ(copied.v, F.v);
  EXPECT_EQ(assigned.a, F.a);
  EXPECT_TRUE(J().hessian().isZero(0.0) && J().v.isZero(0.0) && J().a == 0.0);
  EXPECT_TRUE(J(2.5).hessian().isZero(0.0) && J(2.5).v.isZero(0.0) && J(2.5).a == 2.5);
}

TEST_P(HessianJetAt, ClassifiesEveryPart) {
  EXPECT_TRUE(isfinite(F));
  EXPECT_FALSE(isnan(F) || isinf(F));
  J bad = F;
  bad.h(1, 0) = std::nan("");
  EXPECT_TRUE(isnan(bad));
  EXPECT_FALSE(isfinite(bad));
  bad = F;
  bad.v(1) = INFINITY;
  EXPECT_TRUE(isinf(bad));
  EXPECT_FALSE(isfinite(bad) || isnan(bad));
}

INSTANTIATE_TEST_SUITE_P(TwoPoints, HessianJetAt, ::testing::Values(Vec(0.3, 0.4), Vec(-0.5, 0.6)));

// A 3 x 3 SPD system A(z) s = b(z) in two variables, solved by Eigen's LLT on HessianJets,
// against central differences of the double solve.
template <typename T>
Eigen::Matrix<T, 3, 1> solveSystem(const T& z0, const T& z1) {
  using std::cos, std::exp, std::sin;  // for T = double
  Eigen::Matrix<T, 3, 3> A;
  A.setZero();
  A(0, 0) = 4.0 + z0 * z0;
  A(1, 1) = 3.0 + sin(z1);
  A(2, 2) = 5.0 + z0 * z1;
  A(0, 1) = A(1, 0) = 0.5 * z1;
  A(1, 2) = A(2, 1) = cos(z0);
  A(0, 2) = A(2, 0) = T(0.3);
  Eigen::Matrix<T, 3, 1> b;
  b << z0, z1 * z1, exp(z0 - z1);
  return A.llt().solve(b);
}

TEST(HessianJet, LltSolveMatchesFiniteDifferencesOfTheDoubleSolve) {
  const Vec z(0.7, -0.4);
  const Eigen::Matrix<J, 3, 1> s = solveSystem(J(z(0), 0), J(z(1), 1));
  const auto solve = [](const Vec& w) { return solveSystem(w(0), w(1)); };
  const double e = 1e-4;
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(s(r).a, solve(z)(r), 1e-14);
    for (int i = 0; i < 2; ++i) {
      const Vec di = e * Vec::Unit(i);
      EXPECT_NEAR(s(r).v(i), (solve(z + di)(r) - solve(z - di)(r)) / (2 * e), 1e-7) << r << ", " << i;
      for (int k = 0; k < 2; ++k) {
        const Vec dk = e * Vec::Unit(k);
        const double fd = (solve(z + di + dk)(r) - solve(z + di - dk)(r) - solve(z - di + dk)(r) +
                           solve(z - di - dk)(r)) / (4 * e * e);
        EXPECT_NEAR(s(r).hessian()(i, k), fd, 1e-6) << r << ", " << i << ", " << k;
      }
    }
  }
}

// The other decompositions compile and agree with LLT on an SPD matrix.
TEST(HessianJet, LdltLuAndInverseAgreeWithLlt) {
  Eigen::Matrix<J, 3, 3> A;
  const J z0(0.7, 0), z1(-0.4, 1);
  A << 4.0 + z0 * z0, 0.5 * z1, J(0.3), 0.5 * z1, 3.0 + sin(z1), cos(z0), J(0.3), cos(z0), 5.0 + z0 * z1;
  Eigen::Matrix<J, 3, 1> b;
  b << z0, z1 * z1, exp(z0 - z1);
  const Eigen::Matrix<J, 3, 1> llt = A.llt().solve(b), ldlt = A.ldlt().solve(b),
                               lu = A.partialPivLu().solve(b), inv = A.inverse() * b;
  for (int r = 0; r < 3; ++r)
    for (const Eigen::Matrix<J, 3, 1>* other : {&ldlt, &lu, &inv}) {
      EXPECT_NEAR((*other)(r).a, llt(r).a, 1e-13);
      EXPECT_LT(((*other)(r).v - llt(r).v).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT(((*other)(r).hessian() - llt(r).hessian()).cwiseAbs().maxCoeff(), 1e-11);
    }
}

// The AutoDiff cost wrappers return the functor's jet Hessian, and the augmented problem's
// padded costs put it in the x and u blocks of [x alpha | u].
struct CurvedFinal {
  static constexpr int kStates = 2;
  template <typename T> T operator()(const T* x) const {
    using std::sin;
    return x[0] * x[0] * x[1] + sin(x[1]);
  }
};
struct CurvedRunning {
  static constexpr int kStates = 2, kInputs = 1;
  template <typename T> T operator()(const T* x, const T* u) const { return x[0] * u[0] * u[0] + x[1]; }
};

TEST(HessianJet, CostWrappersAndTheirPaddingGiveTheHessian) {
  TrajectoryProblem p = testing::minimumEnergy(1.0, 2.0);
  p.final_cost = std::make_shared<AutoDiffFinalCost<CurvedFinal>>();
  p.running_cost = std::make_shared<AutoDiffRunningCost<CurvedRunning>>();
  const TrajectoryProblem aug = augmentProblem(p);  // one alpha: y = [q, v, m]
  const double x[3] = {0.6, -0.3, 1.0}, u[1] = {0.8};
  Eigen::MatrixXd hf(2, 2), hf_aug(3, 3), hl(3, 3), hl_aug(4, 4);
  p.final_cost->hessian(x, hf);
  aug.final_cost->hessian(x, hf_aug);
  p.running_cost->hessian(x, u, hl);
  aug.running_cost->hessian(x, u, hl_aug);
  Eigen::Matrix2d ef;
  ef << 2 * x[1], 2 * x[0], 2 * x[0], -std::sin(x[1]);
  Eigen::Matrix3d el = Eigen::Matrix3d::Zero();  // [q, v, u]: l_qu = 2u, l_uu = 2q
  el(0, 2) = el(2, 0) = 2 * u[0];
  el(2, 2) = 2 * x[0];
  EXPECT_LT((hf - ef).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((hl - el).cwiseAbs().maxCoeff(), 1e-14);
  Eigen::Matrix3d ef_aug = Eigen::Matrix3d::Zero();
  ef_aug.topLeftCorner(2, 2) = ef;
  Eigen::Matrix4d el_aug = Eigen::Matrix4d::Zero();  // [q, v, m, u]
  for (int i : {0, 1, 3})
    for (int k : {0, 1, 3}) el_aug(i, k) = el(i == 3 ? 2 : i, k == 3 ? 2 : k);
  EXPECT_LT((hf_aug - ef_aug).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((hl_aug - el_aug).cwiseAbs().maxCoeff(), 1e-14);
}

// The functions HessianJet shares with ceres::Jet, against central finite differences of
// the same expression in double. Each case is f(x, y) on the variables z = (x, y), written
// once as a generic lambda; its arguments are curved in z (x y, x^2, ...) so that phi''
// and the cross terms count. The point keeps every kink and jump far from the steps.
// The double overloads, for the lambdas and EveryCeresJetFunction below (HessianJet's and
// ceres::Jet's are found by ADL):
using ceres::BesselJ0, ceres::BesselJ1, ceres::BesselJn;
using std::cbrt, std::ceil, std::copysign, std::erf, std::erfc, std::exp2, std::expm1,
    std::fdim, std::floor, std::fma, std::fmax, std::fmin, std::hypot, std::log10,
    std::log1p, std::log2, std::norm, std::pow, std::sin;
#ifdef __cpp_lib_interpolate
using std::lerp, std::midpoint;
#endif

struct FunctionCase {
  std::string name, expr;
  Vec z;
  double (*value)(const double&, const double&);
  J (*jet)(const J&, const J&);
};
std::ostream& operator<<(std::ostream& os, const FunctionCase& c) { return os << c.expr; }

template <typename F>
FunctionCase functionCase(const char* name, const char* expr, double x, double y, F f) {
  FunctionCase c{name, expr, Vec(x, y), nullptr, nullptr};
  c.value = f;  // a captureless generic lambda converts to both
  c.jet = f;
  return c;
}
#define COOPT_CASE(name, x0, y0, expr) \
  functionCase(#name, #expr, x0, y0, [](const auto& x, const auto& y) { return expr; })

// u = x y + x / 2 (|u| < 1 here), w = 2 + x^2 + y^2 > 1.
#define U (x * y + 0.5 * x)
#define W (2.0 + x * x + y * y)
const FunctionCase kFunctionCases[] = {
    COOPT_CASE(cbrt, 0.3, 0.4, cbrt(U)),
    COOPT_CASE(cbrt_negative, -0.5, 0.6, cbrt(U)),
    COOPT_CASE(exp2, 0.3, 0.4, exp2(U)),
    COOPT_CASE(expm1, 0.3, 0.4, expm1(U)),
    COOPT_CASE(log1p, -0.5, 0.6, log1p(U)),
    COOPT_CASE(log2, 0.3, 0.4, log2(W)),
    COOPT_CASE(log10, -0.5, 0.6, log10(W)),
    COOPT_CASE(erf, 0.3, 0.4, erf(U)),
    COOPT_CASE(erfc, -0.5, 0.6, erfc(U)),
    COOPT_CASE(norm, 0.3, 0.4, norm(U)),
    COOPT_CASE(floor, 0.3, 0.4, floor(3.0 * x + y)),  // 1.3: constant near z
    COOPT_CASE(ceil, 0.3, 0.4, ceil(3.0 * x + y)),
    COOPT_CASE(BesselJ0, 0.3, 0.4, BesselJ0(1.5 + U)),
    COOPT_CASE(BesselJ1, -0.5, 0.6, BesselJ1(1.5 + U)),
    COOPT_CASE(BesselJn_0, 0.3, 0.4, BesselJn(0, 1.5 + U)),
    COOPT_CASE(BesselJn_1, 0.3, 0.4, BesselJn(1, 1.5 + U)),
    COOPT_CASE(BesselJn_2, 0.3, 0.4, BesselJn(2, 1.5 + U)),
    COOPT_CASE(BesselJn_3, -0.5, 0.6, BesselJn(3, 4.0 * W)),
    COOPT_CASE(BesselJn_minus2, 0.3, 0.4, BesselJn(-2, 1.5 + U)),
    COOPT_CASE(pow_double_jet, 0.3, 0.4, pow(2.5, U)),
    COOPT_CASE(pow_double_jet_below_1, -0.5, 0.6, pow(0.3, W)),
    COOPT_CASE(copysign_positive_sign, 0.3, 0.4, copysign(U, y - x)),
    COOPT_CASE(copysign_negative_sign, 0.3, 0.4, copysign(U, x - y)),
    COOPT_CASE(copysign_negative_magnitude, -0.5, 0.6, copysign(U, x * x)),
    // fmax, fmin, fdim with jet-jet, jet-double and double-jet arguments, each branch.
    // At (0.3, 0.4): u = 0.27 > v = 2 x^2 - y = -0.22; at (-0.5, 0.6): u = -0.55 < v = -0.1.
    COOPT_CASE(fmax_jets_first, 0.3, 0.4, fmax(U, 2.0 * x * x - y)),
    COOPT_CASE(fmax_jets_second, -0.5, 0.6, fmax(U, 2.0 * x * x - y)),
    COOPT_CASE(fmax_jet_double_jet, 0.3, 0.4, fmax(U, 0.1)),
    COOPT_CASE(fmax_jet_double_double, -0.5, 0.6, fmax(U, 0.1)),
    COOPT_CASE(fmax_double_jet_double, -0.5, 0.6, fmax(0.1, U)),
    COOPT_CASE(fmax_double_jet_jet, 0.3, 0.4, fmax(0.1, U)),
    COOPT_CASE(fmin_jets_first, -0.5, 0.6, fmin(U, 2.0 * x * x - y)),
    COOPT_CASE(fmin_jets_second, 0.3, 0.4, fmin(U, 2.0 * x * x - y)),
    COOPT_CASE(fmin_jet_double_jet, -0.5, 0.6, fmin(U, 0.1)),
    COOPT_CASE(fmin_jet_double_double, 0.3, 0.4, fmin(U, 0.1)),
    COOPT_CASE(fmin_double_jet_double, 0.3, 0.4, fmin(0.1, U)),
    COOPT_CASE(fmin_double_jet_jet, -0.5, 0.6, fmin(0.1, U)),
    COOPT_CASE(fdim_jets_difference, 0.3, 0.4, fdim(U, 2.0 * x * x - y)),
    COOPT_CASE(fdim_jets_zero, -0.5, 0.6, fdim(U, 2.0 * x * x - y)),
    COOPT_CASE(fdim_jet_double_difference, 0.3, 0.4, fdim(U, 0.1)),
    COOPT_CASE(fdim_jet_double_zero, -0.5, 0.6, fdim(U, 0.1)),
    COOPT_CASE(fdim_double_jet_difference, -0.5, 0.6, fdim(0.1, U)),
    COOPT_CASE(fdim_double_jet_zero, 0.3, 0.4, fdim(0.1, U)),
    COOPT_CASE(hypot_3, 0.3, 0.4, hypot(U, x - y, 0.5 + x * x)),
    COOPT_CASE(hypot_3_two_zero, -0.5, 0.6, hypot(x - x, x * y, 0.0 * y)),  // only y's part
    COOPT_CASE(fma, 0.3, 0.4, fma(U, sin(x), y * y)),
    COOPT_CASE(fma_curved, -0.5, 0.6, fma(W, U, x * y * y)),
#ifdef __cpp_lib_interpolate
    COOPT_CASE(lerp, 0.3, 0.4, lerp(U, y * y, x + 0.5)),
    COOPT_CASE(lerp_extrapolated, -0.5, 0.6, lerp(W, U, 1.5 + x * y)),
    COOPT_CASE(midpoint, 0.3, 0.4, midpoint(U, W)),
#endif
};
#undef U
#undef W
#undef COOPT_CASE

class HessianJetFunction : public ::testing::TestWithParam<FunctionCase> {};

TEST_P(HessianJetFunction, MatchesFiniteDifferencesOfTheDoubleFunction) {
  const FunctionCase& c = GetParam();
  const auto value = [&](const Vec& z) { return c.value(z(0), z(1)); };
  const auto jet = [&](const Vec& z) { return c.jet(J(z(0), 0), J(z(1), 1)); };
  const J f = jet(c.z);
  const double e = 1e-5, e2 = 1e-4;  // gradient steps; second differences of values
  EXPECT_NEAR(f.a, value(c.z), 1e-14 * (1 + std::abs(f.a))) << c.expr;
  for (int i = 0; i < 2; ++i) {
    const Vec di = e * Vec::Unit(i), d2i = e2 * Vec::Unit(i);
    const double fd = (value(c.z + di) - value(c.z - di)) / (2 * e);
    EXPECT_NEAR(f.v(i), fd, 1e-6 * (1 + std::abs(fd))) << c.expr << ", d/dz_" << i;
    const Vec dv = (jet(c.z + di).v - jet(c.z - di).v) / (2 * e);  // column i of h
    for (int k = 0; k < 2; ++k) {
      const Vec d2k = e2 * Vec::Unit(k);
      const double fd2 = (value(c.z + d2i + d2k) - value(c.z + d2i - d2k) -
                          value(c.z - d2i + d2k) + value(c.z - d2i - d2k)) / (4 * e2 * e2);
      EXPECT_NEAR(f.hessian()(k, i), dv(k), 1e-6 * (1 + std::abs(dv(k))))
          << c.expr << ", h(" << k << "," << i << ") by differences of the gradient";
      EXPECT_NEAR(f.hessian()(k, i), fd2, 1e-6 * (1 + std::abs(fd2)))
          << c.expr << ", h(" << k << "," << i << ") by second differences";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(CeresJetFunctions, HessianJetFunction, ::testing::ValuesIn(kFunctionCases),
                         [](const ::testing::TestParamInfo<FunctionCase>& info) { return info.param.name; });

// The branches and special values the differences above stay away from.
TEST(HessianJet, NonSmoothFunctionsTakeTheDocumentedBranch) {
  const J F(0.5, 0), G = 0.5 + J(0.0, 1) * J(0.0, 1), nan(std::nan(""));
  const auto same = [](const J& a, const J& b) { return a.a == b.a && a.v == b.v && a.hessian() == b.hessian(); };
  EXPECT_TRUE(same(fmax(F, G), G) && same(fmin(F, G), F));  // ties: fmax g, fmin f
  EXPECT_TRUE(same(fmax(F, 0.5), J(0.5)) && same(fmin(F, 0.5), F));
  EXPECT_TRUE(same(fmax(0.5, G), G) && same(fmin(0.5, G), J(0.5)));
  EXPECT_TRUE(same(fmax(F, nan), F) && same(fmax(nan, G), G) && same(fmin(F, nan), F) &&
              same(fmin(nan, G), G));  // NaN is missing data
  EXPECT_TRUE(same(fmax(F, std::nan("")), F) && same(fmin(std::nan(""), G), G));
  EXPECT_TRUE(same(fdim(F, G), J(0.0)) && same(fdim(F, 0.5), J(0.0)) && same(fdim(0.5, G), J(0.0)));
  EXPECT_TRUE(std::isnan(fdim(F, nan).a) && std::isnan(fdim(nan, 0.0).a) && std::isnan(fdim(0.0, nan).a));
  // floor and ceil: zero derivatives also on the jump.
  EXPECT_TRUE(same(floor(J(2.0, 0)), J(2.0)) && same(ceil(J(-2.0, 1)), J(-2.0)));
  // copysign(f, g): g's sign, also a zero's, and none of g's derivatives.
  const J X(0.5, 0), Y(-0.0, 1);
  EXPECT_TRUE(same(copysign(X, Y), -X) && same(copysign(X, -Y), X) && same(copysign(-X, J(0.0, 1)), X));
  // pow(s, g): s = 0 with g > 0 is a zero jet; s = 1 is constant.
  EXPECT_TRUE(same(pow(0.0, G), J(0.0)) && same(pow(1.0, G), J(1.0)));
}

TEST(HessianJet, ClassificationAndQuietComparisonsUseTheValue) {
  const J zero(0.0, 0), one(1.0, 1), sub(1e-310), neg(-0.0), nan(std::nan(""));
  EXPECT_TRUE(isnormal(one) && !isnormal(zero) && !isnormal(sub) && !isnormal(nan));
  EXPECT_EQ(fpclassify(zero), FP_ZERO);
  EXPECT_EQ(fpclassify(one), FP_NORMAL);
  EXPECT_EQ(fpclassify(sub), FP_SUBNORMAL);
  EXPECT_EQ(fpclassify(nan), FP_NAN);
  EXPECT_EQ(fpclassify(J(INFINITY)), FP_INFINITE);
  EXPECT_TRUE(signbit(neg) && signbit(J(-1.0, 0)) && !signbit(zero) && !signbit(one));
  for (const auto& [f, g, less] : {std::tuple<J, J, bool>{zero, one, true}, {one, zero, false}}) {
    const double fa = f.a, ga = g.a;
    for (const auto& [is, name] :
         {std::pair<bool, const char*>{isless(f, g) == less && isless(f, ga) == less && isless(fa, g) == less,
                                       "isless"},
          {isgreater(g, f) == less && isgreater(g, fa) == less && isgreater(ga, f) == less, "isgreater"},
          {islessequal(f, g) == less && islessequal(f, ga) == less && islessequal(fa, g) == less,
           "islessequal"},
          {isgreaterequal(g, f) == less && isgreaterequal(g, fa) == less && isgreaterequal(ga, f) == less,
           "isgreaterequal"},
          {islessgreater(f, g) && islessgreater(f, ga) && islessgreater(fa, g), "islessgreater"},
          {!isunordered(f, g) && !isunordered(f, ga) && !isunordered(fa, g), "isunordered"}})
      EXPECT_TRUE(is) << name << "(" << fa << ", " << ga << ")";
  }
  EXPECT_TRUE(islessequal(one, 1.0) && isgreaterequal(1.0, one) && !islessgreater(one, 1.0));
  EXPECT_TRUE(isunordered(nan, one) && isunordered(nan, 1.0) && isunordered(1.0, nan));
  EXPECT_FALSE(isless(nan, one) || isgreater(1.0, nan) || islessequal(nan, 1.0) ||
               isgreaterequal(nan, nan) || islessgreater(nan, one));
}

TEST(HessianJet, NumericLimitsReturnJets) {
  using L = std::numeric_limits<J>;
  using D = std::numeric_limits<double>;
  EXPECT_EQ(L::round_error().a, D::round_error());
  EXPECT_EQ(L::denorm_min().a, D::denorm_min());
  EXPECT_TRUE(std::isnan(L::signaling_NaN().a));
  EXPECT_TRUE(L::denorm_min().v.isZero() && L::round_error().hessian().isZero());
}

// A generic functor over the whole shared set compiles with ceres::Jet, HessianJet and
// double, and the two jets agree on the value and first derivatives.
struct EveryCeresJetFunction {
  template <typename T>
  T operator()(const T& x, const T& y) const {
    using std::abs, std::acos, std::asin, std::atan, std::atan2, std::cos, std::cosh, std::exp,
        std::isfinite, std::isgreater, std::isgreaterequal, std::isinf, std::isless,
        std::islessequal, std::islessgreater, std::isnan, std::isnormal, std::isunordered,
        std::fpclassify, std::log, std::signbit, std::sinh, std::sqrt, std::tan, std::tanh;
    const T u = x * y + 0.5 * x, w = 2.0 + x * x + y * y, c = T(0.25);
    T r = cbrt(u) + exp2(u) + expm1(u) + log1p(u) + log2(w) + log10(w) + erf(u) + erfc(u) + norm(u);
    r += floor(w) + ceil(u) + BesselJ0(u) + BesselJ1(u) + BesselJn(3, w) + pow(2.5, u) + pow(w, 1.5);
    r += pow(w, u) + copysign(u, y) + hypot(x, y) + hypot(x, y, u) + fma(x, y, u) + atan2(y, x);
    r += fmax(u, w) + fmax(u, 0.1) + fmax(0.1, u) + fmin(u, w) + fmin(u, 0.1) + fmin(0.1, u);
    r += fdim(w, u) + fdim(u, 0.1) + fdim(3.0, w) + sin(u) * cos(u) + tan(u) + asin(u) + acos(u);
    r += atan(u) + sinh(u) + cosh(u) + tanh(u) + exp(u) + log(w) + sqrt(w) + abs(u) + u / w + 1.0 / w;
#ifdef __cpp_lib_interpolate
    r += lerp(u, w, c) + midpoint(u, w);
#endif
    if (isfinite(u) && !isnan(u) && !isinf(u) && isnormal(u) && !signbit(w) && fpclassify(w) == FP_NORMAL)
      r += u * w;
    if (isless(u, w) && isgreater(w, 1.0) && islessequal(0.0, w) && isgreaterequal(w, u) &&
        islessgreater(u, w) && !isunordered(u, w))
      r -= c * w;
    if (u < w && 0.0 < w && u <= 1.0 && 1.0 >= u && w > u && u != w && !(u == 1.0))
      r *= c;
    return r;
  }
};

TEST(HessianJet, GenericFunctorMatchesCeresJet) {
  const double x = 0.3, y = 0.4;
  const EveryCeresJetFunction f;
  const ceres::Jet<double, 2> c = f(ceres::Jet<double, 2>(x, 0), ceres::Jet<double, 2>(y, 1));
  const J h = f(J(x, 0), J(y, 1));
  const double d = f(x, y);
  EXPECT_NEAR(h.a, d, 1e-14 * std::abs(d));
  EXPECT_NEAR(c.a, d, 1e-14 * std::abs(d));
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(h.v(i), c.v(i), 1e-13 * (1 + std::abs(c.v(i)))) << "d/dz_" << i;
}

}  // namespace
}  // namespace coopt
