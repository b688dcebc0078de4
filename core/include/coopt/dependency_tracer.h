// coopt/dependency_tracer.h: a scalar that records, instead of a value, which inputs a
// quantity depends on (its possibly non-zero first derivatives) and which pairs of inputs
// its second derivatives may couple. Evaluating a plant's or a cost's templated code on it
// once gives the structural sparsity of its Jacobian and Hessian: proven for every point,
// not found at sample points (where a branch switched off elsewhere would be missed).
//
//   DependencyTracer<2> x = DependencyTracer<2>::input(0), y = DependencyTracer<2>::input(1);
//   DependencyTracer<2> f = sin(x) * y + 3.0 * y;
//   // f.first = {0, 1}; f.second: (0, 0) from sin, (0, 1) and (1, 0) from the product.
//
// The rules, for inputs sets F = f.first, G = g.first and pairs F x G (both orders):
//   f + g, f - g, -f, s * f, f / s, fmax, fmin, fdim   first F u G, no new pairs
//   f * g                                             adds F x G
//   f / g                                             adds F x G and G x G
//   phi(f) for a smooth non-linear phi                adds F x F
//   phi(f, g) non-linear (pow, atan2, hypot)          adds (F u G) x (F u G)
//   abs(f), copysign(f, g)                            those of f (|f|'' = sign f'')
//   floor(f), ceil(f)                                 a constant (zero derivatives)
// Each rule covers both sides of a kink: fmax(f, g) depends on whatever either does, and
// abs(f) is +-f. That is the same as HessianJet (hessian_jet.h) differentiates, so the
// patterns hold for its derivatives, not just for smooth stand-ins.
//
// Pitfalls:
//  1. There are no values, so a comparison (f > 0, f == g, also of constants), isfinite,
//     isnan, signbit or fpclassify cannot be answered: each throws BranchOnTracedValue.
//     An adapter catches it and takes the whole (dense) pattern for that function: always
//     right, never a sampled guess. A plant with `if (x[0] > 2)` thus gets dense blocks;
//     write it with fmax/fmin/abs where it can to keep its sparsity.
//  2. The sets are a superset of the true non-zeros: x - x depends on x here.
//  3. Eigen's own decompositions compare pivots (LLT, LU) and so throw: solve with a mass
//     matrix through coopt::solveSpd (spd_solve.h), which has a tracer overload.
//  4. Like HessianJet, the constructor from double is explicit (T(0.5)); the functions are
//     hidden friends found by argument-dependent lookup (sin(x), not std::sin(x)).
//  5. Size: N bits plus N^2 bits; fine for the tens of inputs a plant has.
#pragma once

#include <array>
#include <bitset>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "coopt/derivative_pattern.h"

namespace coopt {

/// Thrown when traced code asks a question only a value could answer (pitfall 1).
class BranchOnTracedValue : public std::logic_error {
 public:
  BranchOnTracedValue() : std::logic_error("a branch or test on a traced value (dependency_tracer.h)") {}
};

template <int N>
struct DependencyTracer {
  using Set = std::bitset<N>;
  Set first;                  ///< inputs whose first derivative may be non-zero
  std::array<Set, N> second;  ///< second[i][j]: d^2 / dz_i dz_j may be non-zero (symmetric)

  DependencyTracer() = default;  // a constant
  explicit DependencyTracer(double) {}
  /// The input z_k: depends on itself, linearly.
  static DependencyTracer input(int k) {
    DependencyTracer t;
    t.first.set(k);
    return t;
  }

  bool isConstant() const { return first.none(); }

  DependencyTracer& operator+=(const DependencyTracer& g) { return *this = *this + g; }
  DependencyTracer& operator-=(const DependencyTracer& g) { return *this = *this - g; }
  DependencyTracer& operator*=(const DependencyTracer& g) { return *this = *this * g; }
  DependencyTracer& operator/=(const DependencyTracer& g) { return *this = *this / g; }
  DependencyTracer& operator+=(double) { return *this; }
  DependencyTracer& operator-=(double) { return *this; }
  DependencyTracer& operator*=(double) { return *this; }
  DependencyTracer& operator/=(double) { return *this; }

  friend DependencyTracer operator+(const DependencyTracer& f) { return f; }
  friend DependencyTracer operator-(const DependencyTracer& f) { return f; }
  friend DependencyTracer operator+(const DependencyTracer& f, const DependencyTracer& g) { return linear(f, g); }
  friend DependencyTracer operator-(const DependencyTracer& f, const DependencyTracer& g) { return linear(f, g); }
  friend DependencyTracer operator*(const DependencyTracer& f, const DependencyTracer& g) {
    DependencyTracer r = linear(f, g);
    r.couple(f.first, g.first);
    return r;
  }
  friend DependencyTracer operator/(const DependencyTracer& f, const DependencyTracer& g) {
    DependencyTracer r = linear(f, g);
    r.couple(f.first, g.first);
    r.couple(g.first, g.first);
    return r;
  }
  // A double is a constant: it adds no dependence; s / g is non-linear in g.
  friend DependencyTracer operator+(const DependencyTracer& f, double) { return f; }
  friend DependencyTracer operator+(double, const DependencyTracer& f) { return f; }
  friend DependencyTracer operator-(const DependencyTracer& f, double) { return f; }
  friend DependencyTracer operator-(double, const DependencyTracer& f) { return f; }
  friend DependencyTracer operator*(const DependencyTracer& f, double) { return f; }
  friend DependencyTracer operator*(double, const DependencyTracer& f) { return f; }
  friend DependencyTracer operator/(const DependencyTracer& f, double) { return f; }
  friend DependencyTracer operator/(double, const DependencyTracer& g) { return nonlinear(g); }

