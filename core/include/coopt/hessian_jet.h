// coopt/hessian_jet.h: a second-order forward-mode automatic-differentiation scalar.
//
// WHY IT EXISTS. The exact Hessian of the Lagrangian needs second derivatives of the
// plant and costs. ceres::Jet (Ceres 2.1) is first order only, and the usual trick of
// nesting it, Jet<Jet<double, N>, N>, does not compile with our plants: `2.0 * jet` has no
// overload for the inner scalar, and Eigen's `Scalar(0)` (setZero, LLT) cannot construct
// a nested Jet. HessianJet<N> carries the value, gradient and full Hessian of one
// quantity with respect to N inputs, and works wherever ceres::Jet does in our functors:
// it has every operator and function ceres::Jet (Ceres 2.1) has, bar the deprecated
// IsFinite, IsNaN, IsNormal and IsInfinite.
//
//   HessianJet<2> x(1.5, 0), y(-0.5, 1);        // the variables z_0 = 1.5, z_1 = -0.5
//   HessianJet<2> f = sin(x * y) / (1.0 + x * x);
//   // f.a = f(z), f.v = grad f(z), f.hessian() = the 2 x 2 Hessian of f at z.
//
// Every operation applies the second-order chain rule: for f -> phi(f),
//   a = phi(f.a),  v = phi'(f.a) f.v,  h = phi'(f.a) f.h + phi''(f.a) f.v f.v^T,
// and for two arguments the product rule's cross terms f.v g.v^T + g.v f.v^T. The Hessian
// is symmetric, so only its lower triangle is computed and kept, in h: the operations
// neither write nor read h's upper triangle, which is left unspecified.
//
// Pitfalls:
//  1. The constructor from double is explicit (as ceres::Jet's): write T(0.0), not
//     `T x = 0.0;`; the double-HessianJet overloads handle constants.
//  2. Call the functions unqualified (sin(x), as Eigen and our functors do): they are
//     hidden friends, found by argument-dependent lookup only; coopt::sin(x) and
//     std::sin(x) do not compile.
//  3. Size: a HessianJet<N> holds N^2 + N + 1 doubles, 2.7 KB for N = 18, and never
//     allocates. A functor's 6 x 6 matrix of them and its LLT take a few hundred KB of
//     STACK: call it on a thread with a normal (MB-sized) stack.
//  4. Cost grows as N^2 per operation (a Jacobian's as N): the bat plant's Hessian
//     (N = 18) costs about 5 of its Jacobians (25.2 against 5.0 us, benchmarks/README.md).
//  5. Non-smooth functions give the derivatives of the branch taken, also on the kink or
//     jump itself: abs (zero second derivative, also at 0; slope sign(f.a), so -1 at -0),
//     comparisons and branches; floor and ceil (zero derivatives); fmax, fmin (at a tie
//     fmax returns its second argument, fmin its first, as ceres::Jet); fdim (zero at a
//     tie); copysign(f, g) (g's derivatives are dropped, also at g = 0, where
//     ceres::Jet returns inf or NaN).
//  6. pow(f, g) with a HessianJet exponent goes through log(f.a): it needs f.a > 0.
//     pow(s, g) with a double base needs s > 0, or s = 0 with g.a > 0 (a zero jet); a
//     negative s gives NaN derivatives.
//  7. Eigen mixes HessianJets only with HessianJets (no ScalarBinaryOpTraits): a double
//     matrix times a HessianJet matrix does not compile. The plants need no such mix.
//  8. isfinite, isnan and isinf look at every part kept (a NaN in one derivative is a NaN);
//     ceres::Jet's look at the value only. isnormal, fpclassify, signbit and the quiet
//     comparisons (isless, ..., isunordered) look at the value only, as ceres::Jet's:
//     zero derivatives are normal.
//  9. Derivatives are infinite or NaN where phi' is: sqrt and cbrt at 0, log at 0, asin
//     and acos at +-1, hypot at the origin. lerp and midpoint exist in C++20 only (as
//     ceres::Jet's); BesselJ0, J1 and Jn use POSIX jn.
// 10. h holds the lower triangle only (row >= column): read the Hessian with hessian(), or
//     h's lower triangle, never h whole; set h whole (j.h = M) or its lower triangle.
#pragma once

