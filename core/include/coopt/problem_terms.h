// coopt/problem_terms.h: the problem language beyond bounds and linear boundary rows: path,
// boundary (event), design and integral constraints and Mayer costs, each named and each a
// TermFunction (coopt/term_function.h) written once as a templated functor. A problem adds
// them by name:
//
//   coopt::addPathConstraint(problem, "clearance", Clearance{}, /*lower=*/0.01, /*upper=*/kInf);
//   coopt::addDesignConstraint(problem, "total_mass", TotalMass{}, 0.0, 0.06, "kg");
//   coopt::addIntegralConstraint(problem, "energy", InputPower{}, 0.0, 5.0, "J");
//   coopt::addMayerCost(problem, "mass", TotalMassCost{}, /*weight=*/0.0);
//   coopt::addPeriodicity(problem, "periodic", {0, 1});   // x_N[i] = x_0[i]
//
// How each is transcribed (PhaseCollocation):
//   path       g(x, u, p, t) within [lower, upper] at every node: the knots and each
//              transcription's interior nodes (lglN); t is the node's time, linear in the steps.
//              Compressed hermite-simpson has no interior node, so its cubic may cut through
//              g between the knots (the verification samples g there and fails when it
//              does, coopt/bound_check.h): PathConstraint::at_midpoints adds g at each
//              interval's midpoint too; lgl3, the same rule in separated form, has the
//              midpoint as a node.
//   boundary   psi(x_0, x_N, p, t_f) within [lower, upper], once.
//   design     c(p) within [lower, upper], once.
//   integral   int_0^t_f L(x, u, p, t) dt within [lower, upper]: a state e with e' = L,
//              e(0) = 0, appended to the plant, and the boundary constraint e(t_f) in
//              [lower, upper]. Its defects integrate L by the transcription's own rule
//              (Simpson with the Hermite midpoint, the Lobatto weights for lglN), the
//              re-simulation checks it like any state, and it is plotted and saved as one.
//   Mayer      weight * phi(x_0, x_N, p, t_f) added to the objective; a running cost
//              weight * int L dt is an integral state with a Mayer term on its final value.
// Every weight is settable by name (`--set cost.NAME_weight=W`), every constraint's bounds
// too (`--set constraint.NAME=LO:HI`).
//
// Pitfalls:
//  1. A functor reads the plant's first kStates states and first kParams parameters: fewer
//     than the plant's is allowed (integral states come last, and the sensitivity report
//     appends model constants to p). A path function's kInputs must equal the plant's.
//  2. An integrand that reads t adds a clock state (t' = 1, t(0) = 0) to the plant, once.
//  3. Bounds of 1e20 or more mean none (as Ipopt reads them); use coopt::kInf.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopt/term_function.h"