  // No value, no answer (pitfall 1).
#define COOPT_TRACER_COMPARISON(op)                                                                  \
  friend bool operator op(const DependencyTracer&, const DependencyTracer&) { throw BranchOnTracedValue(); } \
  friend bool operator op(const DependencyTracer&, double) { throw BranchOnTracedValue(); }              \
  friend bool operator op(double, const DependencyTracer&) { throw BranchOnTracedValue(); }
  COOPT_TRACER_COMPARISON(<)
  COOPT_TRACER_COMPARISON(>)
  COOPT_TRACER_COMPARISON(<=)
  COOPT_TRACER_COMPARISON(>=)
  COOPT_TRACER_COMPARISON(==)
  COOPT_TRACER_COMPARISON(!=)
#undef COOPT_TRACER_COMPARISON
#define COOPT_TRACER_QUIET_COMPARISON(name)                                                      \
  friend bool name(const DependencyTracer&, const DependencyTracer&) { throw BranchOnTracedValue(); } \
  friend bool name(const DependencyTracer&, double) { throw BranchOnTracedValue(); }              \
  friend bool name(double, const DependencyTracer&) { throw BranchOnTracedValue(); }
  COOPT_TRACER_QUIET_COMPARISON(isless)
  COOPT_TRACER_QUIET_COMPARISON(isgreater)
  COOPT_TRACER_QUIET_COMPARISON(islessequal)
  COOPT_TRACER_QUIET_COMPARISON(isgreaterequal)
  COOPT_TRACER_QUIET_COMPARISON(islessgreater)
  COOPT_TRACER_QUIET_COMPARISON(isunordered)
#undef COOPT_TRACER_QUIET_COMPARISON
  friend bool isfinite(const DependencyTracer&) { throw BranchOnTracedValue(); }
  friend bool isnan(const DependencyTracer&) { throw BranchOnTracedValue(); }
  friend bool isinf(const DependencyTracer&) { throw BranchOnTracedValue(); }
  friend bool isnormal(const DependencyTracer&) { throw BranchOnTracedValue(); }
  friend bool signbit(const DependencyTracer&) { throw BranchOnTracedValue(); }
  friend int fpclassify(const DependencyTracer&) { throw BranchOnTracedValue(); }

  // Smooth and non-linear in their argument: the second derivative couples all of f's inputs.
#define COOPT_TRACER_NONLINEAR(name) \
  friend DependencyTracer name(const DependencyTracer& f) { return nonlinear(f); }
  COOPT_TRACER_NONLINEAR(sin)
  COOPT_TRACER_NONLINEAR(cos)
  COOPT_TRACER_NONLINEAR(tan)
  COOPT_TRACER_NONLINEAR(asin)
  COOPT_TRACER_NONLINEAR(acos)
  COOPT_TRACER_NONLINEAR(atan)
  COOPT_TRACER_NONLINEAR(sinh)
  COOPT_TRACER_NONLINEAR(cosh)
  COOPT_TRACER_NONLINEAR(tanh)
  COOPT_TRACER_NONLINEAR(exp)
  COOPT_TRACER_NONLINEAR(exp2)
  COOPT_TRACER_NONLINEAR(expm1)
  COOPT_TRACER_NONLINEAR(log)
  COOPT_TRACER_NONLINEAR(log1p)
  COOPT_TRACER_NONLINEAR(log2)
  COOPT_TRACER_NONLINEAR(log10)
  COOPT_TRACER_NONLINEAR(sqrt)
  COOPT_TRACER_NONLINEAR(cbrt)
  COOPT_TRACER_NONLINEAR(erf)
  COOPT_TRACER_NONLINEAR(erfc)
  COOPT_TRACER_NONLINEAR(norm)  // f^2
  COOPT_TRACER_NONLINEAR(BesselJ0)
  COOPT_TRACER_NONLINEAR(BesselJ1)
#undef COOPT_TRACER_NONLINEAR
  friend DependencyTracer BesselJn(int, const DependencyTracer& f) { return nonlinear(f); }
  friend DependencyTracer pow(const DependencyTracer& f, double) { return nonlinear(f); }
  friend DependencyTracer pow(double, const DependencyTracer& g) { return nonlinear(g); }
  friend DependencyTracer pow(const DependencyTracer& f, const DependencyTracer& g) { return nonlinear(linear(f, g)); }
  friend DependencyTracer atan2(const DependencyTracer& y, const DependencyTracer& x) { return nonlinear(linear(y, x)); }
  friend DependencyTracer hypot(const DependencyTracer& x, const DependencyTracer& y) { return nonlinear(linear(x, y)); }
  friend DependencyTracer hypot(const DependencyTracer& x, const DependencyTracer& y, const DependencyTracer& z) {
    return nonlinear(linear(linear(x, y), z));
  }
  friend DependencyTracer fma(const DependencyTracer& x, const DependencyTracer& y, const DependencyTracer& z) {
    return x * y + z;
  }
  friend DependencyTracer lerp(const DependencyTracer& a, const DependencyTracer& b, const DependencyTracer& t) {
    return a + t * (b - a);
  }
  friend DependencyTracer midpoint(const DependencyTracer& a, const DependencyTracer& b) { return linear(a, b); }

