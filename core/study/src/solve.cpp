// The one solve: a co-design program from its start to its verified report. A single
// problem is its one-phase program (study::solve of a TrajectoryProblem below).
#include "coopt/study/solve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "coopt/design_collocation.h"
#include "coopt/ipopt_solver.h"
#include "coopt/multiplier_places.h"
#include "coopt/phase_collocation.h"
#include "coopt/study/phase_chain.h"
#include "coopt/study/price_of_sharing.h"
#include "point_report.h"

namespace coopt::study {
namespace {

/// Ipopt's mumps_pivot_order for AMD.
constexpr int kAmdOrdering = 0;

// Multipliers for the Hessian's check where no solver has any yet: fixed, of both signs,
// none zero, so every constraint's second derivatives count.
Eigen::VectorXd checkMultipliers(int m) {
  Eigen::VectorXd lambda(m);
  for (int r = 0; r < m; ++r) lambda(r) = 0.5 + 0.5 * std::sin(1.0 + r) * (r % 2 ? -1.0 : 1.0);
  return lambda;
}

// Link l through the re-simulation: psi(x_l,sim(T_l), x_{l+1}(0), p), outside its bounds.
LinkCheck checkLink(const PhaseLink& link, const SolveReport& before, const SolveReport& after,
                    const Eigen::VectorXd& params) {
  LinkCheck check{link.name, std::numeric_limits<double>::infinity(),
                  std::max(before.problem.headline_tolerance, after.problem.headline_tolerance)};
  const TermFunction& f = *link.function;
  const Eigen::MatrixXd& simulated = before.verification.sample_x;
  if (!before.verification.finite || simulated.rows() == 0 || !after.hasIterate()) return check;
  const int ns = f.numStates();
  std::vector<double> args(f.numArguments(), 0.0), out(f.numOutputs());
  for (int i = 0; i < ns; ++i) {
    args[i] = simulated(simulated.rows() - 1, i);
    args[ns + i] = after.trajectory.x(0, i);
  }
  for (int j = 0; j < f.numParams(); ++j) args[2 * ns + j] = params(j);
  f.evaluate(args.data(), out.data());
  check.residual = 0.0;
  for (int r = 0; r < f.numOutputs(); ++r)
    check.residual = std::max({check.residual, link.lower(r) - out[r], out[r] - link.upper(r)});
  return check;
}

// A phase's multipliers from a nearby optimum's: as they are on its own layout, carried to
// this mesh from another mesh of the same transcription (coopt/multiplier_places.h), or none.
std::optional<NlpMultipliers> phaseMultipliers(const TrajectoryProblem& problem, const PhaseCollocation& phase,
                                               const SolutionMultipliers& given, bool& mapped) {
  mapped = false;
  const NlpLayout layout{problem.name, phase.numVariables(), phase.numConstraints(), phase.options()};
  if (sameLayout(given.layout, layout))
    return given.values.fits(layout.variables, layout.constraints) ? std::optional<NlpMultipliers>(given.values)
                                                                    : std::nullopt;
  if (!sameTranscription(given.layout, layout)) return std::nullopt;
  try {  // the layout they index (a saved file's: it may not be this problem's at all)
    const PhaseCollocation from(problem, given.layout.collocation);
    if (from.numVariables() != given.layout.variables || from.numConstraints() != given.layout.constraints)
      return std::nullopt;
    std::optional<NlpMultipliers> m = mapMultipliers(from.multiplierPlaces(), given.values, phase.multiplierPlaces());
    mapped = m.has_value();
    return m;
  } catch (const std::exception&) {  // no such layout here: the duals start as Ipopt's own
    return std::nullopt;
  }
}

// The program's multipliers from each task's and each link's own (a saved program's, or a
// coarser mesh's): every task's must index its own layout here or be carried to it, every
// link's fit its rows; nullopt otherwise. A
// design column's bound multipliers are the first task's (each task holds the program's).
std::optional<NlpMultipliers> assembledMultipliers(const CoDesignProblem& problem, DesignCollocation& nlp,
                                                   const ProgramStart& start, bool& mapped) {
  mapped = false;
  // The worst case's rows' multipliers are saved nowhere, and its saved tasks are re-solved
  // at the shared design (TaskReport::resolved_at_design): their duals are another NLP's.
  if (start.link_multipliers.size() != problem.links.size() || problem.combination == TaskCombination::kWorstCase)
    return std::nullopt;
  NlpMultipliers m{Eigen::VectorXd::Zero(nlp.numConstraints()), Eigen::VectorXd::Zero(nlp.numVariables()),
                   Eigen::VectorXd::Zero(nlp.numVariables())};
  for (int k = nlp.numTasks() - 1; k >= 0; --k) {  // the first task's design columns last: kept
    const PhaseCollocation& phase = nlp.task(k);
    const std::optional<SolutionMultipliers>& given = start.tasks[k].multipliers;
    bool carried = false;
    const std::optional<NlpMultipliers> own =
        given ? phaseMultipliers(problem.tasks[k].problem, phase, *given, carried) : std::nullopt;
    if (!own) return std::nullopt;
    mapped = mapped || carried;
    m.constraints.segment(nlp.firstTaskRow(k), phase.numConstraints()) = own->constraints;
    const std::vector<int>& columns = nlp.taskColumns(k);
    for (size_t c = 0; c < columns.size(); ++c) {
      m.lower(columns[c]) = own->lower(c);
      m.upper(columns[c]) = own->upper(c);
    }
  }
  for (size_t l = 0; l < problem.links.size(); ++l) {
    const ConstraintBinding& b = nlp.binding(problem.links[l].name);
    if (start.link_multipliers[l].size() != b.rows) return std::nullopt;
    m.constraints.segment(b.first_row, b.rows) = start.link_multipliers[l];
  }
  return m;
}

std::vector<CollocationOptions> collocationsOf(const CoDesignProblem& problem, const SolveOptions& options) {
  std::vector<CollocationOptions> collocation = tasksDefaults(problem);
  if (options.collocation) std::fill(collocation.begin(), collocation.end(), *options.collocation);
  return collocation;
}

// Where the solve starts, with the duals that start with it (they belong with their
// optimum's point, on its own rows and columns, or carried to this mesh's from another mesh
// of the same transcription). Sets r.start's record of it; returns the duals, or null.
const NlpMultipliers* placeStart(const CoDesignProblem& problem, DesignCollocation& nlp, const SolveOptions& options,
                                 const ProgramStart* start, std::optional<NlpMultipliers>& mapped, ProgramReport& r) {
  if (start && start->z.size() == nlp.numVariables() && start->z.allFinite()) {
    nlp.setInitialPoint(start->z);
    r.start.warm = r.start.near_optimum = true;
    const bool duals = start->multipliers.fits(nlp.numVariables(), nlp.numConstraints());
    r.start.with_multipliers = duals;
    return duals ? &start->multipliers : nullptr;
  }
  if (start && start->z.size() == 0 && static_cast<int>(start->tasks.size()) == nlp.numTasks()) {
    for (int k = 0; k < nlp.numTasks(); ++k) nlp.task(k).setInitialGuess(start->tasks[k].trajectory);
    r.start.warm = r.start.near_optimum = true;
    bool carried = false;
    mapped = assembledMultipliers(problem, nlp, *start, carried);
    r.start.multipliers_mapped = carried;
    r.start.with_multipliers = mapped.has_value();
    r.start.multipliers_unused = !mapped && std::any_of(start->tasks.begin(), start->tasks.end(),
                                                        [](const WarmPoint& w) { return w.multipliers.has_value(); });
    return mapped ? &*mapped : nullptr;
  }
  if (!options.warm_start) return nullptr;
  if (nlp.numTasks() != 1)
    throw std::invalid_argument("problem '" + problem.name + "': a warm start of one trajectory for a program of " +
                                std::to_string(nlp.numTasks()) + " tasks; it starts from a ProgramStart");
  PhaseCollocation& phase = nlp.task(0);
  const TrajectoryProblem& single = problem.tasks.front().problem;
  phase.setInitialGuess(*options.warm_start);
  const bool near = options.warm_start_kind == WarmStartKind::kNearbyOptimum;
  r.start.warm = true;
  r.start.near_optimum = near;
  if (!options.warm_multipliers) return nullptr;
  const NlpMultipliers* duals = nullptr;
  if (near) {
    bool carried = false;
    mapped = phaseMultipliers(single, phase, *options.warm_multipliers, carried);
    if (mapped) duals = &*mapped;
    r.start.multipliers_mapped = carried;
  }
  r.start.with_multipliers = duals != nullptr;
  r.start.multipliers_unused = duals == nullptr;
  return duals;
}

// One attempt from the start given (none: the problems' own guesses).
ProgramReport solveOnce(const CoDesignProblem& problem, const SolveOptions& options, const ProgramStart* start) {
  const std::vector<CollocationOptions> collocation = collocationsOf(problem, options);
  DesignCollocation nlp(problem, collocation);
  nlp.setThreads(options.threads);
  ProgramReport r;
  std::optional<NlpMultipliers> mapped;
  const NlpMultipliers* duals = placeStart(problem, nlp, options, start, mapped, r);
  const Eigen::VectorXd z0 = checkStartIsFinite(nlp, problem.name, r.start.warm);
  if (options.check_derivatives)
    r.derivatives_at_start = checkDerivatives(nlp, z0, 1.0, checkMultipliers(nlp.numConstraints()), options.derivative_check);

  IpoptOptions ipopt = r.start.near_optimum ? fromNearbyOptimum(options.ipopt, options.warm_mu_init) : options.ipopt;
  if (nlp.numTasks() > 1) ipopt.mumps_pivot_order = kAmdOrdering;  // solve.h, pitfall 5
  const SolverResult result = IpoptSolver(ipopt).solve(nlp, options.stop, duals);
  r.start.moved = result.dual_start == DualStart::kMoved;
  r.name = problem.name;
  r.combination = problem.combination;
  r.solver = result;
  const bool iterated = result.z.size() == nlp.numVariables();
  if (iterated) {
    r.params = nlp.design(result.z.data());
    r.z = result.z;
    r.multipliers = {result.constraint_multipliers, result.lower_bound_multipliers, result.upper_bound_multipliers};
    if (options.check_derivatives)
      r.derivatives_at_solution =
          checkDerivatives(nlp, result.z, 1.0, result.constraint_multipliers, options.derivative_check);
  }
  for (int k = 0; k < nlp.numTasks(); ++k) {
    const Task& spec = problem.tasks[k];
    TaskReport t{spec.name, spec.weight, {}};
    const NlpLayout layout{spec.problem.name, nlp.task(k).numVariables(), nlp.task(k).numConstraints(),
                           nlp.task(k).options()};
    reportPoint(spec.problem, nlp.task(k), taskShare(nlp, result, k), layout, options, t.report);
    r.tasks.push_back(std::move(t));
  }
  if (iterated)
    for (size_t l = 0; l < problem.links.size(); ++l) {
      r.links.push_back(checkLink(problem.links[l], r.tasks[l].report, r.tasks[l + 1].report, r.params));
      r.links.back().multipliers = nlp.binding(problem.links[l].name).multipliers(result.constraint_multipliers);
    }
  if (problem.phased() && iterated) r.chain = replayThroughLinks(problem, r.tasks, r.params, options.verification);
  if (iterated && !problem.constraints.empty()) {
    Eigen::VectorXd g(nlp.numConstraints());
    if (!nlp.constraints(result.z.data(), g.data())) g.setConstant(std::numeric_limits<double>::quiet_NaN());
    for (const ProgramConstraint& c : problem.constraints) {
      const ConstraintBinding& b = nlp.binding(c.name);
      r.program_constraints.push_back({c.name, b.multipliers(g), b.multipliers(result.constraint_multipliers)});
    }
  }
  return r;
}

// The worst case leaves every task but the worst free anywhere below it: each is solved
// again with the design fixed at the shared one, from its own guess (its share of the
// point is a slow trajectory, and starting there finds a slow local optimum: the thesis
// task 305.5 ms where its guess gives 268.35, both before the tasks bounded their midpoints),
// for its best at that design.
void resolveAtTheDesign(const CoDesignProblem& problem, const SolveOptions& options, ProgramReport& r) {
  const std::vector<CollocationOptions> collocation = collocationsOf(problem, options);
  for (size_t k = 0; k < r.tasks.size(); ++k) {
    SolveOptions again = options;
    again.collocation = collocation[k];
    SolveReport fixed = solve(withFixedDesign(problem.tasks[k].problem, r.params), again);
    if (fixed.solver.converged() && fixed.solver.objective <= r.tasks[k].report.solver.objective) {
      r.tasks[k].report = std::move(fixed);
      r.tasks[k].resolved_at_design = true;
    }
  }
}

}  // namespace

CollocationOptions collocationOf(const TrajectoryProblem& problem, const SolveOptions& options) {
  return options.collocation ? *options.collocation : problem.defaults;
}

ProgramReport solve(const CoDesignProblem& problem, const SolveOptions& options, const ProgramStart* start) {
  ProgramReport r = solveOnce(problem, options, start);
  // A nearby start that fails is solved again from the guesses; bad options fail the same
  // way from any start, and a stop request is the caller's.
  if (r.start.near_optimum && !r.solver.converged() && r.solver.status != SolverStatus::kInvalidOption &&
      r.solver.status != SolverStatus::kInterrupted) {
    SolveOptions cold = options;
    cold.warm_start.reset();
    cold.warm_multipliers.reset();
    ProgramReport again = solveOnce(problem, cold, nullptr);
    again.start = r.start;
    again.start.warm = again.start.near_optimum = false;
    again.start.fell_back = true;
    again.start.warm_status = r.solver.status;
    again.start.warm_iterations = r.solver.iterations;
    again.start.warm_wall_time = r.solver.wall_time;
    r = std::move(again);
  }
  if (problem.combination == TaskCombination::kWorstCase && r.solver.converged()) resolveAtTheDesign(problem, options, r);
  return r;
}

SolveReport solve(const TrajectoryProblem& problem, const SolveOptions& options) {
  ProgramReport program = solve(onePhase(problem), options);
  SolveReport r = std::move(program.tasks.front().report);
  r.start = program.start;
  r.derivatives_at_start = std::move(program.derivatives_at_start);
  r.derivatives_at_solution = std::move(program.derivatives_at_solution);
  return r;
}

}  // namespace coopt::study
