// coopt/hessian_jet_kernels.h: the loops inside HessianJet's operations (hessian_jet.h).
//
// Each kernel writes one result jet r from one or two jets: the lower triangle of r.h
// column by column (from the diagonal down), then r.v, then r.a. It reads column j of the
// arguments' h only to write column j of r.h, so r may alias an argument (x *= x).
//
// WHY TWO VERSIONS. The loop over the columns runs either at run time or unrolled at
// compile time, where every column's loop has fixed bounds and the compiler emits straight
// packet code (the bat plant's Hessian: 7.3 us instead of 10.1). But unrolled kernels,
// compiled in every translation unit for every width a plant's passes use, doubled a
// plant's compile time. So they are compiled once, in the core library, for the widths 1
// to 24 (compiledOnce()), and a plant's translation unit only calls them; wider jets run
// the loops at run time, inline.
#pragma once

#include <type_traits>
#include <utility>

#include <Eigen/Core>

namespace coopt {

template <int N>
struct HessianJet;

namespace internal {

/// Whether HessianJet<N>'s kernels are the unrolled ones compiled in the core library.
constexpr bool compiledOnce(int n) { return n >= 1 && n <= 24; }

/// Column j of an N x N matrix from its diagonal down (the part of HessianJet::h that is
/// kept), or rows j.. of an N-vector.
template <int N, typename M>
auto lowerPart(M& m, int j) {
  if constexpr (N == 1)  // all of it, fixed-size: GCC 12 sees packets past a 1-long tail
    return m.template topLeftCorner<1, 1>();
  else if constexpr (M::ColsAtCompileTime == 1)
    return m.tail(N - j);
  else
    return m.col(j).tail(N - j);
}

template <typename F, int... J>
void forEachColumnOf(F& f, std::integer_sequence<int, J...>) {
  (f(std::integral_constant<int, J>()), ...);
}

/// f(j) for the columns j = 0 .. N-1: an int in a loop, or each a std::integral_constant.
template <int N, bool kUnrolled, typename F>
void forEachColumn(F&& f) {
  if constexpr (kUnrolled)
    forEachColumnOf(f, std::make_integer_sequence<int, N>());
  else
    for (int j = 0; j < N; ++j) f(j);
}

/// The kernels, written once for both kinds of column loop. Each writes column j of r.h
/// entry by entry over raw pointers: with j a compile-time constant the loop's bounds are
/// too, and the compiler vectorises and unrolls it without an Eigen expression type per
/// column and width (as Eigen segments, the widths 4, 8, ..., 24 alone took 147 s to compile).
template <int N, bool kUnrolled>
struct HessianJetKernels {
  using Jet = HessianJet<N>;
  template <typename F>
  static void columns(F&& f) { forEachColumn<N, kUnrolled>(f); }
  template <typename M, typename J>
  static auto* column(M& m, J j) { return m.data() + int(j) * N; }
  /// r.h(i, j) = entry(i) for the rows i >= j. entry(i) reads the arguments' entries i
  /// only, so writing out[i] can change no later entry(k), even with r an argument: the
  /// pragma says so, and spares the compiler's run-time overlap checks, a fifth of the
  /// product's instructions.
  template <typename J, typename Entry>
  static void setColumn(Jet& r, J j, const Entry& entry) {
    double* out = column(r.h, j);
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC ivdep
#endif
    for (int i = int(j); i < N; ++i) out[i] = entry(i);
  }

