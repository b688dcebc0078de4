// coopt/nlp.h: a smooth nonlinear program
//   minimize F(z)  subject to  z_l <= z <= z_u,  g_l <= G(z) <= g_u,
// with a sparse constraint Jacobian whose pattern is fixed and, optionally, the exact Hessian
// of the Lagrangian L = sigma F(z) + lambda^T G(z) with a fixed pattern too, and, optionally,
// scale factors for a solver to work in. The solver adapters see only this interface: they
// know no physics and no collocation.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace coopt {

class Nlp {
 public:
  virtual ~Nlp() = default;

  virtual int numVariables() const = 0;
  virtual int numConstraints() const = 0;
  virtual void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const = 0;
  virtual void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const = 0;
  virtual Eigen::VectorXd initialPoint() const = 0;

  /// Row and column of each Jacobian non-zero; the order of jacobianValues().
  virtual const std::vector<int>& jacobianRows() const = 0;
  virtual const std::vector<int>& jacobianCols() const = 0;

  // Evaluations return false when the value is not finite at z (the solver then
  // shortens its step); they never throw for that reason.
  virtual bool objective(const double* z, double& value) = 0;
  virtual bool objectiveGradient(const double* z, double* gradient) = 0;
  virtual bool constraints(const double* z, double* values) = 0;
  virtual bool jacobianValues(const double* z, double* values) = 0;

  /// Whether hessianValues() is available; without it a solver approximates the Hessian.
  virtual bool hasHessian() const { return false; }
  /// Row and column (row >= col: the lower triangle) of each non-zero of the Hessian of
  /// the Lagrangian, each pair once; the order of hessianValues().
  virtual const std::vector<int>& hessianRows() const { return no_entries_; }
  virtual const std::vector<int>& hessianCols() const { return no_entries_; }
  /// sigma * d^2 F/dz^2 + sum_r lambda[r] * d^2 G_r/dz^2 at z (lambda: numConstraints()).
  virtual bool hessianValues(const double* /*z*/, double /*sigma*/, const double* /*lambda*/,
                             double* /*values*/) {
    return false;
  }

  /// Scale factors a solver may work with instead of the problem's own units: it then
  /// solves for s_z z with s_F F and s_G G (each factor positive and finite). One for the
  /// objective, one per variable (numVariables()), one per constraint (numConstraints()).
  /// Returns false, leaving them untouched, when the NLP proposes none (the default).
  virtual bool scaleFactors(double& /*objective*/, Eigen::Ref<Eigen::VectorXd> /*variables*/,
                            Eigen::Ref<Eigen::VectorXd> /*constraints*/) const {
    return false;
  }

 private:
  std::vector<int> no_entries_;
};

}  // namespace coopt
