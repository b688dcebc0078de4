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
// Detection evaluates fn once on coopt::DependencyTracer (dependency_tracer.h), which
// records what each output depends on through every operation, so a dependence is found
// whatever point the solve later visits: nothing is sampled.
//
// Pitfall: a function that branches on an argument (if (q > 2), a comparison, isfinite)
// cannot be traced, and is taken to depend on all its arguments: correct, but wider Jets.
// fmax, fmin and abs trace (both sides are taken).
#pragma once

#include <array>
#include <type_traits>

#include "coopt/dependency_tracer.h"

namespace coopt {

/// The positions of the arguments a function depends on: index[0 .. count).
template <int kArgs>
struct ActiveArguments {
  std::array<int, kArgs> index{};
  int count = 0;
};

/// Smallest multiple of 4 that holds count directions (at least 4).
constexpr int paddedWidth(int count) { return count <= 4 ? 4 : 4 * ((count + 3) / 4); }

/// fn(args) for args of kArgs DependencyTracer<kArgs>, returning an Eigen matrix of them:
/// the arguments any of its entries depends on (all of them if fn branches; see the pitfall).
template <int kArgs, typename Fn>
ActiveArguments<kArgs> detectActiveArguments(const Fn& fn) {
  using Tracer = DependencyTracer<kArgs>;
  std::bitset<kArgs> depends;
  try {
    std::array<Tracer, kArgs> args;
    for (int i = 0; i < kArgs; ++i) args[i] = Tracer::input(i);
    const auto out = fn(args.data());
    for (Eigen::Index r = 0; r < out.size(); ++r) depends |= out(r).first;
  } catch (const BranchOnTracedValue&) {
    depends.set();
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
