// coopt/program_constraint.h: a constraint on any named decision variables of a co-design
// program (coopt/co_design_problem.h): a phase's state or input at a knot, a design
// parameter, a phase's duration. It is how a user ties what no single phase can: a phase's
// final state against the design, two phases' durations, a state of one task against another's.
// Written once as a functor with one templated call operator, differentiated like the
// dynamics (exact Jacobian with ceres::Jet, exact Hessian with coopt::HessianJet):
//
//   struct ReachAtLength {  // x_N(q) - l = 0: the phase ends where the design puts the target
//     static constexpr int kArguments = 2, kOutputs = 1;
//     template <typename T>
//     void operator()(const T* v, T* c) const { c[0] = v[0] - v[1]; }
//   };
//   problem.constraints.push_back(coopt::makeProgramConstraint(
//       "reach", ReachAtLength{},
//       {coopt::ProgramVariable::state("swing", "q", coopt::kLastKnot), coopt::ProgramVariable::design("length")},
//       Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)));
//   coopt::DesignCollocation nlp(problem);
//   const coopt::ConstraintBinding& reach = nlp.binding("reach");   // its rows, by name
//   double lambda = reach.multipliers(result.constraint_multipliers)(0);
//
// Pitfalls:
//  1. The variables are named, and found once when the program is built (DesignCollocation
//     throws std::invalid_argument naming one that no phase has); nothing is looked up while
//     evaluating.
//  2. A knot counts from 0; a negative one counts from the end (kLastKnot = -1 is t_f).
//  3. In the augmented formulation a design parameter is the first knot's copy (all are
//     equal at a solution).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "coopt/term_function.h"

namespace coopt {

/// The last knot of a phase (ProgramVariable::knot).
constexpr int kLastKnot = -1;

/// One decision variable of a co-design program, by what it is.
struct ProgramVariable {
  enum class Kind { kState, kInput, kDesign, kDuration };
  Kind kind = Kind::kDesign;
  /// The phase (task) by name; empty: the first phase.
  std::string phase;
  /// The state, input or design parameter by name (the plant's names); unused for a duration.
  std::string name;
  /// kState and kInput: the knot, from 0; a negative knot counts from the end (kLastKnot).
  int knot = 0;

  static ProgramVariable state(std::string phase, std::string name, int knot) {
    return {Kind::kState, std::move(phase), std::move(name), knot};
  }
  static ProgramVariable input(std::string phase, std::string name, int knot) {
    return {Kind::kInput, std::move(phase), std::move(name), knot};
  }
  static ProgramVariable design(std::string name) { return {Kind::kDesign, "", std::move(name), 0}; }
  static ProgramVariable duration(std::string phase) { return {Kind::kDuration, std::move(phase), "", 0}; }
};

/// lower <= function(variables) <= upper. function takes one argument per variable, in order
/// (TermArguments::kDesign layout: a flat vector).
struct ProgramConstraint {
  std::string name;  ///< unique in the program; names its rows in reports and labels
  std::shared_ptr<const TermFunction> function;
  std::vector<ProgramVariable> variables;
  Eigen::VectorXd lower, upper;  ///< one per output
};

/// The rows a constraint was given in the program (DesignCollocation::binding).
struct ConstraintBinding {
  std::string name;
  int first_row = 0;  ///< its outputs' rows are first_row .. first_row + rows - 1
  int rows = 0;
  /// Its multipliers (or values, or anything per row) out of the program's whole vector.
  Eigen::VectorXd multipliers(const Eigen::VectorXd& per_row) const { return per_row.segment(first_row, rows); }
};

namespace detail {
// A program functor (kArguments, kOutputs, void(const T* v, T* out)) in the design layout.
template <typename F>
struct ProgramCall {
  static constexpr int kParams = F::kArguments, kOutputs = F::kOutputs;
  F f;
  template <typename T>
  void operator()(const T* v, T* out) const {
    f(v, out);
  }
};
}  // namespace detail

/// A constraint from a functor with kArguments (one per variable) and kOutputs.
template <typename F>
ProgramConstraint makeProgramConstraint(std::string name, F f, std::vector<ProgramVariable> variables,
                                        Eigen::VectorXd lower, Eigen::VectorXd upper) {
  return {std::move(name), makeDesignFunction(detail::ProgramCall<F>{f}), std::move(variables), std::move(lower),
          std::move(upper)};
}

}  // namespace coopt
