// coopt: the command-line problem runner.
//   coopt list [--plugin LIB]...
//   coopt describe NAME [--plugin LIB]...
//   coopt solve NAME [--plugin LIB]... [--knots K] [--formulation shared|augmented] [--time-steps equal|free]
//                    [--transcription NAME] [--quadrature trapezoid|collocation] [--out DIR] [--plot]
//                    [--init DIR/solution.json] [--config FILE.json] [--set KEY=VALUE]...
//                    [--hessian auto|exact|limited-memory] [--scaling auto|gradient-based|off]
//                    [--ipopt NAME=VALUE]...
//   coopt plot DIR
//   coopt sweep NAME --param P --from A --to B --steps K [--mode fix|upper|lower] [--out DIR]
//                    [the solve options]
//   coopt pareto NAME --objectives F1,F2 --points K [--to EPS_END] [--out DIR] [the solve options]
// Exit status: 0 solved and verified (or plotted; for a study, every point), 1 the solver
// failed (a study: at some point), 2 bad input, 3 solved but the re-simulation disagrees
// with the collocation, 4 solved and written but the figures could not be made.
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "coopt/plugin.h"
#include "coopt/problem_registry.h"
#include "coopt/solution_reader.h"
#include "exit_code.h"
#include "plot_runner.h"
#include "problem_settings.h"
#include "problem_description.h"
#include "solve_args.h"
#include "solve_summary.h"
#include "study_commands.h"

