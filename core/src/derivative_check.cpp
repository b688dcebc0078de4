#include "coopt/derivative_check.h"

#include "coopt/design_collocation.h"

#include <algorithm>
#include <cmath>

namespace coopt {
namespace {

// Everything differenced at one point: F, grad F, G, and grad L = sigma grad F + J^T lambda.
struct Values {
  double f = 0.0;
  Eigen::VectorXd gradient, g, jacobian, lagrangian_gradient;  ///< jacobian: the pattern's values
};

template <class Program>
bool evaluate(Program& nlp, const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
              Values& v) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  v.gradient.resize(n);
  v.g.resize(m);
  v.jacobian.resize(static_cast<Eigen::Index>(nlp.jacobianRows().size()));
  if (!nlp.objective(z.data(), v.f) || !nlp.objectiveGradient(z.data(), v.gradient.data()) ||
      !nlp.constraints(z.data(), v.g.data()) || !nlp.jacobianValues(z.data(), v.jacobian.data()))
    return false;
  v.lagrangian_gradient = sigma * v.gradient;
  for (Eigen::Index k = 0; k < v.jacobian.size(); ++k)
    v.lagrangian_gradient(nlp.jacobianCols()[k]) += lambda(nlp.jacobianRows()[k]) * v.jacobian(k);
  return true;
}

// The worst entries seen so far, kept sorted and short; labels are made only for these.
class Worst {
 public:
  explicit Worst(int count) : count_(count) {}
  void offer(double error, double exact, double difference, char kind, int row, int col) {
    if (count_ <= 0 || (static_cast<int>(entries_.size()) == count_ && error <= entries_.back().error)) return;
    entries_.push_back({error, exact, difference, kind, row, col});
    std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) { return a.error > b.error; });
    if (static_cast<int>(entries_.size()) > count_) entries_.pop_back();
  }
  template <class Program>
  std::vector<DerivativeError> named(const Program& nlp, const double* z) const {
    std::vector<DerivativeError> out;
    for (const Entry& e : entries_) {
      // A gradient entry's variable is its row (the gradient is compared as one column).
      const std::string var = nlp.variableLabel(e.kind == 'g' ? e.row : e.col, z);
      std::string what;
      if (e.kind == 'g') what = "d(objective)/d(" + var + ")";
      if (e.kind == 'J') what = "d(" + nlp.constraintLabel(e.row, z) + ")/d(" + var + ")";
      if (e.kind == 'H') what = "d2(Lagrangian)/d(" + nlp.variableLabel(e.row, z) + ")d(" + var + ")";
      out.push_back({e.error, e.exact, e.difference, what});
    }
    return out;
  }

 private:
  struct Entry {
    double error, exact, difference;
    char kind;
    int row, col;
  };
  int count_;
  std::vector<Entry> entries_;
};

// Compares one column of exact values with its differences in the NLP's scaled units
// (weights(i) = the entry's row scale times its column's): there every quantity is of order
// one, so an error relative to max(1, |exact|, |difference|) ignores what rounding leaves in
// entries that are zero in truth. Returns the largest error.
double compareColumn(const Eigen::VectorXd& exact, const Eigen::VectorXd& difference, const Eigen::VectorXd& weights,
                     char kind, int col, Worst& worst) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < exact.size(); ++i) {
    const double a = exact(i) * weights(i), d = difference(i) * weights(i);
    const double error = std::isfinite(a) && std::isfinite(d) ? std::abs(a - d) / std::max({1.0, std::abs(a), std::abs(d)})
                                                              : INFINITY;
    if (error > 1e-12) worst.offer(error, exact(i), difference(i), kind, static_cast<int>(i), col);
    largest = std::max(largest, error);
  }
  return largest;
}

// Either NLP: both name their rows and columns in the problem's terms.
template <class Program>
DerivativeCheck checkProgram(Program& nlp, const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                             const DerivativeCheckOptions& options) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  DerivativeCheck check;
  check.tolerance = options.tolerance;
  Values at;
  if (!evaluate(nlp, z, sigma, lambda, at)) {
    check.finite = false;
    return check;
  }
  // The exact derivatives, dense: the Jacobian by columns, the Hessian mirrored from its
  // lower triangle.
  Eigen::VectorXd hess(nlp.hessianRows().size());
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(m, n), hessian = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 0; k < at.jacobian.size(); ++k)
    jacobian(nlp.jacobianRows()[k], nlp.jacobianCols()[k]) += at.jacobian(k);
  const bool has_hessian = nlp.hasHessian() && nlp.hessianValues(z.data(), sigma, lambda.data(), hess.data());
  for (Eigen::Index k = 0; has_hessian && k < hess.size(); ++k) {
    const int r = nlp.hessianRows()[k], c = nlp.hessianCols()[k];
    hessian(r, c) += hess(k);
    if (r != c) hessian(c, r) += hess(k);
  }
  // The scaled units: each variable by 1 / its typical magnitude, each row by its own factor.
  double objective_scale = 1.0;
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n), constraint_scale = Eigen::VectorXd::Ones(m);
  nlp.scaleFactors(objective_scale, scale, constraint_scale);

  Worst worst_jacobian(options.worst), worst_hessian(options.worst), worst_gradient(options.worst);
  Eigen::VectorXd gradient_difference(n);
  Values plus, minus;
  for (int j = 0; j < n; ++j) {
    const double h = options.relative_step * std::max(1.0 / scale(j), 1e-3 * std::abs(z(j)));
    Eigen::VectorXd zp = z, zm = z;
    zp(j) += h;
    zm(j) -= h;
    if (!evaluate(nlp, zp, sigma, lambda, plus) || !evaluate(nlp, zm, sigma, lambda, minus)) {
      check.finite = false;
      continue;
    }
    gradient_difference(j) = (plus.f - minus.f) / (2.0 * h);
    check.jacobian_error =
        std::max(check.jacobian_error, compareColumn(jacobian.col(j), (plus.g - minus.g) / (2.0 * h),
                                                     constraint_scale / scale(j), 'J', j, worst_jacobian));
    if (has_hessian)
      check.hessian_error = std::max(
          check.hessian_error,
          compareColumn(hessian.col(j), (plus.lagrangian_gradient - minus.lagrangian_gradient) / (2.0 * h),
                        objective_scale * scale.cwiseInverse() / scale(j), 'H', j, worst_hessian));
  }
  // The gradient as one column: its entries share the objective's scale.
  check.gradient_error =
      compareColumn(at.gradient, gradient_difference, objective_scale * scale.cwiseInverse(), 'g', 0, worst_gradient);
  check.worst_gradient = worst_gradient.named(nlp, z.data());
  check.worst_jacobian = worst_jacobian.named(nlp, z.data());
  check.worst_hessian = worst_hessian.named(nlp, z.data());
  return check;
}

}  // namespace

DerivativeCheck checkDerivatives(PhaseCollocation& nlp, const Eigen::VectorXd& z, double sigma,
                                 const Eigen::VectorXd& lambda, const DerivativeCheckOptions& options) {
  return checkProgram(nlp, z, sigma, lambda, options);
}

DerivativeCheck checkDerivatives(DesignCollocation& nlp, const Eigen::VectorXd& z, double sigma,
                                 const Eigen::VectorXd& lambda, const DerivativeCheckOptions& options) {
  return checkProgram(nlp, z, sigma, lambda, options);
}

}  // namespace coopt