#include <cmath>
#include <limits>
#include <numeric>  // std::midpoint (C++20)
#include <ostream>

#include <Eigen/Core>

#include "coopt/hessian_jet_kernels.h"

namespace coopt {

/// m's upper triangle set from its lower one: a symmetric matrix from the lower triangle
/// HessianJet::h keeps (or a sum of them).
template <typename Derived>
void fillUpperFromLower(Eigen::MatrixBase<Derived>& m) {
  for (Eigen::Index j = 1; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < j; ++i) m(i, j) = m(j, i);
}
template <typename Derived>
void fillUpperFromLower(Eigen::MatrixBase<Derived>&& m) {
  fillUpperFromLower(m);
}

template <int N>
struct HessianJet {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  double a;
  Vector v;
  Matrix h;  ///< the Hessian's lower triangle (row >= column); the rest is unspecified

  /// The Hessian whole: h's lower triangle mirrored.
  Matrix hessian() const {
    Matrix full;
    for (int j = 0; j < N; ++j) low(full, j) = low(h, j);
    fillUpperFromLower(full);
    return full;
  }

  // Zeroing and copies touch the kept triangle only: a whole-matrix Zero() became a
  // `rep stos` per jet (the plants construct many zero jets), and a whole copy moves 1.8
  // times the data, half of it unspecified.
  HessianJet() : HessianJet(0.0) {}
  explicit HessianJet(double value) { Kernels::constant(value, *this); }
  HessianJet(const HessianJet& g) { Kernels::copy(g, *this); }
  HessianJet& operator=(const HessianJet& g) {
    Kernels::copy(g, *this);
    return *this;
  }
  /// The variable z_k = value: gradient e_k, Hessian zero.
  HessianJet(double value, int k) : HessianJet(value) { v(k) = 1.0; }

  HessianJet& operator+=(const HessianJet& g) { Kernels::add(*this, g, *this); return *this; }
  HessianJet& operator-=(const HessianJet& g) { Kernels::subtract(*this, g, *this); return *this; }
  // The kernels (hessian_jet_kernels.h) write the result's lower triangle, then its
  // gradient, then its value, so it may alias either argument (x *= x is correct).
  HessianJet& operator*=(const HessianJet& g) { Kernels::product(*this, g, *this); return *this; }
  HessianJet& operator/=(const HessianJet& g) { Kernels::quotient(*this, g, *this); return *this; }
  HessianJet& operator+=(double s) { a += s; return *this; }
  HessianJet& operator-=(double s) { a -= s; return *this; }
  HessianJet& operator*=(double s) { Kernels::scale(*this, s, a * s, *this); return *this; }
  HessianJet& operator/=(double s) { Kernels::scale(*this, 1.0 / s, a / s, *this); return *this; }

