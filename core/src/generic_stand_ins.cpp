#include "generic_stand_ins.h"

#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <utility>

namespace coopt::detail {
namespace {

// Generic numbers determined by the arguments' bits and what they are for (salt): a
// splitmix64 stream seeded by a hash of them (cheap to start, unlike std::mt19937_64,
// and called once per node and evaluation).
class GenericNumbers {
 public:
  GenericNumbers(std::initializer_list<std::pair<const double*, int>> arrays, std::uint64_t salt)
      : state_(mix(salt)) {
    for (const auto& [values, n] : arrays)
      for (int i = 0; i < n; ++i) {
        std::uint64_t bits;
        std::memcpy(&bits, values + i, sizeof bits);
        state_ = mix(state_ ^ bits);
      }
  }
  // Magnitude in [1, 2), either sign.
  double next() {
    const std::uint64_t bits = mix(state_ += 0x9e3779b97f4a7c15ULL);
    const double magnitude = 1.0 + static_cast<double>(bits >> 11) * 0x1.0p-53;
    return (bits & 1) ? magnitude : -magnitude;
  }
  // Generic numbers where mask says, exact zeros elsewhere (a symmetric mask gives a
  // symmetric matrix: the lower triangle is mirrored).
  template <typename Out>
  void fill(const DerivativePattern::Mask& mask, bool symmetric, Out&& out) {
    for (Eigen::Index c = 0; c < mask.cols(); ++c)
      for (Eigen::Index r = symmetric ? c : 0; r < mask.rows(); ++r) {
        out(r, c) = mask(r, c) ? next() : 0.0;
        if (symmetric) out(c, r) = out(r, c);
      }
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {  // splitmix64's finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

enum Salt : std::uint64_t { kDynamics = 1, kJacobian, kHessian, kCost, kCostGradient, kCostHessian };

}  // namespace

GenericPlant::GenericPlant(const Plant& real)
    : nx_(real.numStates()),
      nu_(real.numInputs()),
      np_(real.numParams()),
      states_(real.stateNames()),
      inputs_(real.inputNames()),
      params_(real.paramNames()),
      pattern_(real.dynamicsPattern()) {}

void GenericPlant::dynamics(const double* x, const double* u, const double* p, double* xdot) const {
  GenericNumbers numbers({{x, nx_}, {u, nu_}, {p, np_}}, kDynamics);
  for (int i = 0; i < nx_; ++i) xdot[i] = numbers.next();
}

void GenericPlant::dynamicsJacobian(const double* x, const double* u, const double* p, double* xdot,
                                    Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  dynamics(x, u, p, xdot);
  GenericNumbers({{x, nx_}, {u, nu_}, {p, np_}}, kJacobian).fill(pattern_.jacobian, false, jacobian);
}

void GenericPlant::dynamicsHessian(const double* x, const double* u, const double* p, const double*,
                                   Eigen::Ref<Eigen::MatrixXd> hessian) const {
  GenericNumbers({{x, nx_}, {u, nu_}, {p, np_}}, kHessian).fill(pattern_.hessian, true, hessian);
}

double GenericRunningCost::value(const double* x, const double* u) const {
  return GenericNumbers({{x, nx_}, {u, nu_}}, kCost).next();
}

double GenericRunningCost::gradient(const double* x, const double* u, Eigen::Ref<Eigen::VectorXd> grad) const {
  auto row = grad.transpose();
  GenericNumbers({{x, nx_}, {u, nu_}}, kCostGradient).fill(pattern_.jacobian, false, row);
  return value(x, u);
}

void GenericRunningCost::hessian(const double* x, const double* u, Eigen::Ref<Eigen::MatrixXd> hess) const {
  GenericNumbers({{x, nx_}, {u, nu_}}, kCostHessian).fill(pattern_.hessian, true, hess);
}

double GenericFinalCost::value(const double* x) const { return GenericNumbers({{x, nx_}}, kCost).next(); }

double GenericFinalCost::gradient(const double* x, Eigen::Ref<Eigen::VectorXd> grad) const {
  auto row = grad.transpose();
  GenericNumbers({{x, nx_}}, kCostGradient).fill(pattern_.jacobian, false, row);
  return value(x);
}

void GenericFinalCost::hessian(const double* x, Eigen::Ref<Eigen::MatrixXd> hess) const {
  GenericNumbers({{x, nx_}}, kCostHessian).fill(pattern_.hessian, true, hess);
}

}  // namespace coopt::detail
