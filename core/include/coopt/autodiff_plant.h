// coopt/autodiff_plant.h: turns a templated dynamics functor into a Plant whose Jacobian
// and weighted Hessian are exact, computed by forward-mode automatic differentiation:
// the Jacobian with ceres::Jet, the Hessian with coopt::HessianJet (hessian_jet.h), both
// seeded in the order [x | u | p].
//
// The functor contract (compare Ceres' AutoDiffCostFunction):
//   - static constexpr int kStates, kInputs, kParams (kParams may be 0);
//   - stateNames(), inputNames(), paramNames() returning std::vector<std::string>;
//   - template <typename T> void operator()(const T* x, const T* u, const T* p, T* xdot) const.
//
// The Jet width kStates + kInputs + kParams is a compile-time constant, so one evaluation
// allocates nothing. The functor must compile for double, ceres::Jet and HessianJet: use
// unqualified sin/cos/sqrt and T(c) for constants. A Hessian evaluation holds every
// intermediate HessianJet (N^2 + N + 1 doubles each) on the stack.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <ceres/jet.h>

#include "coopt/dependency_tracer.h"
#include "coopt/functor_plant.h"
#include "coopt/hessian_jet.h"

namespace coopt {

template <typename Adapter, typename Functor>
std::shared_ptr<const Plant> plantWithConstantValues(const Functor& functor, const Eigen::VectorXd& values);
template <typename Functor>
std::shared_ptr<const Plant> plantWithConstantsAsParameters(const Functor& functor);

/// kHessian = false leaves the second derivatives out: dynamicsHessian() fills NaN, which a
/// PhaseCollocation reads as "cannot be evaluated". For wide plants differentiated once,
/// like the sensitivity report's, whose HessianJets would not fit on the stack.
template <typename Functor, bool kHessian = true>
class AutoDiffPlant final : public FunctorPlant<Functor, Functor::kStates> {
 public:
  static constexpr int kStates = Functor::kStates;
  static constexpr int kInputs = Functor::kInputs;
  static constexpr int kParams = Functor::kParams;
  static constexpr int kWidth = kStates + kInputs + kParams;
  using Jet = ceres::Jet<double, kWidth>;
  using HJet = HessianJet<kWidth>;

  explicit AutoDiffPlant(Functor functor = Functor())
      : FunctorPlant<Functor, kStates>(std::move(functor)) {}

  void dynamics(const double* x, const double* u, const double* p,
                double* xdot) const override {
    functor_(x, u, p, xdot);
  }

  void dynamicsJacobian(const double* x, const double* u, const double* p, double* xdot,
                        Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    // Seed one derivative direction per argument entry, in the order [x | u | p].
    std::array<Jet, kWidth> seeded;
    for (int i = 0; i < kStates; ++i) seeded[i] = Jet(x[i], i);
    for (int i = 0; i < kInputs; ++i) seeded[kStates + i] = Jet(u[i], kStates + i);
    for (int i = 0; i < kParams; ++i)
      seeded[kStates + kInputs + i] = Jet(p[i], kStates + kInputs + i);
    std::array<Jet, kStates> out;
    functor_(seeded.data(), seeded.data() + kStates, seeded.data() + kStates + kInputs,
             out.data());
    for (int r = 0; r < kStates; ++r) {
      xdot[r] = out[r].a;
      jacobian.row(r) = out[r].v.transpose();
    }
  }

  void dynamicsHessian(const double* x, const double* u, const double* p, const double* weights,
                       Eigen::Ref<Eigen::MatrixXd> hessian) const override {
    if constexpr (!kHessian) {
      (void)x, (void)u, (void)p, (void)weights;
      hessian.setConstant(std::numeric_limits<double>::quiet_NaN());
    } else {
      weightedHessian(x, u, p, weights, hessian);
    }
  }