  // The operators and functions are hidden friends: found by argument-dependent lookup
  // (as Eigen's `using std::sqrt; sqrt(x)` and our functors need), never by a qualified
  // coopt::sin, and kept out of every other overload set.
  friend HessianJet operator+(const HessianJet& f) { return f; }
  friend HessianJet operator-(const HessianJet& f) { return linear(f, -f.a, -1.0); }
  friend HessianJet operator+(const HessianJet& f, const HessianJet& g) {
    HessianJet r{NoInit()};
    Kernels::add(f, g, r);
    return r;
  }
  friend HessianJet operator-(const HessianJet& f, const HessianJet& g) {
    HessianJet r{NoInit()};
    Kernels::subtract(f, g, r);
    return r;
  }
  friend HessianJet operator*(const HessianJet& f, const HessianJet& g) {
    HessianJet r{NoInit()};
    Kernels::product(f, g, r);
    return r;
  }
  friend HessianJet operator/(const HessianJet& f, const HessianJet& g) {
    HessianJet r{NoInit()};
    Kernels::quotient(f, g, r);
    return r;
  }
  friend HessianJet operator+(const HessianJet& f, double s) { return shifted(f, f.a + s); }
  friend HessianJet operator+(double s, const HessianJet& f) { return shifted(f, s + f.a); }
  friend HessianJet operator-(const HessianJet& f, double s) { return shifted(f, f.a - s); }
  friend HessianJet operator-(double s, const HessianJet& f) { return linear(f, s - f.a, -1.0); }
  friend HessianJet operator*(const HessianJet& f, double s) { return linear(f, f.a * s, s); }
  friend HessianJet operator*(double s, const HessianJet& f) { return linear(f, s * f.a, s); }
  friend HessianJet operator/(const HessianJet& f, double s) { return linear(f, f.a / s, 1.0 / s); }
  friend HessianJet operator/(double s, const HessianJet& g) {  // phi(g) = s / g
    const double q = s / g.a, inv = 1.0 / g.a;
    return unary(g, q, -q * inv, 2.0 * q * inv * inv);
  }

  // Comparisons look at the value only, as ceres::Jet's do.
#define COOPT_HESSIAN_JET_COMPARISON(op)                                                  \
  friend bool operator op(const HessianJet& f, const HessianJet& g) { return f.a op g.a; } \
  friend bool operator op(const HessianJet& f, double s) { return f.a op s; }              \
  friend bool operator op(double s, const HessianJet& g) { return s op g.a; }
  COOPT_HESSIAN_JET_COMPARISON(<)
  COOPT_HESSIAN_JET_COMPARISON(>)
  COOPT_HESSIAN_JET_COMPARISON(<=)
  COOPT_HESSIAN_JET_COMPARISON(>=)
  COOPT_HESSIAN_JET_COMPARISON(==)
  COOPT_HESSIAN_JET_COMPARISON(!=)
#undef COOPT_HESSIAN_JET_COMPARISON
  // The quiet comparisons too; they raise no floating-point exception on a NaN.
#define COOPT_HESSIAN_JET_QUIET_COMPARISON(name)                                               \
  friend bool name(const HessianJet& f, const HessianJet& g) { return std::name(f.a, g.a); } \
  friend bool name(const HessianJet& f, double s) { return std::name(f.a, s); }              \
  friend bool name(double s, const HessianJet& g) { return std::name(s, g.a); }
  COOPT_HESSIAN_JET_QUIET_COMPARISON(isless)
  COOPT_HESSIAN_JET_QUIET_COMPARISON(isgreater)
  COOPT_HESSIAN_JET_QUIET_COMPARISON(islessequal)
  COOPT_HESSIAN_JET_QUIET_COMPARISON(isgreaterequal)
  COOPT_HESSIAN_JET_QUIET_COMPARISON(islessgreater)
  COOPT_HESSIAN_JET_QUIET_COMPARISON(isunordered)
#undef COOPT_HESSIAN_JET_QUIET_COMPARISON

