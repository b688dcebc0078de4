// coopt/active_arguments.h: which arguments a templated vector function really depends on,
// found once, so that its derivatives can be taken over those arguments only.
//
// Forward-mode derivatives cost in proportion to the number of seeded directions (a Jet's
// width; a HessianJet's square of it). A mass matrix H(q, p) that ignores the position of
// the base, or bias forces that ignore its velocity, waste most of a full-width Jet. The
// adapters (manipulator_plant.h) therefore detect each function's active arguments at
// construction and seed only those, in a Jet whose width is rounded up to a multiple of 4
// (withPaddedWidth) so that Eigen's fixed-size vectorisation applies and only a few widths
// are compiled.
//
//   auto fn = [&](const auto* args) { ... return matrix; };    // any templated function
//   const ActiveArguments<9> active = detectActiveArguments<9>(fn);
//   withPaddedWidth<9>(active.count, [&](auto width) { constexpr int W = width(); ... });
//
// Pitfalls:
//  1. Detection evaluates exact Jet derivatives at a few fixed pseudo-random points and
//     keeps every argument whose derivative is non-zero (or not finite) at any of them. A
//     dependence that a branch switches on only elsewhere (if (q > 2) ...) is missed: a
//     function with such branches must not be used with an adapter that detects.
//  2. The points are in [-1.7, 1.7] and avoid 0; a function that is undefined there for
//     every argument (log of a negative mass, say) is taken to depend on everything,
//     which is correct but slower.
#pragma once

#include <array>
#include <cmath>
#include <random>
#include <type_traits>

#include <ceres/jet.h>

namespace coopt {

/// The positions of the arguments a function depends on: index[0 .. count).
template <int kArgs>
struct ActiveArguments {
  std::array<int, kArgs> index{};
  int count = 0;
};

/// Smallest multiple of 4 that holds count directions (at least 4).
constexpr int paddedWidth(int count) { return count <= 4 ? 4 : 4 * ((count + 3) / 4); }

/// fn(args) for args of kArgs ceres::Jet<double, kArgs>, returning an Eigen matrix of
/// them; see pitfalls 1 and 2.
template <int kArgs, typename Fn>
ActiveArguments<kArgs> detectActiveArguments(const Fn& fn) {
  using Jet = ceres::Jet<double, kArgs>;
  std::array<bool, kArgs> depends{};
  std::mt19937 rng(20261215);
  std::uniform_real_distribution<double> magnitude(0.3, 1.7);
  for (int point = 0; point < 3; ++point) {
    std::array<Jet, kArgs> args;
    for (int i = 0; i < kArgs; ++i)
      args[i] = Jet((rng() % 2 == 0 ? 1.0 : -1.0) * magnitude(rng), i);
    const auto out = fn(args.data());
    for (int r = 0; r < out.size(); ++r)
      for (int i = 0; i < kArgs; ++i)
        if (out(r).v(i) != 0.0) depends[i] = true;  // NaN compares unequal: kept
  }
  ActiveArguments<kArgs> active;
  for (int i = 0; i < kArgs; ++i)
    if (depends[i]) active.index[active.count++] = i;
  return active;
}

/// Calls f(std::integral_constant<int, W>()) with W = paddedWidth(count), for a count in
/// [1, kMax]: one instantiation of f per multiple of 4 up to paddedWidth(kMax).
template <int kMax, int W = 4, typename F>
void withPaddedWidth(int count, F&& f) {
  if constexpr (W >= paddedWidth(kMax)) {
    f(std::integral_constant<int, W>());
  } else {
    if (count <= W)
      f(std::integral_constant<int, W>());
    else
      withPaddedWidth<kMax, W + 4>(count, f);
  }
}

}  // namespace coopt
