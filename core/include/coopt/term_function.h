// coopt/term_function.h: the functions of the problem language (coopt/problem_terms.h),
// path constraints g(x, u, p, t), boundary (event) functions psi(x_0, x_N, p, t_f), design
// constraints c(p) and integrands L(x, u, p, t), each written once as a functor with one
// templated call operator and differentiated like the dynamics: exact Jacobians with
// ceres::Jet, exact weighted Hessians with coopt::HessianJet, patterns traced from the code.
//
//   struct Clearance {                      // g = (y - y_c)^2 + (z - z_c)^2 >= r^2
//     static constexpr int kStates = 4, kInputs = 1, kParams = 0, kOutputs = 1;
//     template <typename T>
//     void operator()(const T* x, const T* u, const T* p, const T& t, T* g) const {
//       g[0] = (x[0] - 0.3) * (x[0] - 0.3) + (x[1] - 0.1) * (x[1] - 0.1);
//     }
//   };
//   auto g = coopt::makePathFunction(Clearance{});
//
// The call operators, by kind (kParams and kInputs may be 0; kOutputs >= 1):
//   path      void(const T* x, const T* u, const T* p, const T& t, T* g)
//   boundary  void(const T* x0, const T* xN, const T* p, const T& tf, T* psi)
//   design    void(const T* p, T* c)
// A scalar integrand or Mayer term returns T instead of writing g (makeIntegrand, makeMayerCost).
//
// Pitfalls:
//  1. A functor reads only the first kStates (kInputs, kParams) entries it is given: the
//     collocation passes the problem's first kStates states, so a term written for the
//     plant's states keeps working after integral states (problem_terms.h) are appended.
//  2. As in a plant: unqualified sin/cos/sqrt, T(c) for constants, no branch on a T value
//     if the sparsity is to be traced (a branch makes the pattern dense, still correct).
//  3. The Hessian holds (kArgs^2 + kArgs + 1) doubles per intermediate on the stack: a
//     boundary function of the bat (2 * 14 + 3 + 1 = 32 arguments) takes about 8 KB each.
#pragma once

#include <algorithm>
#include <array>
#include <memory>

#include <ceres/jet.h>
#include <Eigen/Core>

#include "coopt/dependency_tracer.h"
#include "coopt/derivative_pattern.h"
#include "coopt/hessian_jet.h"

namespace coopt {

/// What a term's flat argument vector holds, in this order.
enum class TermArguments {
  kPath,      ///< [x | u | p | t] at one node
  kBoundary,  ///< [x_0 | x_N | p | t_f]
  kDesign,    ///< [p]
};

/// The run-time interface the collocation sees: a vector function of a flat argument vector.
class TermFunction {
 public:
  virtual ~TermFunction() = default;
  virtual TermArguments arguments() const = 0;
  virtual int numStates() const = 0;
  virtual int numInputs() const = 0;
  virtual int numParams() const = 0;
  virtual int numOutputs() const = 0;
  /// The length of the flat argument vector (see TermArguments).
  int numArguments() const {
    switch (arguments()) {
      case TermArguments::kPath: return numStates() + numInputs() + numParams() + 1;
      case TermArguments::kBoundary: return 2 * numStates() + numParams() + 1;
      case TermArguments::kDesign: return numParams();
    }
    return 0;
  }
  virtual void evaluate(const double* args, double* out) const = 0;
  /// out and the Jacobian d out / d args (numOutputs() x numArguments(), sized by the caller).
  virtual void jacobian(const double* args, double* out, Eigen::Ref<Eigen::MatrixXd> jacobian) const = 0;
  /// sum_i weights[i] d^2 out_i / d args^2 (numArguments() square, sized by the caller).
  virtual void hessian(const double* args, const double* weights, Eigen::Ref<Eigen::MatrixXd> hessian) const = 0;
  /// Which Jacobian and Hessian entries may be non-zero anywhere, traced from the code.
  virtual DerivativePattern pattern() const = 0;
  /// Scattered forms for wrappers that place the arguments among their own (an integral
  /// state's plant): out, and d out_r / d arg_i ADDED to jacobian(row0 + r, columns[i]);
  /// sum_i weights[i] d^2 out_i / d args^2 ADDED to hessian(columns[i], columns[j]).
  virtual void addJacobian(const double* args, double* out, int row0, const int* columns,
                           Eigen::Ref<Eigen::MatrixXd> jacobian) const = 0;
  virtual void addHessian(const double* args, const double* weights, const int* columns,
                          Eigen::Ref<Eigen::MatrixXd> hessian) const = 0;
};

/// The most arguments a term may take (a wrapper gathers them on the stack).
constexpr int kMaxTermArguments = 256;

namespace detail {

// Spreads a flat argument vector over a functor's call operator, by kind.
template <typename F, TermArguments kKind>
struct TermCall;

template <typename F>
struct TermCall<F, TermArguments::kPath> {
  static constexpr int kStates = F::kStates, kInputs = F::kInputs, kParams = F::kParams;
  static constexpr int kArgs = kStates + kInputs + kParams + 1;
  template <typename T>
  static void call(const F& f, const T* a, T* out) {
    f(a, a + kStates, a + kStates + kInputs, a[kArgs - 1], out);
  }
};

template <typename F>
struct TermCall<F, TermArguments::kBoundary> {
  static constexpr int kStates = F::kStates, kInputs = 0, kParams = F::kParams;
  static constexpr int kArgs = 2 * kStates + kParams + 1;
  template <typename T>
  static void call(const F& f, const T* a, T* out) {
    f(a, a + kStates, a + 2 * kStates, a[kArgs - 1], out);
  }
};

template <typename F>
struct TermCall<F, TermArguments::kDesign> {
  static constexpr int kStates = 0, kInputs = 0, kParams = F::kParams;
  static constexpr int kArgs = kParams;
  template <typename T>
  static void call(const F& f, const T* a, T* out) {
    f(a, out);
  }
};

// A scalar functor (returns T) seen as a one-output vector functor.
template <typename F>
struct PathScalar {
  static constexpr int kStates = F::kStates, kInputs = F::kInputs, kParams = F::kParams, kOutputs = 1;
  F f;
  template <typename T>
  void operator()(const T* x, const T* u, const T* p, const T& t, T* out) const {
    out[0] = f(x, u, p, t);
  }
};

template <typename F>
struct BoundaryScalar {
  static constexpr int kStates = F::kStates, kParams = F::kParams, kOutputs = 1;
  F f;
  template <typename T>
  void operator()(const T* x0, const T* xN, const T* p, const T& tf, T* out) const {
    out[0] = f(x0, xN, p, tf);
  }
};

}  // namespace detail

template <typename Functor, TermArguments kKind>
class AutoDiffTermFunction final : public TermFunction {
  using Call = detail::TermCall<Functor, kKind>;

