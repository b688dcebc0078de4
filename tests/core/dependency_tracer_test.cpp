// DependencyTracer (core/include/coopt/dependency_tracer.h) against patterns known in closed
// form, and against the non-zeros of HessianJet's exact derivatives at a point: for each
// function the tracer must mark every entry HessianJet finds non-zero, and (for these
// functions, which have no hidden identities) nothing else.
#include "coopt/dependency_tracer.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "coopt/hessian_jet.h"
#include "coopt/spd_solve.h"

namespace coopt {
namespace {

using Tracer = DependencyTracer<3>;
using Jet = HessianJet<3>;
using Pairs = std::vector<std::pair<int, int>>;

// The marked pairs (i <= j) of a tracer's second-order set.
Pairs pairsOf(const Tracer& t) {
  Pairs out;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      EXPECT_EQ(t.second[i][j], t.second[j][i]) << "not symmetric at " << i << ", " << j;
      if (t.second[i][j]) out.emplace_back(i, j);
    }
  return out;
}

std::string inputsOf(const Tracer& t) { return t.first.to_string(); }  // bit 0 rightmost

struct Inputs {
  Tracer x = Tracer::input(0), y = Tracer::input(1), z = Tracer::input(2);
};

TEST(DependencyTracer, ConstantsAndInputs) {
  const Inputs in;
  EXPECT_TRUE(Tracer(2.5).isConstant());
  EXPECT_TRUE(Tracer().isConstant());
  EXPECT_EQ(inputsOf(in.y), "010");
  EXPECT_TRUE(pairsOf(in.y).empty());
}

TEST(DependencyTracer, LinearOperationsAddNoPairs) {
  const Inputs in;
  const Tracer f = 2.0 * in.x - in.y / 3.0 + (-in.z) + 1.0 - Tracer(4.0) * in.x;
  EXPECT_EQ(inputsOf(f), "111");
  EXPECT_TRUE(pairsOf(f).empty());
  Tracer g = in.x;
  g += in.y;
  g *= 3.0;
  g -= 1.0;
  EXPECT_EQ(inputsOf(g), "011");
  EXPECT_TRUE(pairsOf(g).empty());
}

TEST(DependencyTracer, ProductPairsItsFactors) {
  const Inputs in;
  EXPECT_EQ(pairsOf(in.x * in.y), (Pairs{{0, 1}}));
  EXPECT_EQ(pairsOf(in.x * in.x), (Pairs{{0, 0}}));
  EXPECT_EQ(pairsOf((in.x + in.z) * in.y), (Pairs{{0, 1}, {1, 2}}));
  EXPECT_EQ(pairsOf(in.x * in.y * in.z), (Pairs{{0, 1}, {0, 2}, {1, 2}}));
}

TEST(DependencyTracer, QuotientPairsNumeratorWithDenominatorAndDenominatorWithItself) {
  const Inputs in;
  EXPECT_EQ(pairsOf(in.x / in.y), (Pairs{{0, 1}, {1, 1}}));
  EXPECT_EQ(pairsOf(2.0 / in.y), (Pairs{{1, 1}}));
  Tracer q = in.z;
  q /= in.x;
  EXPECT_EQ(pairsOf(q), (Pairs{{0, 0}, {0, 2}}));
}

// f(x y + z) for each smooth function: its Hessian couples every pair of x, y, z. The
// HessianJet at a point inside every domain must have the same non-zeros.
TEST(DependencyTracer, EveryNonlinearFunctionMatchesHessianJetsNonZeros) {
  const std::vector<std::pair<std::string, std::function<void(const Tracer&, const Jet&, Tracer&, Jet&)>>> functions = {
#define COOPT_CASE(name) {#name, [](const Tracer& t, const Jet& j, Tracer& ft, Jet& fj) { ft = name(t); fj = name(j); }}
      COOPT_CASE(sin),   COOPT_CASE(cos),   COOPT_CASE(tan),   COOPT_CASE(asin),     COOPT_CASE(acos),
      COOPT_CASE(atan),  COOPT_CASE(sinh),  COOPT_CASE(cosh),  COOPT_CASE(tanh),     COOPT_CASE(exp),
      COOPT_CASE(exp2),  COOPT_CASE(expm1), COOPT_CASE(log),   COOPT_CASE(log1p),    COOPT_CASE(log2),
      COOPT_CASE(log10), COOPT_CASE(sqrt),  COOPT_CASE(cbrt),  COOPT_CASE(erf),      COOPT_CASE(erfc),
      COOPT_CASE(norm),  COOPT_CASE(BesselJ0), COOPT_CASE(BesselJ1),
#undef COOPT_CASE
      {"BesselJn", [](const Tracer& t, const Jet& j, Tracer& ft, Jet& fj) { ft = BesselJn(2, t); fj = BesselJn(2, j); }},
      {"pow(f, 2.5)", [](const Tracer& t, const Jet& j, Tracer& ft, Jet& fj) { ft = pow(t, 2.5); fj = pow(j, 2.5); }},
      {"pow(3, f)", [](const Tracer& t, const Jet& j, Tracer& ft, Jet& fj) { ft = pow(3.0, t); fj = pow(3.0, j); }},
      {"1 / f", [](const Tracer& t, const Jet& j, Tracer& ft, Jet& fj) { ft = 1.0 / t; fj = 1.0 / j; }},
  };
  const Inputs in;
  const Jet x(0.3, 0), y(0.7, 1), z(0.2, 2);  // x y + z = 0.41: inside every domain
  for (const auto& [name, f] : functions) {
    Tracer ft;
    Jet fj;
    f(in.x * in.y + in.z, x * y + z, ft, fj);
    EXPECT_EQ(inputsOf(ft), "111") << name;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(ft.second[i][k], fj.hessian()(i, k) != 0.0) << name << " (" << i << ", " << k << ")";
  }
}

TEST(DependencyTracer, BinaryFunctionsPairAllTheirInputs) {
  const Inputs in;
  const Pairs xy = {{0, 0}, {0, 1}, {1, 1}};
  EXPECT_EQ(pairsOf(atan2(in.x, in.y)), xy);
  EXPECT_EQ(pairsOf(hypot(in.x, in.y)), xy);
  EXPECT_EQ(pairsOf(pow(in.x, in.y)), xy);
  EXPECT_EQ(pairsOf(hypot(in.x, in.y, in.z)), (Pairs{{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}));
  EXPECT_EQ(pairsOf(fma(in.x, in.y, in.z)), (Pairs{{0, 1}}));
  EXPECT_EQ(pairsOf(lerp(in.x, in.y, in.z)), (Pairs{{0, 2}, {1, 2}}));  // x + z (y - x)
  EXPECT_TRUE(pairsOf(midpoint(in.x, in.y)).empty());
}

// Kinks take both sides: whatever either piece depends on; abs keeps f's own pairs.
TEST(DependencyTracer, PiecewiseFunctionsCoverBothSides) {
  const Inputs in;
  const Tracer m = fmax(in.x * in.y, in.z);
  EXPECT_EQ(inputsOf(m), "111");
  EXPECT_EQ(pairsOf(m), (Pairs{{0, 1}}));
  EXPECT_EQ(pairsOf(fmin(in.x, in.y * in.y)), (Pairs{{1, 1}}));
  EXPECT_EQ(inputsOf(fdim(in.x, in.z)), "101");
  EXPECT_EQ(inputsOf(fmax(in.y, 0.0)), "010");
  EXPECT_EQ(inputsOf(fmin(1.0, in.z)), "100");
  EXPECT_EQ(pairsOf(abs(in.x * in.y)), (Pairs{{0, 1}}));
  EXPECT_EQ(pairsOf(fabs(in.x * in.x)), (Pairs{{0, 0}}));
  EXPECT_EQ(inputsOf(copysign(in.x, in.y)), "001");  // HessianJet drops the sign's derivatives
  EXPECT_TRUE(floor(in.x * in.y).isConstant());  // zero derivatives, as HessianJet's
  EXPECT_TRUE(ceil(in.z).isConstant());
}

// No value, no answer: every comparison or test throws, also between constants.
TEST(DependencyTracer, BranchesThrow) {
  const Inputs in;
  EXPECT_THROW((void)(in.x > 2.0), BranchOnTracedValue);
  EXPECT_THROW((void)(1.0 <= in.y), BranchOnTracedValue);
  EXPECT_THROW((void)(in.x == in.y), BranchOnTracedValue);
  EXPECT_THROW((void)(Tracer(1.0) != Tracer(2.0)), BranchOnTracedValue);
  EXPECT_THROW((void)isfinite(in.z), BranchOnTracedValue);
  EXPECT_THROW((void)isless(in.z, 0.0), BranchOnTracedValue);
  EXPECT_THROW((void)signbit(in.z), BranchOnTracedValue);
}

TEST(DependencyTracer, PatternOfABranchingFunctionIsDense) {
  const auto branchy = [](const auto* w, auto* out) {
    out[0] = w[0];
    out[1] = w[0] > 2.0 ? w[0] * w[1] : w[2];
  };
  const DerivativePattern dense = tracePattern<3>(2, branchy);
  EXPECT_TRUE(dense.jacobian.all());
  EXPECT_TRUE(dense.hessian.all());
  const DerivativePattern smooth = tracePattern<3>(2, [](const auto* w, auto* out) {
    out[0] = w[0];
    out[1] = fmax(w[0] * w[1], w[2]);
  });
  DerivativePattern::Mask jacobian(2, 3), hessian(3, 3);
  jacobian << true, false, false, true, true, true;
  hessian << false, true, false, true, false, false, false, false, false;
  EXPECT_TRUE((smooth.jacobian == jacobian).all());
  EXPECT_TRUE((smooth.hessian == hessian).all());
}

// Eigen matrices of tracers: products, and solveSpd's structural overload against
// HessianJet's solve at a point (H on x, r on y: x'' couples x with x and y, never y with y).
TEST(DependencyTracer, WorksInEigenAndThroughSolveSpd) {
  const Inputs in;
  Eigen::Matrix<Tracer, 2, 2> H;
  H << 2.0 + in.x * in.x, Tracer(0.5), Tracer(0.5), Tracer(3.0);
  Eigen::Matrix<Tracer, 2, 1> r(in.y, Tracer(1.0));
  const Eigen::Matrix<Tracer, 2, 1> Hr = H * r;
  EXPECT_EQ(pairsOf(Hr(0)), (Pairs{{0, 0}, {0, 1}}));
  EXPECT_TRUE(pairsOf(Hr(1)).empty());
  const Eigen::Matrix<Tracer, 2, 1> sol = solveSpd(H, r);

  const Jet x(0.4, 0), y(-0.8, 1);
  Eigen::Matrix<Jet, 2, 2> Hj;
  Hj << 2.0 + x * x, Jet(0.5), Jet(0.5), Jet(3.0);
  const Eigen::Matrix<Jet, 2, 1> rj(y, Jet(1.0));
  const Eigen::Matrix<Jet, 2, 1> solj = solveSpd(Hj, rj);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(inputsOf(sol(i)), "011");
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_EQ(sol(i).second[a][b], solj(i).hessian()(a, b) != 0.0) << i << ": " << a << ", " << b;
  }
}

}  // namespace
}  // namespace coopt