namespace {

using coopt::kBadInput;
using coopt::kPlotFailed;
using coopt::kSolved;
using coopt::kSolverFailed;
using coopt::kVerificationFailed;

// The built-in problems plus those of each plugin; throws std::invalid_argument.
coopt::ProblemRegistry problemsWith(const std::vector<std::string>& plugins) {
  coopt::ProblemRegistry registry = coopt::builtinProblems();
  for (const std::string& path : plugins) coopt::loadPlugin(path, registry);
  return registry;
}

// A problem from a plugin may be malformed: check it before printing anything of it.
coopt::TrajectoryProblem validProblem(const coopt::ProblemEntry& entry) {
  coopt::TrajectoryProblem problem = entry.make();
  coopt::validate(problem);
  return problem;
}

int listProblems(const coopt::ProblemRegistry& registry) {
  int status = kSolved;
  for (const coopt::ProblemEntry& e : registry.entries()) {
    try {
      std::cout << e.name << "  (" << coopt::sizesLine(validProblem(e)) << ")  " << e.summary << "\n";
    } catch (const std::invalid_argument& error) {
      std::cerr << "coopt: " << error.what() << "\n";
      status = kBadInput;
    }
  }
  return status;
}

int describe(const coopt::ProblemRegistry& registry, const std::string& name) {
  const coopt::ProblemEntry* entry = registry.find(name);
  if (!entry) {
    std::cerr << "coopt: unknown problem '" << name << "' (coopt list shows the problems)\n";
    return kBadInput;
  }
  try {
    coopt::describeProblem(std::cout, validProblem(*entry));
  } catch (const std::invalid_argument& error) {
    std::cerr << "coopt: " << error.what() << "\n";
    return kBadInput;
  }
  return kSolved;
}

// After a failed solve: what is violated, and the last point as DIR/failed.json.
void reportFailure(const coopt::SolutionRecord& r, const std::string& dir) {
  if (!r.first_non_finite.empty()) std::cerr << "  first non-finite value: " << r.first_non_finite << "\n";
  if (!r.violations.empty()) std::cerr << "  largest violations at the solver's last point:\n";
  for (const coopt::Violation& v : r.violations) std::cerr << "    " << v.amount << "  " << v.what << "\n";
  if (r.trajectory.numKnots() == 0) return;  // the solver stopped before its first iterate
  try {
    coopt::writeFailedSolution(r, dir);
    std::cerr << "  the last point is in " << dir << "/failed.json\n";
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
  }
}

int solve(const coopt::ProblemRegistry& registry, const coopt::SolveArgs& a) {
  coopt::SolveOutcome outcome;
  coopt::TrajectoryProblem problem;
  try {
    coopt::PreparedSolve prepared = coopt::prepareSolve(registry, a);
    problem = prepared.problem;
    outcome = coopt::solveProblem(problem, prepared.collocation, prepared.ipopt, coopt::VerificationOptions{},
                                  prepared.warm_start ? &*prepared.warm_start : nullptr);
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  coopt::printSummary(std::cout, problem, outcome);
  if (outcome.solver.status == coopt::SolverStatus::kInvalidOption) {
    std::cerr << "coopt: " << outcome.solver.message << "\n";
    return kBadInput;
  }
  if (!coopt::isSuccess(outcome.solver.status)) {
    std::cerr << "coopt: the solver failed (" << outcome.record.status << "); " << a.out
              << "/solution.json left unchanged\n";
    reportFailure(outcome.record, a.out);
    return kSolverFailed;
  }
  if (!outcome.record.verified) {
    std::cerr << "coopt: the re-simulated trajectory deviates from the collocation by more than "
                 "the problem's tolerance; "
              << a.out << "/solution.json left unchanged\n";
    reportFailure(outcome.record, a.out);
    return kVerificationFailed;
  }
  try {
    coopt::writeSolutionFiles(outcome.record, a.out);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  std::cout << "wrote         " << a.out << "/solution.json, " << a.out << "/trajectory.csv\n";
  if (a.plot && coopt::runPlot(a.out) != 0) {
    std::cerr << "coopt: the solution is written, but its figures could not be made\n";
    return kPlotFailed;
  }
  return kSolved;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coopt: design and trajectory co-optimisation by direct collocation"};
  app.require_subcommand(1);
  std::vector<std::string> plugins;
  CLI::App* list = app.add_subcommand("list", "list the problems, one per line");
  CLI::App* describe_cmd = app.add_subcommand("describe", "print a problem's variables, bounds, conditions and defaults");
  std::string describe_name;
  describe_cmd->add_option("problem", describe_name, "problem name (see coopt list)")->required();
  CLI::App* solve_cmd = app.add_subcommand("solve", "solve a problem, verify it, write DIR/solution.json and DIR/trajectory.csv");
  coopt::SolveArgs a;
  coopt::addSolveOptions(*solve_cmd, a);
  solve_cmd->add_option("--out", a.out, "output directory")->capture_default_str();
  solve_cmd->add_flag("--plot", a.plot, "also write the figures, the animation and report.html (as coopt plot DIR)");
  CLI::App* plot_cmd = app.add_subcommand("plot", "figures, animation and report.html from DIR/solution.json");
  std::string plot_dir;
  plot_cmd->add_option("dir", plot_dir, "a directory written by coopt solve")->required();
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "solve at each of K values of a design parameter, each from the last: DIR/sweep.csv, DIR/sweep.png");
  coopt::SolveArgs sweep_args;
  coopt::SweepSpec sweep;
  std::string sweep_mode = "fix";
  coopt::addSolveOptions(*sweep_cmd, sweep_args);
  sweep_cmd->add_option("--param", sweep.param, "the design parameter to vary")->required();
  sweep_cmd->add_option("--from", sweep.from, "its first value (SI, as the settings: kg for a mass)")->required();
  sweep_cmd->add_option("--to", sweep.to, "its last value (SI)")->required();
  sweep_cmd->add_option("--steps", sweep.steps, "the number of values K, from and to included")->required();
  sweep_cmd->add_option("--mode", sweep_mode, "fix the parameter at each value, or move its upper or lower bound there")
      ->check(CLI::IsMember({"fix", "upper", "lower"}))
      ->capture_default_str();
  sweep_cmd->add_option("--out", sweep_args.out, "output directory")->capture_default_str();
  CLI::App* pareto_cmd = app.add_subcommand(
      "pareto", "a Pareto front by the epsilon-constraint method: DIR/pareto.csv, DIR/pareto.png");
  coopt::SolveArgs pareto_args;
  coopt::ParetoSpec pareto;
  double pareto_to = 0.0;
  coopt::addSolveOptions(*pareto_cmd, pareto_args);
  pareto_cmd
      ->add_option("--objectives", pareto.objectives,
                   "F1,F2: F1 the problem's objective (its name or 'objective'), F2 peak:<input> or <param>")
      ->required();
  pareto_cmd->add_option("--points", pareto.points, "points K on the front, the unconstrained optimum included")
      ->required();
  CLI::Option* to_option = pareto_cmd->add_option(
      "--to", pareto_to, "the last epsilon on F2 (SI; default: a parameter's lower bound, or 10 % of the peak)");
  pareto_cmd->add_option("--out", pareto_args.out, "output directory")->capture_default_str();
  for (CLI::App* command : {list, describe_cmd})
    command->add_option("--plugin", plugins, "a shared library of problems built with COOPT_PLUGIN (repeatable)")
        ->allow_extra_args(false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kSolved : kBadInput;
  }
  if (plot_cmd->parsed()) return coopt::runPlot(plot_dir);
  if (sweep_cmd->parsed()) a = sweep_args;
  if (pareto_cmd->parsed()) a = pareto_args;
  if (*to_option) pareto.to = pareto_to;
  coopt::ProblemRegistry registry;
  try {
    registry = problemsWith(list->parsed() || describe_cmd->parsed() ? plugins : a.plugins);
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  try {
    if (list->parsed()) return listProblems(registry);
    if (describe_cmd->parsed()) return describe(registry, describe_name);
    if (sweep_cmd->parsed()) {
      sweep.mode = coopt::parseSweepMode(sweep_mode);
      return coopt::runSweep(registry, a, sweep);
    }
    if (pareto_cmd->parsed()) return coopt::runPareto(registry, a, pareto);
    return solve(registry, a);
  } catch (const std::exception& e) {  // a plugin's or a library's surprise: say it, don't crash
    std::cerr << "coopt: error: " << e.what() << "\n";
    return kSolverFailed;
  }
}
