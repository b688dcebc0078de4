// HessianJet's kernels against their closed forms on whole matrices, and the unrolled
// kernels compiled in the core library against the run-time loops, bit for bit, for
// widths on both sides of compiledOnce()'s limit.
#include "coopt/hessian_jet_kernels.h"

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "coopt/hessian_jet.h"

namespace coopt {
namespace {

template <typename T>
class HessianJetKernelsOfWidth : public ::testing::Test {};
template <int N>
using Width = std::integral_constant<int, N>;
using Widths = ::testing::Types<Width<1>, Width<5>, Width<12>, Width<18>, Width<24>, Width<25>, Width<31>>;
TYPED_TEST_SUITE(HessianJetKernelsOfWidth, Widths);

// A jet with random value, gradient and (symmetric) Hessian; its upper triangle is NaN,
// which no kernel may read.
template <int N>
HessianJet<N> randomJet(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  HessianJet<N> f;
  f.a = 1.5 + 0.25 * u(rng);  // away from 0: quotients divide by it
  for (int i = 0; i < N; ++i) f.v(i) = u(rng);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) f.h(i, j) = i >= j ? u(rng) : std::nan("");
  return f;
}

template <int N>
using Full = Eigen::Matrix<double, N, N>;

// The kernels' results for f, g, written to fresh jets and, aliased, over f; named.
template <int N, typename Kernels>
std::vector<std::pair<std::string, HessianJet<N>>> results(const HessianJet<N>& f, const HessianJet<N>& g) {
  using J = HessianJet<N>;
  const std::vector<std::pair<std::string, std::function<void(const J&, const J&, J&)>>> ops = {
      {"constant", [](const J&, const J&, J& r) { Kernels::constant(-0.5, r); }},
      {"copy", [](const J& a, const J&, J& r) { Kernels::copy(a, r); }},
      {"add", [](const J& a, const J& b, J& r) { Kernels::add(a, b, r); }},
      {"subtract", [](const J& a, const J& b, J& r) { Kernels::subtract(a, b, r); }},
      {"scale", [](const J& a, const J&, J& r) { Kernels::scale(a, -0.75, 3.0, r); }},
      {"product", [](const J& a, const J& b, J& r) { Kernels::product(a, b, r); }},
      {"quotient", [](const J& a, const J& b, J& r) { Kernels::quotient(a, b, r); }},
      {"unary", [](const J& a, const J&, J& r) { Kernels::unary(a, 0.1, 0.3, -1.7, r); }},
      {"binary", [](const J& a, const J& b, J& r) { Kernels::binary(a, b, 0.2, 0.4, -0.6, 1.1, -0.9, 0.7, r); }},
  };
  std::vector<std::pair<std::string, J>> out;
  for (const auto& [name, op] : ops) {
    J r;
    op(f, g, r);
    out.emplace_back(name, r);
    J aliased = f;
    op(aliased, g, aliased);
    out.emplace_back(name + ", over its first argument", aliased);
  }
  return out;
}

// The closed forms, on whole matrices: phi(f, g) has the Hessian
// phi_f f.h + phi_g g.h + phi_ff f.v f.v^T + phi_fg (f.v g.v^T + g.v f.v^T) + phi_gg g.v g.v^T.
template <int N>
Full<N> closedFormHessian(const std::string& name, const HessianJet<N>& f, const HessianJet<N>& g) {
  const Full<N> F = f.hessian(), G = g.hessian();
  const Full<N> ff = f.v * f.v.transpose(), gg = g.v * g.v.transpose();
  const Full<N> fg = f.v * g.v.transpose() + g.v * f.v.transpose();
  const std::string op = name.substr(0, name.find(','));
  if (op == "constant") return Full<N>::Zero();
  if (op == "copy") return F;
  if (op == "add") return F + G;
  if (op == "subtract") return F - G;
  if (op == "scale") return -0.75 * F;
  if (op == "product") return f.a * G + g.a * F + fg;
  if (op == "quotient") {  // f / g: phi_f = 1/g, phi_g = -f/g^2, phi_ff = 0, phi_fg = -1/g^2, phi_gg = 2f/g^3
    const double x = f.a, y = g.a;
    return F / y - x / (y * y) * G - fg / (y * y) + 2.0 * x / (y * y * y) * gg;
  }
  if (op == "unary") return 0.3 * F - 1.7 * ff;
  return 0.4 * F - 0.6 * G + 1.1 * ff - 0.9 * fg + 0.7 * gg;  // binary
}

TYPED_TEST(HessianJetKernelsOfWidth, MatchTheirClosedForms) {
  constexpr int N = TypeParam::value;
  std::mt19937 rng(N);
  const HessianJet<N> f = randomJet<N>(rng), g = randomJet<N>(rng);
  for (const auto& [name, r] : results<N, internal::HessianJetKernelsFor<N>>(f, g)) {
    const Full<N> expected = closedFormHessian<N>(name, f, g);
    const double scale = 1.0 + expected.cwiseAbs().maxCoeff();
    EXPECT_LE((r.hessian() - expected).cwiseAbs().maxCoeff(), 1e-13 * scale) << name << ", N = " << N;
    EXPECT_TRUE(r.hessian().allFinite()) << name << ": read the upper triangle";
  }
}

// The widths the core library compiles (internal::compiledOnce), both ends and between.
template <typename T>
class CompiledHessianJetKernelsOfWidth : public ::testing::Test {};
using CompiledWidths = ::testing::Types<Width<1>, Width<5>, Width<12>, Width<18>, Width<24>>;
TYPED_TEST_SUITE(CompiledHessianJetKernelsOfWidth, CompiledWidths);

TYPED_TEST(CompiledHessianJetKernelsOfWidth, GiveTheRunTimeLoopsBits) {
  constexpr int N = TypeParam::value;
  static_assert(internal::compiledOnce(N));
  std::mt19937 rng(100 + N);
  const HessianJet<N> f = randomJet<N>(rng), g = randomJet<N>(rng);
  const auto compiled = results<N, internal::CompiledHessianJetKernels<N>>(f, g);
  const auto looped = results<N, internal::HessianJetKernels<N, false>>(f, g);
  ASSERT_EQ(compiled.size(), looped.size());
  for (std::size_t k = 0; k < compiled.size(); ++k) {
    const auto& [name, r] = compiled[k];
    const HessianJet<N>& s = looped[k].second;
    EXPECT_TRUE(r.hessian() == s.hessian() && r.v == s.v && r.a == s.a) << name << ", N = " << N;
  }
}

}  // namespace
}  // namespace coopt
