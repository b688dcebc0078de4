// coopt/plant.h: the run-time interface every plant presents to the collocation.
//
// A plant is written ONCE as a functor with a templated call operator (see
// autodiff_plant.h for the contract), and wrapped in AutoDiffPlant<Functor>, which
// implements this interface: values with double, exact Jacobians with ceres::Jet, exact
// weighted Hessians with coopt::HessianJet (hessian_jet.h).
//
//   struct Pendulum {
//     static constexpr int kStates = 2, kInputs = 1, kParams = 1;
//     std::vector<std::string> stateNames() const { return {"theta", "omega"}; }
//     std::vector<std::string> inputNames() const { return {"torque"}; }
//     std::vector<std::string> paramNames() const { return {"mass"}; }
//     template <typename T>
//     void operator()(const T* x, const T* u, const T* p, T* xdot) const {
//       xdot[0] = x[1];
//       xdot[1] = u[0] / (p[0] * 1.0 * 1.0) - 9.81 * sin(x[0]);
//     }
//   };
//   auto plant = std::make_shared<coopt::AutoDiffPlant<Pendulum>>();
//
// A mechanism, H(q, p) qdd + N(q, qd, p) = tau(q, qd, u, p), is better written as those three
// functions and wrapped in ManipulatorPlant<Functor> (manipulator_plant.h): the same exact
// derivatives, several times cheaper (benchmarks/README.md measures the bat's Hessian both ways).
//
// Pitfalls:
//  1. Design parameters p are T-typed arguments, never double members: a member would be
//     a constant to the differentiation and its Jacobian column would silently be zero.
//  2. Use unqualified sin/cos/sqrt (ADL finds the Jet overloads); std::sin does not compile
//     for Jets, and a cast to double inside the functor drops derivatives.
//  3. The Jacobian's columns are ordered [x | u | p]; its layout is fixed, so the
//     collocation can build its sparsity pattern once.
//  4. A plant is shared (problems copy the pointer), so its const evaluations hold no
//     workspace: write into the caller's arrays. Every adapter of coopt's does, so one
//     problem may be evaluated from several threads at once (tests/core/thread_safety_test.cpp);
//     a plant of yours with `mutable` scratch would break that.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopt/derivative_pattern.h"

namespace coopt {

class Plant {
 public:
  virtual ~Plant() = default;

  virtual int numStates() const = 0;
  virtual int numInputs() const = 0;
  virtual int numParams() const = 0;
  virtual std::vector<std::string> stateNames() const = 0;
  virtual std::vector<std::string> inputNames() const = 0;
  virtual std::vector<std::string> paramNames() const = 0;

  /// xdot = f(x, u, p); each pointer addresses a contiguous array of the declared size.
  virtual void dynamics(const double* x, const double* u, const double* p,
                        double* xdot) const = 0;

  /// xdot and its exact Jacobian d f / d[x; u; p], a numStates() x
  /// (numStates() + numInputs() + numParams()) matrix the caller has sized.
  virtual void dynamicsJacobian(const double* x, const double* u, const double* p,
                                double* xdot, Eigen::Ref<Eigen::MatrixXd> jacobian) const = 0;

  /// The weighted Hessian sum_i weights[i] * d^2 f_i / d[x; u; p]^2 (numStates() weights),
  /// a symmetric jacobianCols() x jacobianCols() matrix the caller has sized: the second
  /// derivatives the exact Hessian of the Lagrangian is built from.
  virtual void dynamicsHessian(const double* x, const double* u, const double* p,
                               const double* weights, Eigen::Ref<Eigen::MatrixXd> hessian) const = 0;

  /// dynamicsJacobian() and dynamicsHessian() at one point, for a caller that needs both
  /// (the Hessian at a Hermite-Simpson midpoint). A Hessian pass computes the first
  /// derivatives too, so the adapters override this to do the work once; this default
  /// calls the two. The Jacobian may differ from dynamicsJacobian()'s in the last bits.
  virtual void dynamicsJacobianAndHessian(const double* x, const double* u, const double* p,
                                          const double* weights, double* xdot,
                                          Eigen::Ref<Eigen::MatrixXd> jacobian,
                                          Eigen::Ref<Eigen::MatrixXd> hessian) const {
    dynamicsJacobian(x, u, p, xdot, jacobian);
    dynamicsHessian(x, u, p, weights, hessian);
  }

  /// Which entries of dynamicsJacobian() (numStates() x jacobianCols()) and of
  /// dynamicsHessian() (for any weights) may be non-zero anywhere: the collocation's
  /// sparsity is built from it. The adapters trace their templated code
  /// (dependency_tracer.h); a plant that cannot say keeps this default, dense.
  virtual DerivativePattern dynamicsPattern() const { return DerivativePattern::dense(numStates(), jacobianCols()); }

  /// Fixed model constants (not design parameters) the plant can differentiate through,
  /// for the sensitivity report's dJ*/dc (coopt/model_constants.h); none by default.
  virtual std::vector<std::string> constantNames() const { return {}; }
  virtual std::vector<std::string> constantUnits() const { return {}; }
  virtual Eigen::VectorXd constantValues() const { return {}; }
  /// The same dynamics with the constants appended to the parameters, p' = [p | c]; null
  /// when the plant has none. Built once per report, never in a solve.
  virtual std::shared_ptr<const Plant> withConstantsAsParameters() const { return nullptr; }
  /// The same plant with other constant values (constantNames() order, same size): what a
  /// finite-difference check or a what-if re-solve uses. Null when it has none.
  virtual std::shared_ptr<const Plant> withConstantValues(const Eigen::VectorXd& /*values*/) const {
    return nullptr;
  }

  int jacobianCols() const { return numStates() + numInputs() + numParams(); }
};

}  // namespace coopt
