// coopt/cost.h: running cost l(x, u) and final cost J_f(x) (thesis eq. 3.1), each written
// once as a templated functor and differentiated with ceres::Jet (gradient) and
// coopt::HessianJet (Hessian).
//
//   struct InputEnergy {                    // l = u^T u
//     static constexpr int kStates = 2, kInputs = 1;
//     template <typename T> T operator()(const T* x, const T* u) const { return u[0] * u[0]; }
//   };
//   auto l = std::make_shared<coopt::AutoDiffRunningCost<InputEnergy>>();
//
// Pitfall: the functor must read only the first kStates / kInputs entries it is given.
#pragma once

#include <array>

#include <ceres/jet.h>
#include <Eigen/Core>

#include "coopt/dependency_tracer.h"
#include "coopt/derivative_pattern.h"
#include "coopt/hessian_jet.h"

namespace coopt {

class RunningCost {
 public:
  virtual ~RunningCost() = default;
  virtual int numStates() const = 0;
  virtual int numInputs() const = 0;
  virtual double value(const double* x, const double* u) const = 0;
  /// Value and gradient [dl/dx, dl/du] (size numStates() + numInputs()).
  virtual double gradient(const double* x, const double* u, Eigen::Ref<Eigen::VectorXd> grad) const = 0;
  /// The Hessian d^2 l / d[x; u]^2, symmetric, (numStates() + numInputs()) square, sized by the caller.
  virtual void hessian(const double* x, const double* u, Eigen::Ref<Eigen::MatrixXd> hess) const = 0;
  /// Which gradient (1 x (numStates() + numInputs())) and Hessian entries may be non-zero
  /// anywhere (derivative_pattern.h); dense unless the cost can tell.
  virtual DerivativePattern pattern() const { return DerivativePattern::dense(1, numStates() + numInputs()); }
};

class FinalCost {
 public:
  virtual ~FinalCost() = default;
  virtual int numStates() const = 0;
  virtual double value(const double* x) const = 0;
  virtual double gradient(const double* x, Eigen::Ref<Eigen::VectorXd> grad) const = 0;
  /// The Hessian d^2 J_f / dx^2, symmetric, numStates() square, sized by the caller.
  virtual void hessian(const double* x, Eigen::Ref<Eigen::MatrixXd> hess) const = 0;
  /// As RunningCost::pattern(), over x.
  virtual DerivativePattern pattern() const { return DerivativePattern::dense(1, numStates()); }
};

template <typename Functor>
class AutoDiffRunningCost final : public RunningCost {
 public:
  static constexpr int kStates = Functor::kStates, kInputs = Functor::kInputs;
  using Jet = ceres::Jet<double, kStates + kInputs>;
  using HJet = HessianJet<kStates + kInputs>;
  explicit AutoDiffRunningCost(Functor f = Functor()) : f_(f) {}
  int numStates() const override { return kStates; }
  int numInputs() const override { return kInputs; }
  double value(const double* x, const double* u) const override { return f_(x, u); }
  double gradient(const double* x, const double* u, Eigen::Ref<Eigen::VectorXd> grad) const override {
    std::array<Jet, kStates + kInputs> z;
    for (int i = 0; i < kStates; ++i) z[i] = Jet(x[i], i);
    for (int i = 0; i < kInputs; ++i) z[kStates + i] = Jet(u[i], kStates + i);
    const Jet l = f_(z.data(), z.data() + kStates);
    grad = l.v;
    return l.a;
  }
  void hessian(const double* x, const double* u, Eigen::Ref<Eigen::MatrixXd> hess) const override {
    std::array<HJet, kStates + kInputs> z;
    for (int i = 0; i < kStates; ++i) z[i] = HJet(x[i], i);
    for (int i = 0; i < kInputs; ++i) z[kStates + i] = HJet(u[i], kStates + i);
    hess = f_(z.data(), z.data() + kStates).hessian();
  }
  /// Traced from the functor (dependency_tracer.h); dense if it branches.
  DerivativePattern pattern() const override {
    return tracePattern<kStates + kInputs>(1, [this](const auto* z, auto* l) { *l = f_(z, z + kStates); });
  }

 private:
  Functor f_;
};

template <typename Functor>
class AutoDiffFinalCost final : public FinalCost {
 public:
  static constexpr int kStates = Functor::kStates;
  using Jet = ceres::Jet<double, kStates>;
  using HJet = HessianJet<kStates>;
  explicit AutoDiffFinalCost(Functor f = Functor()) : f_(f) {}
  int numStates() const override { return kStates; }
  double value(const double* x) const override { return f_(x); }
  double gradient(const double* x, Eigen::Ref<Eigen::VectorXd> grad) const override {
    std::array<Jet, kStates> z;
    for (int i = 0; i < kStates; ++i) z[i] = Jet(x[i], i);
    const Jet j = f_(z.data());
    grad = j.v;
    return j.a;
  }
  void hessian(const double* x, Eigen::Ref<Eigen::MatrixXd> hess) const override {
    std::array<HJet, kStates> z;
    for (int i = 0; i < kStates; ++i) z[i] = HJet(x[i], i);
    hess = f_(z.data()).hessian();
  }
  /// Traced from the functor (dependency_tracer.h); dense if it branches.
  DerivativePattern pattern() const override {
    return tracePattern<kStates>(1, [this](const auto* z, auto* j) { *j = f_(z); });
  }

 private:
  Functor f_;
};

/// l(x, u) = 1: with it the objective is the duration t_f (minimum time).
template <int NumStates, int NumInputs>
struct ElapsedTime {
  static constexpr int kStates = NumStates, kInputs = NumInputs;
  template <typename T>
  T operator()(const T*, const T*) const { return T(1.0); }
};

/// l(x, u) = u^T u: the input effort (e.g. Kelly's cart-pole, minimum-energy moves).
template <int NumStates, int NumInputs>
struct InputSquared {
  static constexpr int kStates = NumStates, kInputs = NumInputs;
  template <typename T>
  T operator()(const T*, const T* u) const {
    T sum = u[0] * u[0];
    for (int i = 1; i < kInputs; ++i) sum += u[i] * u[i];
    return sum;
  }
};

}  // namespace coopt