  /// r = the constant value (zero derivatives).
  static void constant(double value, Jet& r) {
    columns([&](auto j) { setColumn(r, j, [](int) { return 0.0; }); });
    r.v.setZero();
    r.a = value;
  }
  static void copy(const Jet& f, Jet& r) {
    columns([&](auto j) {
      const double* fh = column(f.h, j);
      setColumn(r, j, [&](int i) { return fh[i]; });
    });
    r.v = f.v;
    r.a = f.a;
  }
  static void add(const Jet& f, const Jet& g, Jet& r) {
    columns([&](auto j) {
      const double *fh = column(f.h, j), *gh = column(g.h, j);
      setColumn(r, j, [&](int i) { return fh[i] + gh[i]; });
    });
    r.v = f.v + g.v;
    r.a = f.a + g.a;
  }
  static void subtract(const Jet& f, const Jet& g, Jet& r) {
    columns([&](auto j) {
      const double *fh = column(f.h, j), *gh = column(g.h, j);
      setColumn(r, j, [&](int i) { return fh[i] - gh[i]; });
    });
    r.v = f.v - g.v;
    r.a = f.a - g.a;
  }
  /// phi linear in f, phi' = s: r.h = s f.h, r.v = s f.v, r.a = value.
  static void scale(const Jet& f, double s, double value, Jet& r) {
    columns([&](auto j) {
      const double* fh = column(f.h, j);
      setColumn(r, j, [&](int i) { return s * fh[i]; });
    });
    r.v = s * f.v;
    r.a = value;
  }
  static void product(const Jet& f, const Jet& g, Jet& r) {
    const double fa = f.a, ga = g.a, *fv = f.v.data(), *gv = g.v.data();
    columns([&](auto j) {
      const double fj = fv[int(j)], gj = gv[int(j)], *fh = column(f.h, j), *gh = column(g.h, j);
      setColumn(r, j, [&](int i) { return fa * gh[i] + ga * fh[i] + (fv[i] * gj + gv[i] * fj); });
    });
    r.v = f.a * g.v + g.a * f.v;
    r.a = f.a * g.a;
  }
  // q = f / g directly: f = q g differentiated twice, solved for q's terms.
  static void quotient(const Jet& f, const Jet& g, Jet& q) {
    const double inv = 1.0 / g.a, qa = f.a / g.a, *gv = g.v.data();
    const typename Jet::Vector qv = (f.v - qa * g.v) * inv;
    columns([&](auto j) {
      const double qj = qv(int(j)), gj = gv[int(j)], *fh = column(f.h, j), *gh = column(g.h, j);
      setColumn(q, j, [&](int i) { return (fh[i] - qa * gh[i] - (qv(i) * gj + gv[i] * qj)) * inv; });
    });
    q.v = qv;
    q.a = qa;
  }
  /// r = phi(f), given phi(f.a) = value, phi'(f.a) = d1, phi''(f.a) = d2.
  static void unary(const Jet& f, double value, double d1, double d2, Jet& r) {
    const double* fv = f.v.data();
    columns([&](auto j) {
      const double fj = fv[int(j)], *fh = column(f.h, j);
      setColumn(r, j, [&](int i) { return d1 * fh[i] + d2 * (fv[i] * fj); });
    });
    r.v = d1 * f.v;
    r.a = value;
  }
  /// r = phi(f, g), given phi's value and first and second partial derivatives.
  static void binary(const Jet& f, const Jet& g, double value, double df, double dg, double dff,
                     double dfg, double dgg, Jet& r) {
    const double *fv = f.v.data(), *gv = g.v.data();
    columns([&](auto j) {
      const double fj = fv[int(j)], gj = gv[int(j)], *fh = column(f.h, j), *gh = column(g.h, j);
      setColumn(r, j, [&](int i) {
        return df * fh[i] + dg * gh[i] + dff * (fv[i] * fj) + dgg * (gv[i] * gj) +
               dfg * (fv[i] * gj + gv[i] * fj);
      });
    });
    r.v = df * f.v + dg * g.v;
    r.a = value;
  }
};

/// The unrolled kernels for the widths compiledOnce() lists: declared here, defined and
/// compiled once in the core library (src/hessian_jet_kernels_*.cpp).
template <int N>
struct CompiledHessianJetKernels {
  using Jet = HessianJet<N>;
  static void constant(double value, Jet& r);
  static void copy(const Jet& f, Jet& r);
  static void add(const Jet& f, const Jet& g, Jet& r);
  static void subtract(const Jet& f, const Jet& g, Jet& r);
  static void scale(const Jet& f, double s, double value, Jet& r);
  static void product(const Jet& f, const Jet& g, Jet& r);
  static void quotient(const Jet& f, const Jet& g, Jet& q);
  static void unary(const Jet& f, double value, double d1, double d2, Jet& r);
  static void binary(const Jet& f, const Jet& g, double value, double df, double dg, double dff,
                     double dfg, double dgg, Jet& r);
};

template <int N>
using HessianJetKernelsFor =
    std::conditional_t<compiledOnce(N), CompiledHessianJetKernels<N>, HessianJetKernels<N, false>>;

}  // namespace internal
}  // namespace coopt