  // Elementary functions: unary(f, phi, phi', phi'') at f.a.
  friend HessianJet sin(const HessianJet& f) {
    const double s = std::sin(f.a);
    return unary(f, s, std::cos(f.a), -s);
  }
  friend HessianJet cos(const HessianJet& f) {
    const double c = std::cos(f.a);
    return unary(f, c, -std::sin(f.a), -c);
  }
  friend HessianJet tan(const HessianJet& f) {
    const double t = std::tan(f.a), d1 = 1.0 + t * t;
    return unary(f, t, d1, 2.0 * t * d1);
  }
  friend HessianJet asin(const HessianJet& f) {
    const double d1 = 1.0 / std::sqrt(1.0 - f.a * f.a);
    return unary(f, std::asin(f.a), d1, f.a * d1 * d1 * d1);
  }
  friend HessianJet acos(const HessianJet& f) {
    const double d1 = -1.0 / std::sqrt(1.0 - f.a * f.a);
    return unary(f, std::acos(f.a), d1, f.a * d1 * d1 * d1);
  }
  friend HessianJet atan(const HessianJet& f) {
    const double d1 = 1.0 / (1.0 + f.a * f.a);
    return unary(f, std::atan(f.a), d1, -2.0 * f.a * d1 * d1);
  }
  friend HessianJet sinh(const HessianJet& f) {
    const double s = std::sinh(f.a);
    return unary(f, s, std::cosh(f.a), s);
  }
  friend HessianJet cosh(const HessianJet& f) {
    const double c = std::cosh(f.a);
    return unary(f, c, std::sinh(f.a), c);
  }
  friend HessianJet tanh(const HessianJet& f) {
    const double t = std::tanh(f.a), d1 = 1.0 - t * t;
    return unary(f, t, d1, -2.0 * t * d1);
  }
  friend HessianJet exp(const HessianJet& f) {
    const double e = std::exp(f.a);
    return unary(f, e, e, e);
  }
  friend HessianJet log(const HessianJet& f) {
    const double inv = 1.0 / f.a;
    return unary(f, std::log(f.a), inv, -inv * inv);
  }
  friend HessianJet sqrt(const HessianJet& f) {
    const double s = std::sqrt(f.a), d1 = 0.5 / s;
    return unary(f, s, d1, -d1 * d1 / s);
  }
  friend HessianJet exp2(const HessianJet& f) {
    const double e = std::exp2(f.a), l = std::log(2.0);
    return unary(f, e, e * l, e * l * l);
  }
  friend HessianJet expm1(const HessianJet& f) {  // phi' = exp, not expm1 + 1: exact for f << 0
    const double e = std::exp(f.a);
    return unary(f, std::expm1(f.a), e, e);
  }
  friend HessianJet log1p(const HessianJet& f) {
    const double inv = 1.0 / (1.0 + f.a);
    return unary(f, std::log1p(f.a), inv, -inv * inv);
  }
  friend HessianJet log2(const HessianJet& f) {
    const double d1 = 1.0 / (f.a * std::log(2.0));
    return unary(f, std::log2(f.a), d1, -d1 / f.a);
  }
  friend HessianJet log10(const HessianJet& f) {
    const double d1 = 1.0 / (f.a * std::log(10.0));
    return unary(f, std::log10(f.a), d1, -d1 / f.a);
  }
  friend HessianJet cbrt(const HessianJet& f) {  // phi'' = -2 phi' / (3 f): fine for f.a < 0
    const double c = std::cbrt(f.a), d1 = 1.0 / (3.0 * c * c);
    return unary(f, c, d1, -2.0 * d1 / (3.0 * f.a));
  }
  friend HessianJet erf(const HessianJet& f) {  // phi' = 2 exp(-f^2) / sqrt(pi)
    const double d1 = 2.0 / std::sqrt(std::acos(-1.0)) * std::exp(-f.a * f.a);
    return unary(f, std::erf(f.a), d1, -2.0 * f.a * d1);
  }
  friend HessianJet erfc(const HessianJet& f) {  // 1 - erf: the value stays accurate for f.a >> 1
    const double d1 = -2.0 / std::sqrt(std::acos(-1.0)) * std::exp(-f.a * f.a);
    return unary(f, std::erfc(f.a), d1, -2.0 * f.a * d1);
  }
  // std::norm of a real number is its square (not a norm).
  friend HessianJet norm(const HessianJet& f) { return unary(f, f.a * f.a, 2.0 * f.a, 2.0); }
  // Piecewise constant: zero derivatives, also at the jumps (pitfall 5).
  friend HessianJet floor(const HessianJet& f) { return HessianJet(std::floor(f.a)); }
  friend HessianJet ceil(const HessianJet& f) { return HessianJet(std::ceil(f.a)); }
  // Bessel functions of the first kind: J_n' = (J_{n-1} - J_{n+1}) / 2 twice gives
  // J_n'' = (J_{n-2} - 2 J_n + J_{n+2}) / 4, valid for every integer n (J_{-n} = (-1)^n J_n).
  friend HessianJet BesselJn(int n, const HessianJet& f) {
    const double j = ::jn(n, f.a);
    return unary(f, j, 0.5 * (::jn(n - 1, f.a) - ::jn(n + 1, f.a)),
                 0.25 * (::jn(n - 2, f.a) - 2.0 * j + ::jn(n + 2, f.a)));
  }
  friend HessianJet BesselJ0(const HessianJet& f) { return BesselJn(0, f); }  // jn(0, .) is j0
  friend HessianJet BesselJ1(const HessianJet& f) { return BesselJn(1, f); }
  friend HessianJet abs(const HessianJet& f) {
    return linear(f, std::abs(f.a), std::copysign(1.0, f.a));
  }
  friend HessianJet fabs(const HessianJet& f) { return abs(f); }
  friend HessianJet pow(const HessianJet& f, double b) {
    // Guarded so that b = 0 or 1 at f.a = 0 gives 0, not 0 * inf.
    const double d1 = b == 0.0 ? 0.0 : b * std::pow(f.a, b - 1.0);
    const double d2 = b == 0.0 || b == 1.0 ? 0.0 : b * (b - 1.0) * std::pow(f.a, b - 2.0);
    return unary(f, std::pow(f.a, b), d1, d2);
  }
  friend HessianJet pow(double s, const HessianJet& g) {  // exp(g log s): s > 0
    if (s == 0.0 && g.a > 0.0) return HessianJet(0.0);     // 0^g = 0 for all g > 0
    const double p = std::pow(s, g.a), l = std::log(s);
    return unary(g, p, p * l, p * l * l);
  }
  // Two arguments: binary(f, g, phi, phi_f, phi_g, phi_ff, phi_fg, phi_gg).
  friend HessianJet pow(const HessianJet& f, const HessianJet& g) {  // exp(g log f): f.a > 0
    const double p = std::pow(f.a, g.a), l = std::log(f.a), pf = p / f.a;
    return binary(f, g, p, g.a * pf, p * l, g.a * (g.a - 1.0) * pf / f.a,
                  pf * (1.0 + g.a * l), p * l * l);
  }
  friend HessianJet atan2(const HessianJet& y, const HessianJet& x) {
    const double r2 = x.a * x.a + y.a * y.a, c = 1.0 / (r2 * r2);
    return binary(y, x, std::atan2(y.a, x.a), x.a / r2, -y.a / r2, -2.0 * x.a * y.a * c,
                  (y.a * y.a - x.a * x.a) * c, 2.0 * x.a * y.a * c);
  }
  friend HessianJet hypot(const HessianJet& x, const HessianJet& y) {
    const double n = std::hypot(x.a, y.a), c = 1.0 / (n * n * n);
    return binary(x, y, n, x.a / n, y.a / n, y.a * y.a * c, -x.a * y.a * c, x.a * x.a * c);
  }