namespace coopt {

struct TrajectoryProblem;

/// "No bound" for the terms' lower and upper limits.
constexpr double kInf = 1e20;

/// A named function of the trajectory within bounds (one per output).
struct NamedConstraint {
  std::string name;                         ///< unique among the problem's constraints
  std::shared_ptr<const TermFunction> function;
  Eigen::VectorXd lower, upper;             ///< one per output; +-kInf for none
  std::string unit;                         ///< the outputs' SI unit, for reports
  std::string description;                  ///< e.g. "integral of u^2 dt", for describe
};

/// g(x, u, p, t) at every node.
struct PathConstraint : NamedConstraint {
  /// Hermite-Simpson (compressed) only: also enforce g at each interval's midpoint, on the
  /// Hermite cubic's c (3.7) and the input's mean, a row per output and interval. g must not
  /// read t there. The other transcriptions need no such rows: lglN's interior nodes are
  /// nodes (lgl3's is the midpoint), and the trapezoid has none.
  bool at_midpoints = false;
};
/// psi(x_0, x_N, p, t_f), once; integral constraints are of this kind, on their state.
struct BoundaryConstraint : NamedConstraint {
  /// The integral state it bounds (index into the plant's states), or -1.
  int integral_state = -1;
};
/// c(p), once.
struct DesignConstraint : NamedConstraint {};

/// weight * phi(x_0, x_N, p, t_f) in the objective.
struct MayerTerm {
  std::string name;                              ///< unique among the problem's cost terms
  std::shared_ptr<const TermFunction> function;  ///< kBoundary, one output
  double weight = 1.0;                           ///< settable as cost.NAME_weight
  std::string description;
};

// Adders: each validates the sizes against the problem's plant and throws
// std::invalid_argument naming the term when they do not fit.
void addPathConstraint(TrajectoryProblem& problem, const std::string& name, std::shared_ptr<const TermFunction> g,
                       Eigen::VectorXd lower, Eigen::VectorXd upper, const std::string& unit = "");
void addBoundaryConstraint(TrajectoryProblem& problem, const std::string& name,
                           std::shared_ptr<const TermFunction> psi, Eigen::VectorXd lower, Eigen::VectorXd upper,
                           const std::string& unit = "");
void addDesignConstraint(TrajectoryProblem& problem, const std::string& name, std::shared_ptr<const TermFunction> c,
                         Eigen::VectorXd lower, Eigen::VectorXd upper, const std::string& unit = "");
void addMayerCost(TrajectoryProblem& problem, const std::string& name, std::shared_ptr<const TermFunction> phi,
                  double weight, const std::string& description = "");
/// int L dt within [lower, upper] (see above); returns the index of its state.
int addIntegralConstraint(TrajectoryProblem& problem, const std::string& name,
                          std::shared_ptr<const TermFunction> integrand, double lower, double upper,
                          const std::string& unit = "");
/// weight * int L dt in the objective: an integral state (unbounded) and a Mayer term on it.
int addRunningCost(TrajectoryProblem& problem, const std::string& name, std::shared_ptr<const TermFunction> integrand,
                   double weight, const std::string& description = "");
/// x_N[i] - x_0[i] = 0 for each of `states` (a gait, a periodic orbit).
void addPeriodicity(TrajectoryProblem& problem, const std::string& name, const std::vector<int>& states);
/// lower <= x_0[state] <= upper (initial) or x_N[state] (final): an inequality on a boundary state.
void addBoundaryStateBounds(TrajectoryProblem& problem, const std::string& name, bool final, int state,
                            double lower, double upper);

// The same from functors (the contracts are in coopt/term_function.h); scalar bounds apply
// to every output.
template <typename F>
void addPathConstraint(TrajectoryProblem& problem, const std::string& name, F g, double lower, double upper,
                       const std::string& unit = "") {
  addPathConstraint(problem, name, makePathFunction(g), Eigen::VectorXd::Constant(F::kOutputs, lower),
                    Eigen::VectorXd::Constant(F::kOutputs, upper), unit);
}
template <typename F>
void addBoundaryConstraint(TrajectoryProblem& problem, const std::string& name, F psi, double lower, double upper,
                           const std::string& unit = "") {
  addBoundaryConstraint(problem, name, makeBoundaryFunction(psi), Eigen::VectorXd::Constant(F::kOutputs, lower),
                        Eigen::VectorXd::Constant(F::kOutputs, upper), unit);
}
template <typename F>
void addDesignConstraint(TrajectoryProblem& problem, const std::string& name, F c, double lower, double upper,
                         const std::string& unit = "") {
  addDesignConstraint(problem, name, makeDesignFunction(c), Eigen::VectorXd::Constant(F::kOutputs, lower),
                      Eigen::VectorXd::Constant(F::kOutputs, upper), unit);
}
template <typename F>
void addMayerCost(TrajectoryProblem& problem, const std::string& name, F phi, double weight,
                  const std::string& description = "") {
  addMayerCost(problem, name, makeMayerCost(phi), weight, description);
}
template <typename F>
int addIntegralConstraint(TrajectoryProblem& problem, const std::string& name, F integrand, double lower,
                          double upper, const std::string& unit = "") {
  return addIntegralConstraint(problem, name, makeIntegrand(integrand), lower, upper, unit);
}
template <typename F>
int addRunningCost(TrajectoryProblem& problem, const std::string& name, F integrand, double weight,
                   const std::string& description = "") {
  return addRunningCost(problem, name, makeIntegrand(integrand), weight, description);
}

/// Throws std::invalid_argument naming the first term that does not fit the problem's plant
/// (kind, sizes, bounds); validate() (coopt/trajectory_problem.h) calls it.
void validateTerms(const TrajectoryProblem& problem);

/// A boundary function psi = A_0 x_0 + A_N x_N (rows x numStates each): periodicity and
/// boundary-state bounds. Linear, so its derivatives are its matrices.
std::shared_ptr<const TermFunction> linearBoundaryFunction(Eigen::MatrixXd a0, Eigen::MatrixXd aN, int num_params);

}  // namespace coopt
