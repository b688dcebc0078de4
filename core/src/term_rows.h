// term_rows.h (private to coopt::core): the problem language's terms (coopt/problem_terms.h)
// as NLP rows and objective terms. Each instance is a TermFunction whose arguments are linear
// in the decision variables, arg_a = sum_k c_k z[col_k] (a state at a node is one z entry; a
// node's time or t_f is a sum of steps), so its Jacobian is J M and its Hessian M^T H M,
// entries kept only where the traced pattern allows. It knows no physics and no
// collocation: PhaseCollocation builds the maps (phase_collocation_terms.cpp).
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "coopt/term_function.h"

namespace coopt::detail {

/// sum of coefficient * z[column].
using LinearArgument = std::vector<std::pair<int, double>>;

class TermRows {
 public:
  /// A constraint instance writes rows [row, row + outputs); a cost instance (row < 0) adds
  /// weight * its one output to the objective.
  void add(const TermFunction& f, std::vector<LinearArgument> args, int row, double weight = 1.0);
  bool empty() const { return instances_.empty(); }
  int numInstances() const { return static_cast<int>(instances_.size()); }
  int instanceRow(int k) const { return instances_[k].row; }

  /// Appends the constraint instances' Jacobian entries (row, column), each once.
  void jacobianPattern(std::vector<int>& rows, std::vector<int>& cols);
  /// Registers the lower-triangle Hessian entries (row >= column) through `entry`, which
  /// returns the index of (row, column) among the NLP's Hessian values, adding it if new.
  void hessianPattern(const std::function<int(int, int)>& entry);

  /// The constraint rows' values into g (indexed by absolute row).
  bool constraints(const double* z, double* g);
  /// The cost instances' weighted sum.
  bool objective(const double* z, double& value);
  bool addGradient(const double* z, double* gradient);
  /// The Jacobian entries in jacobianPattern()'s order.
  bool jacobian(const double* z, double* values);
  /// Adds sigma * costs'' + lambda . constraints'' at the registered entries.
  bool addHessian(const double* z, double sigma, const double* lambda, double* values);
  /// Instance k's outputs at z.
  void evaluate(int k, const double* z, double* out);

 private:
  struct Instance {
    const TermFunction* f;
    std::vector<LinearArgument> args;
    int row;
    double weight;
    DerivativePattern pattern;
  };
  struct Contribution {  // value(instance, a, b) * coefficient -> slot
    int instance, r, a, b;
    double coefficient;
    int slot;
  };
  void gather(const Instance& in, const double* z);

  std::vector<Instance> instances_;
  std::vector<Contribution> jacobian_, hessian_;
  int jacobian_entries_ = 0;
  // Workspace.
  Eigen::VectorXd args_, out_, weights_;
  Eigen::MatrixXd jac_, hess_;
};

}  // namespace coopt::detail
