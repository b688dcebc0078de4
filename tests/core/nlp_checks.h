// Checks of an Nlp's derivatives against central finite differences, shared by the
// collocation tests and the every-problem suite.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "coopt/nlp.h"

namespace coopt::testing {

/// A random point inside the variable bounds, infinite bounds replaced by +-1.
inline Eigen::VectorXd randomPointWithin(const Nlp& nlp, unsigned seed) {
  const int n = nlp.numVariables();
  Eigen::VectorXd lo(n), hi(n);
  nlp.variableBounds(lo, hi);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) {
    const double a = std::max(lo(i), -1.0), b = std::min(hi(i), 1.0);
    z(i) = a + (b - a) * unit(rng);
  }
  return z;
}

/// The sparse Jacobian, scattered into a dense matrix, against central differences of G.
/// Variables span many scales (the bat's inputs are 1e-4), so each step is 1e-5 of the
/// variable's bound width, and the allowance is 1e-6 relative plus ten times the rounding
/// noise eps |G| / step of that column, times 100 for the amplification by H^-1 (the
/// bat's H has condition numbers near 1e5). Entries outside the pattern must vanish too.
inline void expectJacobianMatchesFiniteDifferences(Nlp& nlp, Eigen::VectorXd z, const std::string& what) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::vector<double> values(nlp.jacobianRows().size());
  ASSERT_TRUE(nlp.jacobianValues(z.data(), values.data())) << what;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
  for (size_t k = 0; k < values.size(); ++k) J(nlp.jacobianRows()[k], nlp.jacobianCols()[k]) += values[k];

  Eigen::VectorXd lo(n), hi(n), gp(m), gm(m);
  nlp.variableBounds(lo, hi);
  double worst = 0.0;
  int worst_row = 0, worst_col = 0;
  for (int i = 0; i < n; ++i) {
    const double step = 1e-5 * std::max(std::min(hi(i) - lo(i), 2.0), 1e-6);
    const double zi = z(i);
    z(i) = zi + step;
    ASSERT_TRUE(nlp.constraints(z.data(), gp.data())) << what;
    z(i) = zi - step;
    ASSERT_TRUE(nlp.constraints(z.data(), gm.data())) << what;
    z(i) = zi;
    const double noise = std::numeric_limits<double>::epsilon() *
                         std::max(gp.lpNorm<Eigen::Infinity>(), gm.lpNorm<Eigen::Infinity>()) / step;
    for (int r = 0; r < m; ++r) {
      const double fd = (gp(r) - gm(r)) / (2 * step);
      const double err = std::abs(J(r, i) - fd) / (1e-6 * (1.0 + std::abs(J(r, i))) + 100.0 * noise);
      if (err > worst) worst = err, worst_row = r, worst_col = i;
    }
  }
  EXPECT_LT(worst, 1.0) << what << ": row " << worst_row << " col " << worst_col << " J "
                        << J(worst_row, worst_col);
}

/// The objective gradient against central differences.
inline void expectGradientMatchesFiniteDifferences(Nlp& nlp, const Eigen::VectorXd& z, const std::string& what) {
  const int n = nlp.numVariables();
  Eigen::VectorXd grad(n), zp = z, zm = z;
  ASSERT_TRUE(nlp.objectiveGradient(z.data(), grad.data())) << what;
  for (int i = 0; i < n; ++i) {
    const double step = 1e-7;
    double fp = 0, fm = 0;
    zp(i) += step;
    zm(i) -= step;
    ASSERT_TRUE(nlp.objective(zp.data(), fp)) << what;
    ASSERT_TRUE(nlp.objective(zm.data(), fm)) << what;
    zp(i) = zm(i) = z(i);
    EXPECT_NEAR(grad(i), (fp - fm) / (2 * step), 1e-6 * (1 + std::abs(grad(i)))) << what << ": variable " << i;
  }
}

/// sigma grad F + J^T lambda at z, from the NLP's own gradient and sparse Jacobian.
inline Eigen::VectorXd lagrangianGradient(Nlp& nlp, const Eigen::VectorXd& z, double sigma,
                                          const Eigen::VectorXd& lambda) {
  Eigen::VectorXd grad(nlp.numVariables());
  std::vector<double> jac(nlp.jacobianRows().size());
  if (!nlp.objectiveGradient(z.data(), grad.data()) || !nlp.jacobianValues(z.data(), jac.data()))
    return Eigen::VectorXd::Constant(nlp.numVariables(), std::nan(""));
  grad *= sigma;
  for (size_t k = 0; k < jac.size(); ++k) grad(nlp.jacobianCols()[k]) += jac[k] * lambda(nlp.jacobianRows()[k]);
  return grad;
}

/// The exact Hessian of the Lagrangian (random sigma and lambda) against central
/// differences of the analytic gradient of the Lagrangian, steps and allowance as for the
/// Jacobian. Its pattern must be the lower triangle, each pair once.
inline void expectHessianMatchesFiniteDifferences(Nlp& nlp, Eigen::VectorXd z, unsigned seed,
                                                  const std::string& what) {
  ASSERT_TRUE(nlp.hasHessian()) << what;
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  const std::vector<int>& rows = nlp.hessianRows();
  const std::vector<int>& cols = nlp.hessianCols();
  ASSERT_EQ(rows.size(), cols.size()) << what;
  std::vector<long long> keys;
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_GE(rows[k], cols[k]) << what << ": entry " << k << " is above the diagonal";
    ASSERT_LT(rows[k], n) << what;
    keys.push_back(static_cast<long long>(rows[k]) * n + cols[k]);
  }
  std::sort(keys.begin(), keys.end());
  ASSERT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end()) << what << ": an entry repeats";

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double sigma = 0.5 + 0.5 * std::abs(unit(rng));
  Eigen::VectorXd lambda(m);
  for (int r = 0; r < m; ++r) lambda(r) = unit(rng);
  std::vector<double> values(rows.size());
  ASSERT_TRUE(nlp.hessianValues(z.data(), sigma, lambda.data(), values.data())) << what;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < values.size(); ++k) {
    H(rows[k], cols[k]) = values[k];
    H(cols[k], rows[k]) = values[k];
  }
  Eigen::VectorXd lo(n), hi(n);
  nlp.variableBounds(lo, hi);
  double worst = 0.0;
  int worst_row = 0, worst_col = 0;
  for (int i = 0; i < n; ++i) {
    const double step = 1e-5 * std::max(std::min(hi(i) - lo(i), 2.0), 1e-6);
    const double zi = z(i);
    z(i) = zi + step;
    const Eigen::VectorXd gp = lagrangianGradient(nlp, z, sigma, lambda);
    z(i) = zi - step;
    const Eigen::VectorXd gm = lagrangianGradient(nlp, z, sigma, lambda);
    z(i) = zi;
    ASSERT_TRUE(gp.allFinite() && gm.allFinite()) << what << ": variable " << i;
    const double noise = std::numeric_limits<double>::epsilon() *
                         std::max(gp.lpNorm<Eigen::Infinity>(), gm.lpNorm<Eigen::Infinity>()) / step;
    for (int r = 0; r < n; ++r) {
      const double fd = (gp(r) - gm(r)) / (2 * step);
      const double err = std::abs(H(r, i) - fd) / (1e-6 * (1.0 + std::abs(H(r, i))) + 100.0 * noise);
      if (err > worst) worst = err, worst_row = r, worst_col = i;
    }
  }
  EXPECT_LT(worst, 1.0) << what << ": row " << worst_row << " col " << worst_col << " H "
                        << H(worst_row, worst_col);
}

}  // namespace coopt::testing
