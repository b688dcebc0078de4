// coopt/derivative_check.h: the NLP's exact derivatives against central finite differences
// of its own values, entry by entry, with the worst entries named in the problem's terms
// (as Ipopt's and Drake's derivative checkers do):
//
//   gradient   dF/dz_j           against (F(z + h_j e_j) - F(z - h_j e_j)) / 2 h_j
//   Jacobian   dG_r/dz_j         against the same differences of G
//   Hessian    d2L/dz_i dz_j     against differences of grad L = sigma grad F + J^T lambda
//
// Every entry is compared, the pattern's and those outside it, so an entry a sparsity
// pattern lost shows up as a derivative the NLP says is zero. Each step h_j is relative to
// its variable's typical magnitude, and entries are compared in the NLP's scaled units
// (Nlp::scaleFactors: variables by 1 / typical magnitude, each row by its factor), where
// everything is of order one: an entry's error is |exact - difference| / max(1, |exact|,
// |difference|) there. Central differences are good to about 1e-8 of that; a wrong
// derivative is off by far more.
//
// Pitfall: it costs two evaluations of everything per variable (seconds for the bat at 81
// knots); check coarse meshes, where the same templated code is differentiated.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopt/phase_collocation.h"

namespace coopt {

class DesignCollocation;

struct DerivativeCheckOptions {
  /// Each step as a fraction of its variable's typical magnitude.
  double relative_step = 1e-6;
  /// An entry whose error exceeds this fails the check (Ipopt's derivative_test_tol).
  double tolerance = 1e-4;
  /// How many of the worst entries of each (gradient, Jacobian, Hessian) to name.
  int worst = 5;
};

struct DerivativeError {
  double error = 0.0;          ///< relative, as the file comment says
  double exact = 0.0, difference = 0.0;
  std::string what;            ///< e.g. "d(defect of qd_t, interval 0)/d(u_m at node 1)"
};

struct DerivativeCheck {
  double gradient_error = 0.0, jacobian_error = 0.0, hessian_error = 0.0;  ///< the largest of each
  /// The worst entries of each, largest first (options.worst of each at most).
  std::vector<DerivativeError> worst_gradient, worst_jacobian, worst_hessian;
  double tolerance = 0.0;
  bool finite = true;  ///< false if the NLP could not be evaluated at a perturbed point
  bool passed() const {
    return finite && gradient_error <= tolerance && jacobian_error <= tolerance && hessian_error <= tolerance;
  }
};

/// Checks the derivatives at z, the Hessian with sigma and the multipliers lambda
/// (numConstraints() of them).
DerivativeCheck checkDerivatives(PhaseCollocation& nlp, const Eigen::VectorXd& z, double sigma,
                                 const Eigen::VectorXd& lambda, const DerivativeCheckOptions& options = {});
/// The same for a shared-design NLP of several tasks (coopt/design_collocation.h).
DerivativeCheck checkDerivatives(DesignCollocation& nlp, const Eigen::VectorXd& z, double sigma,
                                 const Eigen::VectorXd& lambda, const DerivativeCheckOptions& options = {});

}  // namespace coopt