 public:
  static constexpr int kArgs = Call::kArgs, kOutputs = Functor::kOutputs;
  static_assert(kOutputs >= 1, "a term has at least one output");
  static_assert(kArgs <= kMaxTermArguments, "too many arguments for a term");
  using Jet = ceres::Jet<double, kArgs>;
  using HJet = HessianJet<kArgs>;

  explicit AutoDiffTermFunction(Functor f = Functor()) : f_(f) {}
  TermArguments arguments() const override { return kKind; }
  int numStates() const override { return Call::kStates; }
  int numInputs() const override { return Call::kInputs; }
  int numParams() const override { return Call::kParams; }
  int numOutputs() const override { return kOutputs; }

  void evaluate(const double* args, double* out) const override { Call::call(f_, args, out); }

  void jacobian(const double* args, double* out, Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    std::array<Jet, kArgs> a;
    for (int i = 0; i < kArgs; ++i) a[i] = Jet(args[i], i);
    std::array<Jet, kOutputs> g;
    Call::call(f_, a.data(), g.data());
    for (int r = 0; r < kOutputs; ++r) {
      out[r] = g[r].a;
      jacobian.row(r) = g[r].v.transpose();
    }
  }

  void hessian(const double* args, const double* weights, Eigen::Ref<Eigen::MatrixXd> hessian) const override {
    std::array<HJet, kArgs> a;
    for (int i = 0; i < kArgs; ++i) a[i] = HJet(args[i], i);
    std::array<HJet, kOutputs> g;
    Call::call(f_, a.data(), g.data());
    hessian.setZero();
    for (int r = 0; r < kOutputs; ++r)
      if (weights[r] != 0.0) hessian.template triangularView<Eigen::Lower>() += weights[r] * g[r].h;
    fillUpperFromLower(hessian);  // HessianJet keeps the lower triangle
  }

  void addJacobian(const double* args, double* out, int row0, const int* columns,
                   Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    std::array<Jet, kArgs> a;
    for (int i = 0; i < kArgs; ++i) a[i] = Jet(args[i], i);
    std::array<Jet, kOutputs> g;
    Call::call(f_, a.data(), g.data());
    for (int r = 0; r < kOutputs; ++r) {
      out[r] = g[r].a;
      for (int i = 0; i < kArgs; ++i) jacobian(row0 + r, columns[i]) += g[r].v[i];
    }
  }

  void addHessian(const double* args, const double* weights, const int* columns,
                  Eigen::Ref<Eigen::MatrixXd> hessian) const override {
    std::array<HJet, kArgs> a;
    for (int i = 0; i < kArgs; ++i) a[i] = HJet(args[i], i);
    std::array<HJet, kOutputs> g;
    Call::call(f_, a.data(), g.data());
    for (int r = 0; r < kOutputs; ++r)
      if (weights[r] != 0.0)
        for (int i = 0; i < kArgs; ++i)
          for (int j = 0; j < kArgs; ++j)
            hessian(columns[i], columns[j]) += weights[r] * g[r].h(std::max(i, j), std::min(i, j));
  }

  DerivativePattern pattern() const override {
    return tracePattern<kArgs>(kOutputs, [this](const auto* a, auto* g) { Call::call(f_, a, g); });
  }

 private:
  Functor f_;
};

/// g(x, u, p, t): a path constraint's function (see the contract above).
template <typename F>
std::shared_ptr<const TermFunction> makePathFunction(F f) {
  return std::make_shared<AutoDiffTermFunction<F, TermArguments::kPath>>(f);
}
/// psi(x_0, x_N, p, t_f): a boundary (event) constraint's function.
template <typename F>
std::shared_ptr<const TermFunction> makeBoundaryFunction(F f) {
  return std::make_shared<AutoDiffTermFunction<F, TermArguments::kBoundary>>(f);
}
/// c(p): a design constraint's function.
template <typename F>
std::shared_ptr<const TermFunction> makeDesignFunction(F f) {
  return std::make_shared<AutoDiffTermFunction<F, TermArguments::kDesign>>(f);
}
/// A scalar L(x, u, p, t) returning T: an integrand (integral constraints and running costs).
template <typename F>
std::shared_ptr<const TermFunction> makeIntegrand(F f) {
  return makePathFunction(detail::PathScalar<F>{f});
}
/// A scalar phi(x_0, x_N, p, t_f) returning T: a Mayer cost.
template <typename F>
std::shared_ptr<const TermFunction> makeMayerCost(F f) {
  return makeBoundaryFunction(detail::BoundaryScalar<F>{f});
}

}  // namespace coopt