  void dynamicsJacobianAndHessian(const double* x, const double* u, const double* p, const double* weights,
                                  double* xdot, Eigen::Ref<Eigen::MatrixXd> jacobian,
                                  Eigen::Ref<Eigen::MatrixXd> hessian) const override {
    if constexpr (!kHessian) {
      dynamicsJacobian(x, u, p, xdot, jacobian);
      hessian.setConstant(std::numeric_limits<double>::quiet_NaN());
    } else {
      weightedHessian(x, u, p, weights, hessian, xdot, &jacobian);
    }
  }

  /// Traced from the functor (dependency_tracer.h); dense if it branches on its arguments.
  DerivativePattern dynamicsPattern() const override {
    return tracePattern<kWidth>(kStates, [this](const auto* w, auto* xdot) {
      functor_(w, w + kStates, w + kStates + kInputs, xdot);
    });
  }

  std::shared_ptr<const Plant> withConstantValues(const Eigen::VectorXd& values) const override {
    return plantWithConstantValues<AutoDiffPlant>(functor_, values);
  }
  std::shared_ptr<const Plant> withConstantsAsParameters() const override { return plantWithConstantsAsParameters(functor_); }

 private:
  // With xdot and jacobian given, also the values and first derivatives the pass carries.
  void weightedHessian(const double* x, const double* u, const double* p, const double* weights,
                       Eigen::Ref<Eigen::MatrixXd> hessian, double* xdot = nullptr,
                       Eigen::Ref<Eigen::MatrixXd>* jacobian = nullptr) const {
    // Seeded in place (Jet(z_i, i) as above): a temporary per entry would copy a whole
    // HessianJet (2.7 KB for the bat).
    std::array<HJet, kWidth> seeded;
    for (int i = 0; i < kStates; ++i) seeded[i].a = x[i];
    for (int i = 0; i < kInputs; ++i) seeded[kStates + i].a = u[i];
    for (int i = 0; i < kParams; ++i) seeded[kStates + kInputs + i].a = p[i];
    for (int i = 0; i < kWidth; ++i) seeded[i].v(i) = 1.0;
    std::array<HJet, kStates> out;
    functor_(seeded.data(), seeded.data() + kStates, seeded.data() + kStates + kInputs,
             out.data());
    hessian.setZero();
    // A weight of exactly 0 skips its row: less work, and 0 * inf cannot make a NaN.
    for (int r = 0; r < kStates; ++r)
      if (weights[r] != 0.0) hessian.template triangularView<Eigen::Lower>() += weights[r] * out[r].h;
    fillUpperFromLower(hessian);  // HessianJet keeps the lower triangle
    if (!jacobian) return;
    for (int r = 0; r < kStates; ++r) {
      xdot[r] = out[r].a;
      jacobian->row(r) = out[r].v.transpose();
    }
  }

  using FunctorPlant<Functor, kStates>::functor_;
};

/// The adapter over the functor rebuilt with other constants (model_constants.h); null when
/// it has none. Throws std::invalid_argument for a wrong count.
template <typename Adapter, typename Functor>
std::shared_ptr<const Plant> plantWithConstantValues(const Functor& functor, const Eigen::VectorXd& values) {
  if constexpr (HasModelConstants<Functor>::value) {
    if (values.size() != Functor::kConstants)
      throw std::invalid_argument("withConstantValues: " + std::to_string(values.size()) + " values for " +
                                  std::to_string(Functor::kConstants) + " constants");
    return std::make_shared<Adapter>(functor.withConstants(values.data()));
  }
  return nullptr;
}

/// Forward mode over [x | u | p | c], without second derivatives: what the sensitivity
/// report differentiates once. Null when the functor has no constants.
template <typename Functor>
std::shared_ptr<const Plant> plantWithConstantsAsParameters(const Functor& functor) {
  if constexpr (HasModelConstants<Functor>::value)
    return std::make_shared<AutoDiffPlant<ConstantsAsParameters<Functor>, false>>(ConstantsAsParameters<Functor>{functor});
  return nullptr;
}

}  // namespace coopt
