// PhaseCollocation and the problem language (coopt/problem_terms.h): where each term's
// arguments live among the decision variables. The rows themselves, their derivatives and
// patterns are TermRows' (term_rows.h); this file only knows the layout of z.
#include <algorithm>
#include <numeric>

#include "coopt/phase_collocation.h"
#include "term_rows.h"

namespace coopt {

PhaseCollocation::~PhaseCollocation() = default;

int PhaseCollocation::paramColumn(int n, int j) const {
  // Augmented: node n's own copy of alpha, right after the problem's states.
  return options_.formulation == ParamFormulation::kAugmented ? nodeOffset(n) + base_nx_ + j : paramOffset() + j;
}

std::vector<std::pair<int, double>> PhaseCollocation::nodeTime(int n) const {
  // t_n = (sum of the steps before its interval) + tau_j h_i: linear in the steps.
  const int i = std::min(n / (s_ - 1), numIntervals() - 1);
  const double tau = defect_->nodes()(n - firstNode(i));
  std::vector<std::pair<int, double>> t;
  if (num_steps_ == 1) {  // sum_{k<i} c_k + tau c_i; i + tau on a uniform mesh
    double before = 0.0;
    for (int k = 0; k < i; ++k) before += step_scale_[k];
    if (before + tau * step_scale_[i] != 0.0) t.emplace_back(stepColumn(0), before + tau * step_scale_[i]);
    return t;
  }
  for (int k = 0; k < i; ++k) t.emplace_back(stepColumn(k), 1.0);
  if (tau != 0.0) t.emplace_back(stepColumn(i), tau);
  return t;
}

std::vector<std::pair<int, double>> PhaseCollocation::finalTime() const {
  if (num_steps_ == 1) return {{stepColumn(0), std::accumulate(step_scale_.begin(), step_scale_.end(), 0.0)}};
  std::vector<std::pair<int, double>> t;
  for (int k = 0; k < num_steps_; ++k) t.emplace_back(stepColumn(k), 1.0);
  return t;
}

void PhaseCollocation::addTerms() {
  terms_ = std::make_unique<detail::TermRows>();
  term_row0_ = num_cons_;
  const TrajectoryProblem& p = original_;
  int row = num_cons_;
  const auto one = [](int col) { return detail::LinearArgument{{col, 1.0}}; };
  const auto rowsOf = [&](const char* kind, const NamedConstraint& c, int node) {
    for (int r = 0; r < c.function->numOutputs(); ++r) term_rows_.push_back(TermRow{kind, &c, r, node});
  };
  // Path constraints at every node: [x | u | p | t] of that node.
  for (int n = 0; n < nodes_; ++n)
    for (const PathConstraint& c : p.path_constraints) {
      const TermFunction& g = *c.function;
      std::vector<detail::LinearArgument> args;
      for (int i = 0; i < g.numStates(); ++i) args.push_back(one(nodeOffset(n) + i));
      for (int i = 0; i < g.numInputs(); ++i) args.push_back(one(nodeOffset(n) + nx_ + i));
      for (int j = 0; j < g.numParams(); ++j) args.push_back(one(paramColumn(n, j)));
      args.push_back(nodeTime(n));
      terms_->add(g, std::move(args), row);
      rowsOf("path", c, n);
      row += g.numOutputs();
    }
  // [x_0 | x_N | p | t_f]; p from the first knot's copy when augmented (all are equal).
  const auto boundaryArgs = [&](const TermFunction& f) {
    std::vector<detail::LinearArgument> args;
    for (int i = 0; i < f.numStates(); ++i) args.push_back(one(knotOffset(0) + i));
    for (int i = 0; i < f.numStates(); ++i) args.push_back(one(knotOffset(knots_ - 1) + i));
    for (int j = 0; j < f.numParams(); ++j) args.push_back(one(paramColumn(0, j)));
    args.push_back(finalTime());
    return args;
  };
  for (const BoundaryConstraint& c : p.boundary_constraints) {
    terms_->add(*c.function, boundaryArgs(*c.function), row);
    rowsOf(c.integral_state >= 0 ? "integral" : "boundary", c, -1);
    row += c.function->numOutputs();
  }
  for (const DesignConstraint& c : p.design_constraints) {
    std::vector<detail::LinearArgument> args;
    for (int j = 0; j < c.function->numParams(); ++j) args.push_back(one(paramColumn(0, j)));
    terms_->add(*c.function, std::move(args), row);
    rowsOf("design", c, -1);
    row += c.function->numOutputs();
  }
  for (const MayerTerm& m : p.mayer_terms) terms_->add(*m.function, boundaryArgs(*m.function), -1, m.weight);
  num_cons_ = row;
}

PhaseCollocation::TermRow PhaseCollocation::termRow(int row) const { return term_rows_.at(row - term_row0_); }

Eigen::VectorXd PhaseCollocation::mayerValues(const double* z) const {
  const int m = static_cast<int>(original_.mayer_terms.size()), first = terms_->numInstances() - m;
  Eigen::VectorXd values(m);
  for (int k = 0; k < m; ++k) terms_->evaluate(first + k, z, &values(k));
  return values;
}

}  // namespace coopt