  // Three arguments. hypot's Hessian in (x, y, z) is (I - u u^T) / n, u = (x, y, z) / n.
  friend HessianJet hypot(const HessianJet& x, const HessianJet& y, const HessianJet& z) {
    const double n = std::hypot(x.a, y.a, z.a), inv = 1.0 / n;
    HessianJet r{NoInit()};
    r.v = (x.a * x.v + y.a * y.v + z.a * z.v) * inv;
    for (int j = 0; j < N; ++j)
      low(r.h, j) = (x.a * low(x.h, j) + y.a * low(y.h, j) + z.a * low(z.h, j) + low(x.v, j) * x.v(j) +
                     low(y.v, j) * y.v(j) + low(z.v, j) * z.v(j) - low(r.v, j) * r.v(j)) * inv;
    r.a = n;
    return r;
  }
  friend HessianJet fma(const HessianJet& x, const HessianJet& y, const HessianJet& z) {
    HessianJet r{NoInit()};
    Kernels::product(x, y, r);
    Kernels::add(r, z, r);
    r.a = std::fma(x.a, y.a, z.a);  // x y + z rounded once
    return r;
  }
#ifdef __cpp_lib_interpolate
  friend HessianJet lerp(const HessianJet& a, const HessianJet& b, const HessianJet& t) {
    HessianJet r = a + t * (b - a);  // bilinear: cross terms in (a, t) and (b, t) only
    r.a = std::lerp(a.a, b.a, t.a);  // exact at t = 0 and 1, monotonic
    return r;
  }
  friend HessianJet midpoint(const HessianJet& a, const HessianJet& b) {
    HessianJet r = 0.5 * (a + b);
    r.a = std::midpoint(a.a, b.a);  // no overflow for huge a.a, b.a
    return r;
  }
#endif

