// coopt/ipopt_options.h: the Ipopt settings coopt exposes, with their defaults.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace coopt {

/// How a start with multipliers (IpoptSolver::solve's duals) begins. A start that already
/// meets the constraints to `feasible` is taken as this NLP's own optimum (a re-solve, --init
/// of the same problem): it is pushed off its bounds by `push` and stays where it is. One
/// that violates them more is a nearby problem's optimum (a sweep's neighbour, a coarser
/// mesh's): pushed by `moved_push`, under Ipopt's adaptive barrier with Mehrotra's probing,
/// so that the bounds whose activity changes let go within a few iterations. On the bat's
/// sweep of alpha_m that took a median of 13 iterations a point where the monotone barrier
/// from 1e-7 took 24 (docs/performance.md).
struct IpoptWarmStart {
  /// The largest constraint violation (unscaled, as Ipopt's constr_viol_tol) of a start taken as this NLP's optimum.
  double feasible = 1e-4;
  /// Ipopt's warm_start_bound_push, _bound_frac, _slack_bound_push, _slack_bound_frac and _mult_bound_push for such a start.
  double push = 1e-9;
  /// The same five for a start that violates the constraints.
  double moved_push = 3e-5;
};

struct IpoptOptions {
  /// Relative convergence tolerance (Ipopt "tol").
  double tolerance = 1e-8;
  /// Iteration limit (Ipopt "max_iter").
  int max_iterations = 3000;
  /// Hessian of the Lagrangian: "exact" (the NLP's own, Nlp::hessianValues; an NLP without
  /// one fails with kInvalidOption), "limited-memory" (Ipopt's L-BFGS), or "auto": exact
  /// when the NLP has one (PhaseCollocation does), else limited-memory.
  std::string hessian_approximation = "auto";
  /// "auto" (Nlp::scaleFactors, else gradient-based; fastest on the bat), "gradient-based" (Ipopt's own) or "off".
  std::string scaling = "auto";
  /// Ipopt "bound_relax_factor": each bound is relaxed by this times max(1, |bound|) in the
  /// solver's scaled units, i.e. times the variable's typical magnitude with auto scaling
  /// (solvers/ipopt/src/nlp_adapter.h). The answer rides the relaxed bound, and the
  /// verification allows 1e-8 (coopt/bound_check.h): 1e-9 keeps a margin of ten where
  /// Ipopt's 1e-8 would leave the bounds of cart_pole and mass_rail at 9.9e-9 and 9.7e-9,
  /// at no iteration on the bat (0 costs it 14).
  double bound_relax_factor = 1e-9;
  /// Ipopt "honor_original_bounds": "yes" moves the answer onto the original bounds
  /// afterwards, which breaks the defects of what rides a bound (cart_pole: 5.9e-7 against
  /// 1.7e-10). coopt returns the point Ipopt converged to, which meets the dynamics and
  /// keeps each bound to bound_relax_factor of its variable's typical magnitude.
  bool honor_original_bounds = false;
  /// MUMPS's workspace beyond its own estimate, in percent (Ipopt "mumps_mem_percent", whose
  /// 1000 clears 11 times the estimate at every factorisation: half the solve at K = 320).
  /// Ipopt doubles it whenever MUMPS runs short, so it must be at least 1.
  int mumps_mem_percent = 100;
  /// MUMPS's fill-reducing ordering (Ipopt "mumps_pivot_order"): 7 lets MUMPS choose, 0 is
  /// AMD, 5 METIS; 0 to 7. METIS may order the same matrix differently run to run.
  int mumps_pivot_order = 7;
  /// How a start with multipliers begins (see IpoptWarmStart).
  IpoptWarmStart warm_start;
  /// Ipopt's console output, 0 (silent) to 12.
  int print_level = 0;
  /// Any Ipopt option by name, value as text, applied after the fields above.
  std::vector<std::pair<std::string, std::string>> raw;
};

/// Throws std::invalid_argument naming the field that is out of range.
void validate(const IpoptOptions& options);

/// Parses "NAME=VALUE"; throws std::invalid_argument if there is no '=' or no name.
std::pair<std::string, std::string> parseRawOption(const std::string& text);

}  // namespace coopt
