// PhaseCollocation's proposed scale factors (Nlp::scaleFactors), apart from the
// evaluations: the rule is here and nowhere else.
#include <algorithm>
#include <cmath>
#include <map>

#include "coopt/phase_collocation.h"
#include "coopt/typical_magnitude.h"
#include "term_rows.h"

namespace coopt {

bool PhaseCollocation::scaleFactors(double& objective, Eigen::Ref<Eigen::VectorXd> variables,
                                     Eigen::Ref<Eigen::VectorXd> constraints) const {
  const Eigen::VectorXd z0 = initialPoint();
  Eigen::VectorXd lower(num_vars_), upper(num_vars_);
  variableBounds(lower, upper);
  const auto largestGuess = [&](int first, int count, int step) {
    double largest = 0.0;
    for (int k = 0; k < count; ++k) largest = std::max(largest, std::abs(z0(first + k * step)));
    return largest;
  };
  // A state, input, parameter or step is one quantity at every node (or interval), with
  // the same bounds everywhere: one typical magnitude each, over its whole guess.
  Eigen::VectorXd node_typical(stride()), param_typical(np_);
  for (int c = 0; c < stride(); ++c)
    node_typical(c) = typicalMagnitude(lower(c), upper(c), largestGuess(c, nodes_, stride()));
  for (int j = 0; j < np_; ++j) {
    const int at = paramOffset() + j;
    param_typical(j) = typicalMagnitude(lower(at), upper(at), largestGuess(at, 1, 1));
  }
  const double step_typical =
      typicalMagnitude(lower(stepOffset()), upper(stepOffset()), largestGuess(stepOffset(), num_steps_, 1));
  for (int n = 0; n < nodes_; ++n) variables.segment(nodeOffset(n), stride()) = node_typical.cwiseInverse();
  variables.segment(paramOffset(), np_) = param_typical.cwiseInverse();
  variables.tail(num_steps_).setConstant(1.0 / step_typical);

  // Every transcription's defect rows are rates, (change of x_j) / h - f_j (eq. 3.9, and
  // the Lobatto rows): a step times one is in x_j's own unit, so the row takes x_j's scale
  // times the typical step. (x_j's scale alone leaves the defects 1/h too large against
  // the boundary rows: 102 iterations for the bat instead of 40.)
  // A bounded midpoint state (CollocationOptions::bound_midpoints) is a state: its scale.
  // A path constraint at a midpoint (PathConstraint::at_midpoints): by its bounds.
  const int rows = defect_->rows(), terms = defect_->midpointConstraintRows();
  for (int r = 0; r < defect_rows_; ++r) {
    if (r % rows >= rows - terms) {
      const auto [c, output] = midpointConstraint(r % rows - (rows - terms));
      constraints(r) = 1.0 / typicalMagnitude(c->lower(output), c->upper(output), 0.0);
      continue;
    }
    constraints(r) = (isDefectRow(r) ? step_typical * stepFactor(r / rows) : 1.0) / node_typical(r % nx_);
  }
  // A boundary row A x = b: the size of A x at the typical magnitudes (a unit row on x_j
  // takes x_j's scale). The duration row: a sum of typical steps.
  int row = defect_rows_;
  for (const LinearKnotConstraint* bc : {&problem_.initial, &problem_.final})
    for (int r = 0; r < bc->rows(); ++r, ++row) {
      const double typical = bc->A.row(r).cwiseAbs().dot(node_typical.head(nx_));
      constraints(row) = typical > 0.0 ? 1.0 / typical : 1.0;
    }
  if (num_steps_ > 1) constraints(row) = 1.0 / (num_steps_ * step_typical);
  // A term's row (coopt/problem_terms.h): one typical magnitude per constraint output, from
  // its bounds and its largest value at the guess over the nodes, as for a variable.
  if (num_cons_ > term_row0_) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(num_cons_);
    terms_->constraints(z0.data(), g.data());
    std::map<std::pair<const NamedConstraint*, int>, double> largest;
    for (int r = term_row0_; r < num_cons_; ++r) {
      const TermRow& t = term_rows_[r - term_row0_];
      double& l = largest[{t.constraint, t.output}];
      if (std::isfinite(g(r))) l = std::max(l, std::abs(g(r)));
    }
    for (int r = term_row0_; r < num_cons_; ++r) {
      const TermRow& t = term_rows_[r - term_row0_];
      constraints(r) = 1.0 / typicalMagnitude(t.constraint->lower(t.output), t.constraint->upper(t.output),
                                              largest[{t.constraint, t.output}]);
    }
  }
  // The objective as it is: scaling it by its value at the guess measured worse (bat: 47
  // iterations instead of 40; 0.1 and 0.01 worse still, and cart-pole then stops elsewhere).
  objective = 1.0;
  return true;
}

Eigen::VectorXd PhaseCollocation::typicalMagnitudes() const {
  double objective = 1.0;
  Eigen::VectorXd variables(num_vars_), constraints(num_cons_);
  scaleFactors(objective, variables, constraints);
  return variables.cwiseInverse();
}

}  // namespace coopt