  // copysign(f, g) = sign(g) |f|: abs's derivatives times sign(g); g's are dropped (pitfall 5).
  friend HessianJet copysign(const HessianJet& f, const HessianJet& g) {
    return linear(f, std::copysign(f.a, g.a), std::copysign(1.0, f.a) * std::copysign(1.0, g.a));
  }
  // A NaN value is missing data: the other argument is returned (as std::fmax). Ties:
  // fmax returns g, fmin f (as ceres::Jet).
  friend HessianJet fmax(const HessianJet& f, const HessianJet& g) {
    return std::isnan(g.a) || f.a > g.a ? f : g;
  }
  friend HessianJet fmin(const HessianJet& f, const HessianJet& g) {
    return std::isnan(f.a) || g.a < f.a ? g : f;
  }
  // fdim(f, g) = f - g if f > g, else 0 (also at a tie); NaN if either value is NaN.
  friend HessianJet fdim(const HessianJet& f, const HessianJet& g) {
    return f.a > g.a ? f - g : HessianJet(std::isunordered(f.a, g.a) ? std::nan("") : 0.0);
  }
  friend HessianJet fmax(const HessianJet& f, double s) { return fmax(f, HessianJet(s)); }
  friend HessianJet fmax(double s, const HessianJet& g) { return fmax(HessianJet(s), g); }
  friend HessianJet fmin(const HessianJet& f, double s) { return fmin(f, HessianJet(s)); }
  friend HessianJet fmin(double s, const HessianJet& g) { return fmin(HessianJet(s), g); }
  friend HessianJet fdim(const HessianJet& f, double s) { return fdim(f, HessianJet(s)); }
  friend HessianJet fdim(double s, const HessianJet& g) { return fdim(HessianJet(s), g); }

  // Classification looks at every part: a NaN in one derivative is a NaN.
  friend bool isfinite(const HessianJet& f) {
    return std::isfinite(f.a) && f.v.allFinite() && !anyLower(f.h, [](double x) { return !std::isfinite(x); });
  }
  friend bool isnan(const HessianJet& f) {
    return std::isnan(f.a) || f.v.hasNaN() || anyLower(f.h, [](double x) { return std::isnan(x); });
  }
  friend bool isinf(const HessianJet& f) {
    return std::isinf(f.a) || f.v.array().isInf().any() || anyLower(f.h, [](double x) { return std::isinf(x); });
  }
  // The value only (pitfall 8).
  friend bool isnormal(const HessianJet& f) { return std::isnormal(f.a); }
  friend int fpclassify(const HessianJet& f) { return std::fpclassify(f.a); }
  friend bool signbit(const HessianJet& f) { return std::signbit(f.a); }
  friend std::ostream& operator<<(std::ostream& os, const HessianJet& f) {
    return os << "[" << f.a << " ; " << f.v.transpose() << "]";
  }