  // Piecewise: the union of what every piece depends on (both branches taken).
  friend DependencyTracer abs(const DependencyTracer& f) { return f; }  // +-f
  friend DependencyTracer fabs(const DependencyTracer& f) { return f; }
  friend DependencyTracer copysign(const DependencyTracer& f, const DependencyTracer&) { return f; }  // +-f
  friend DependencyTracer fmax(const DependencyTracer& f, const DependencyTracer& g) { return linear(f, g); }
  friend DependencyTracer fmin(const DependencyTracer& f, const DependencyTracer& g) { return linear(f, g); }
  friend DependencyTracer fdim(const DependencyTracer& f, const DependencyTracer& g) { return linear(f, g); }  // f - g or 0
  friend DependencyTracer fmax(const DependencyTracer& f, double) { return f; }
  friend DependencyTracer fmax(double, const DependencyTracer& g) { return g; }
  friend DependencyTracer fmin(const DependencyTracer& f, double) { return f; }
  friend DependencyTracer fmin(double, const DependencyTracer& g) { return g; }
  friend DependencyTracer fdim(const DependencyTracer& f, double) { return f; }
  friend DependencyTracer fdim(double, const DependencyTracer& g) { return g; }
  // Step functions: zero derivatives wherever they exist, as HessianJet's.
  friend DependencyTracer floor(const DependencyTracer&) { return DependencyTracer(); }
  friend DependencyTracer ceil(const DependencyTracer&) { return DependencyTracer(); }

  friend std::ostream& operator<<(std::ostream& os, const DependencyTracer& f) {
    return os << "[depends on " << f.first << "]";
  }

 private:
  static DependencyTracer linear(const DependencyTracer& f, const DependencyTracer& g) {
    DependencyTracer r;
    r.first = f.first | g.first;
    for (int i = 0; i < N; ++i) r.second[i] = f.second[i] | g.second[i];
    return r;
  }
  static DependencyTracer nonlinear(const DependencyTracer& f) {
    DependencyTracer r = f;
    r.couple(f.first, f.first);
    return r;
  }
  // Marks every pair (i, j) and (j, i) with i in a, j in b.
  void couple(const Set& a, const Set& b) {
    for (int i = 0; i < N; ++i)
      if (a[i]) {
        second[i] |= b;
        for (int j = 0; j < N; ++j)
          if (b[j]) second[j].set(i);
      }
  }
};

/// The pattern of fn(z, out), a function of N inputs with `outputs` outputs (a templated
/// callable, called once with DependencyTracer<N>); dense if the code branches on a traced
/// value (pitfall 1).
template <int N, typename Fn>
DerivativePattern tracePattern(int outputs, const Fn& fn) {
  std::array<DependencyTracer<N>, N> z;
  for (int k = 0; k < N; ++k) z[k] = DependencyTracer<N>::input(k);
  std::vector<DependencyTracer<N>> out(outputs);
  try {
    fn(z.data(), out.data());
  } catch (const BranchOnTracedValue&) {
    return DerivativePattern::dense(outputs, N);
  }
  DerivativePattern pattern{DerivativePattern::Mask::Zero(outputs, N), DerivativePattern::Mask::Zero(N, N)};
  for (int r = 0; r < outputs; ++r)
    for (int i = 0; i < N; ++i) {
      pattern.jacobian(r, i) = out[r].first[i];
      for (int j = 0; j < N; ++j) pattern.hessian(i, j) = pattern.hessian(i, j) || out[r].second[i][j];
    }
  return pattern;
}

}  // namespace coopt

// What Eigen asks of a scalar for matrices of it (products, setZero, norms).
namespace Eigen {
template <int N>
struct NumTraits<coopt::DependencyTracer<N>> {
  using Real = coopt::DependencyTracer<N>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1,
  };
  static Real epsilon() { return Real(); }
  static Real dummy_precision() { return Real(); }
  static Real highest() { return Real(); }
  static Real lowest() { return Real(); }
  static Real infinity() { return Real(); }
  static Real quiet_NaN() { return Real(); }
  static int digits10() { return std::numeric_limits<double>::digits10; }
  static int digits() { return std::numeric_limits<double>::digits; }
};
}  // namespace Eigen
