// coopt/derivative_pattern.h: which first and second derivatives of a vector function may
// be non-zero anywhere: what a plant or a cost tells the collocation, so that its sparsity
// patterns are proven, not sampled.
//
//   DerivativePattern pat = plant.dynamicsPattern();
//   pat.jacobian(r, c)   // d f_r / d w_c may be non-zero somewhere
//   pat.hessian(i, j)    // d^2 f_r / d w_i d w_j may be non-zero for some output r
//
// The Hessian pattern is the union over outputs: the collocation only ever needs weighted
// sums sum_r lambda_r d^2 f_r with multipliers it does not know in advance.
//
// Pitfall: a pattern is a superset. An entry it marks may be zero everywhere (x - x, or an
// identity the tracer cannot see, sin^2 + cos^2); one it leaves out must be zero everywhere.
// When in doubt an adapter returns dense(), never a pattern found at sample points.
#pragma once

#include <Eigen/Core>

namespace coopt {

struct DerivativePattern {
  using Mask = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>;
  Mask jacobian;  ///< outputs x inputs
  Mask hessian;   ///< inputs x inputs, symmetric

  /// Every entry may be non-zero: what a function that cannot be traced gets.
  static DerivativePattern dense(int outputs, int inputs) {
    return {Mask::Constant(outputs, inputs, true), Mask::Constant(inputs, inputs, true)};
  }
};

}  // namespace coopt