 private:
  // For results that overwrite every member: skips zeroing 8 (N^2 + N + 1) bytes, which
  // was a quarter of the bat plant's Hessian time.
  struct NoInit {};
  explicit HessianJet(NoInit) {}

  using Kernels = internal::HessianJetKernelsFor<N>;
  template <typename M>
  static auto low(M& m, int j) { return internal::lowerPart<N>(m, j); }

  template <typename Pred>
  static bool anyLower(const Matrix& m, const Pred& pred) {
    for (int j = 0; j < N; ++j)
      for (int i = j; i < N; ++i)
        if (pred(m(i, j))) return true;
    return false;
  }

  // phi linear in f (phi'' = 0): no outer product to form.
  static HessianJet linear(const HessianJet& f, double value, double d1) {
    HessianJet r{NoInit()};
    Kernels::scale(f, d1, value, r);
    return r;
  }
  static HessianJet shifted(const HessianJet& f, double value) {
    HessianJet r{NoInit()};
    Kernels::copy(f, r);
    r.a = value;
    return r;
  }
  static HessianJet unary(const HessianJet& f, double value, double d1, double d2) {
    HessianJet r{NoInit()};
    Kernels::unary(f, value, d1, d2, r);
    return r;
  }
  static HessianJet binary(const HessianJet& f, const HessianJet& g, double value, double df,
                           double dg, double dff, double dfg, double dgg) {
    HessianJet r{NoInit()};
    Kernels::binary(f, g, value, df, dg, dff, dfg, dgg, r);
    return r;
  }
};

}  // namespace coopt

// What Eigen's decompositions ask of a scalar (LLT, LDLT, PartialPivLU, inverse).
namespace Eigen {
template <int N>
struct NumTraits<coopt::HessianJet<N>> {
  // Real is the jet, not double: LLT stores sqrt(RealScalar(diagonal)) back into the
  // matrix, so a double Real would drop the pivots' derivatives.
  using Real = coopt::HessianJet<N>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,  // Eigen must construct elements, not memcpy into them
    ReadCost = 1,
    AddCost = N * N + N + 1,    // in doubles: Eigen's unrolling limits use these
    MulCost = 4 * N * N + 3 * N + 1,
  };
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }  // Eigen's value for double
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static Real infinity() { return Real(std::numeric_limits<double>::infinity()); }
  static Real quiet_NaN() { return Real(std::numeric_limits<double>::quiet_NaN()); }
  static int digits10() { return std::numeric_limits<double>::digits10; }
  static int digits() { return std::numeric_limits<double>::digits; }
};
}  // namespace Eigen

// LDLT's solve takes its zero-pivot threshold from std::numeric_limits<Scalar>::min().
namespace std {
template <int N>
class numeric_limits<coopt::HessianJet<N>> : public numeric_limits<double> {
  using J = coopt::HessianJet<N>;

 public:
  static J min() noexcept { return J(numeric_limits<double>::min()); }
  static J max() noexcept { return J(numeric_limits<double>::max()); }
  static J lowest() noexcept { return J(numeric_limits<double>::lowest()); }
  static J epsilon() noexcept { return J(numeric_limits<double>::epsilon()); }
  static J infinity() noexcept { return J(numeric_limits<double>::infinity()); }
  static J quiet_NaN() noexcept { return J(numeric_limits<double>::quiet_NaN()); }
  static J signaling_NaN() noexcept { return J(numeric_limits<double>::signaling_NaN()); }
  static J round_error() noexcept { return J(numeric_limits<double>::round_error()); }
  static J denorm_min() noexcept { return J(numeric_limits<double>::denorm_min()); }
};
}  // namespace std
