// coopt: the command-line problem runner.
//   coopt list [--plugin LIB]...
//   coopt describe NAME [--plugin LIB]...   (NAME also a problem of several tasks sharing a design)
//   coopt solve NAME [--plugin LIB]... [--knots K] [--formulation shared|augmented] [--time-steps equal|free]
//                    [--transcription NAME] [--quadrature trapezoid|collocation] [--out DIR] [--plot]
//                    [--init DIR/solution.json] [--config FILE.json] [--set KEY=VALUE]...
//                    [--hessian auto|exact|limited-memory] [--scaling auto|gradient-based|off]
//                    [--ipopt NAME=VALUE]... [--random-guess SEED] [--label KEY=VALUE]...
//                    [--multistart N [--seed S] [--jobs J] [--emit-jobs FILE] [--resume DIR]]
//   coopt merge DIRS... --out DIR
//   coopt plot DIR
//   coopt sweep NAME --param P --from A --to B --steps K [--mode fix|upper|lower] [--out DIR | --resume DIR]
//                    [--emit-jobs FILE] [the solve options]
//   coopt pareto NAME --objectives F1,F2 --points K [--to EPS_END] [--out DIR | --resume DIR] [--emit-jobs FILE]
//                    [the solve options]
// Exit status: 0 solved and verified (or plotted; for a study, every point), 1 the solver
// failed (a study: at some point), 2 bad input, 3 solved but the re-simulation disagrees
// with the collocation, 4 solved and written but the figures could not be made, 130
// interrupted by SIGINT or SIGTERM (the last iterate in DIR/failed.json; a second signal
// ends at once).
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "builtin_problems.h"
#include "coopt/io/outcome_file.h"
#include "coopt/io/problem_description.h"
#include "coopt/io/solve_summary.h"
#include "coopt/io/solution_files.h"
#include "coopt/plugin.h"
#include "coopt/random_guess.h"
#include "coopt/study/solve.h"
#include "exit_code.h"
#include "interrupt.h"
#include "multistart_command.h"
#include "plot_runner.h"
#include "solve_args.h"
#include "task_front_command.h"
#include "tasks_command.h"
#include "study_commands.h"
#include "study_merge.h"

namespace {

using coopt::kBadInput;
using coopt::kInterrupted;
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

coopt::CoDesignProblem validTasks(const coopt::MultiTaskEntry& entry) {
  coopt::CoDesignProblem problem = entry.make();
  coopt::validate(problem);
  return problem;
}

int listProblems(const coopt::ProblemRegistry& registry) {
  int status = kSolved;
  for (const coopt::ProblemEntry& e : registry.entries()) {
    try {
      std::cout << e.name << "  (" << coopt::io::sizesLine(validProblem(e)) << ")  " << e.summary << "\n";
    } catch (const std::invalid_argument& error) {
      std::cerr << "coopt: " << error.what() << "\n";
      status = kBadInput;
    }
  }
  for (const coopt::MultiTaskEntry& e : registry.multiTaskEntries()) {
    try {
      std::cout << e.name << "  (" << coopt::io::sizesLine(validTasks(e)) << ")  " << e.summary << "\n";
    } catch (const std::invalid_argument& error) {
      std::cerr << "coopt: " << error.what() << "\n";
      status = kBadInput;
    }
  }
  return status;
}

int describe(const coopt::ProblemRegistry& registry, const std::string& name) {
  const coopt::ProblemEntry* entry = registry.find(name);
  const coopt::MultiTaskEntry* tasks = registry.findTasks(name);
  if (!entry && !tasks) {
    std::cerr << "coopt: unknown problem '" << name << "' (coopt list shows the problems)\n";
    return kBadInput;
  }
  try {
    if (tasks) coopt::io::describeTasks(std::cout, validTasks(*tasks));
    else coopt::io::describeProblem(std::cout, validProblem(*entry));
  } catch (const std::invalid_argument& error) {
    std::cerr << "coopt: " << error.what() << "\n";
    return kBadInput;
  }
  return kSolved;
}

// After a failed solve: what is violated, and the last point as DIR/failed.json.
void reportFailure(const coopt::study::SolveReport& r, const std::string& dir) {
  if (!r.first_non_finite.empty()) std::cerr << "  first non-finite value: " << r.first_non_finite << "\n";
  if (!r.violations.empty()) std::cerr << "  largest violations at the solver's last point:\n";
  for (const coopt::Violation& v : r.violations) std::cerr << "    " << v.amount << "  " << v.what << "\n";
  if (!r.hasIterate()) return;  // the solver stopped before its first iterate
  try {
    coopt::io::writeFailedSolution(r, dir);
    std::cerr << "  the last point is in " << dir << "/failed.json\n";
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
  }
}

// What one solve does beyond its SolveArgs: where its guess comes from and its labels.
struct RunOptions {
  bool random_guess = false;
  std::uint64_t seed = 0;
  std::vector<std::string> labels;  ///< KEY=VALUE
};

coopt::io::Labels parseLabels(const std::vector<std::string>& texts) {
  coopt::io::Labels labels;
  for (const std::string& text : texts) {
    const size_t eq = text.find('=');
    if (eq == 0 || eq == std::string::npos)
      throw std::invalid_argument("--label '" + text + "': expected KEY=VALUE");
    labels[text.substr(0, eq)] = text.substr(eq + 1);
  }
  return labels;
}

// The solve's exit status once the solver has run: files written, failures reported.
int finishSolve(const coopt::study::SolveReport& report, const coopt::SolveArgs& a) {
  if (report.solver.status == coopt::SolverStatus::kInterrupted) {
    std::cerr << "coopt: interrupted at iteration " << report.solver.iterations << "; " << a.out
              << "/solution.json left unchanged\n";
    reportFailure(report, a.out);
    return kInterrupted;
  }
  const bool derivatives_wrong = (report.derivatives_at_start && !report.derivatives_at_start->passed()) ||
                                 (report.derivatives_at_solution && !report.derivatives_at_solution->passed());
  if (derivatives_wrong) {
    std::cerr << "coopt: the NLP's derivatives disagree with finite differences (the worst entries are above); "
              << a.out << "/solution.json left unchanged\n";
    reportFailure(report, a.out);
    return kSolverFailed;
  }
  if (coopt::study::stoppedShort(report, a.refine)) {
    std::cerr << "coopt: " << coopt::study::shortfall(report, a.refine) << "; " << a.out
              << "/solution.json left unchanged\n";
    reportFailure(report, a.out);
    return kSolverFailed;
  }
  if (!report.solver.converged()) {
    std::cerr << "coopt: the solver failed (" << coopt::statusName(report.solver.status) << "); " << a.out
              << "/solution.json left unchanged\n";
    reportFailure(report, a.out);
    return kSolverFailed;
  }
  if (!report.verified) {
    std::cerr << "coopt: " << coopt::io::whyNotVerified(report) << "; " << a.out << "/solution.json left unchanged\n";
    reportFailure(report, a.out);
    return kVerificationFailed;
  }
  try {
    coopt::io::writeSolutionFiles(report, a.out);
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

int solve(const coopt::ProblemRegistry& registry, const coopt::SolveArgs& a, const RunOptions& run) {
  coopt::study::SolveReport report;
  coopt::io::Labels labels;
  try {
    labels = parseLabels(run.labels);
    coopt::study::SolveSetup setup = coopt::prepareSolve(registry, a);
    if (run.random_guess)
      setup.options.warm_start =
          coopt::randomGuess(setup.problem, coopt::study::collocationOf(setup.problem, setup.options).knots, run.seed);
    report = coopt::io::solvePrepared(setup, a);
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  coopt::io::printSummary(std::cout, report);
  if (report.solver.status == coopt::SolverStatus::kInvalidOption) {
    std::cerr << "coopt: " << report.solver.message << "\n";
    return kBadInput;
  }
  const int code = finishSolve(report, a);
  if (code == kBadInput) return code;  // the output directory cannot be made
  // The run log, whatever came of the solve (multi-start and merge read it).
  try {
    coopt::io::writeOutcomeFile(coopt::study::summarize(report), code, labels, a.out);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
  }
  return code;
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
  CLI::Option* plot_opt =
      solve_cmd->add_flag("--plot", a.plot, "also write the figures, the animation and report.html (as coopt plot DIR)");
  RunOptions run;
  CLI::Option* random_opt = solve_cmd->add_option(
      "--random-guess", run.seed, "start from a random guess drawn with this seed from the problem's guess and bounds");
  CLI::Option* label_opt =
      solve_cmd->add_option("--label", run.labels, "KEY=VALUE copied into DIR/outcome.json's labels (repeatable)")
          ->allow_extra_args(false);
  coopt::MultistartArgs multi;
  multi.jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  CLI::Option* multi_opt =
      solve_cmd->add_option("--multistart", multi.starts, "solve from N random guesses, each a process; report the optima")
          ->check(CLI::Range(1, 100000));
  random_opt->excludes(solve_cmd->get_option("--init"));  // one guess or the other, never both silently
  multi_opt->excludes(random_opt)->excludes(label_opt)->excludes(plot_opt)->excludes(solve_cmd->get_option("--init"));
  solve_cmd->add_option("--seed", multi.seed, "the multi-start's seed; start i's is drawn from (S, i)")
      ->capture_default_str()->needs(multi_opt);
  solve_cmd->add_option("--jobs", multi.jobs, "starts run at a time (default: the hardware threads)")
      ->check(CLI::Range(1, 4096))->needs(multi_opt);
  CLI::Option* emit_opt = solve_cmd->add_option(
      "--emit-jobs", multi.emit_jobs,
      "write the starts as shell commands to FILE (for GNU parallel or Slurm) instead of running them")
      ->needs(multi_opt);
  std::string resume_dir;
  solve_cmd->add_option("--resume", resume_dir,
                        "continue the interrupted multi-start in DIR (same arguments): finished starts are kept")
      ->needs(multi_opt)->excludes(emit_opt)->excludes(solve_cmd->get_option("--out"));
  CLI::App* merge_cmd = app.add_subcommand("merge", "gather the outcome.json of a study's jobs and report the study");
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  merge_cmd->add_option("dirs", merge_dirs, "job output folders, or folders whose starts/* are")->required();
  merge_cmd->add_option("--out", merge_out, "where the study's report goes")->required();
  CLI::App* plot_cmd = app.add_subcommand("plot", "figures, animation and report.html from DIR/solution.json");
  std::string plot_dir;
  plot_cmd->add_option("dir", plot_dir, "a directory written by coopt solve")->required();
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "solve at each of K values of a design parameter, each from the last: DIR/sweep.csv, DIR/sweep.png");
  coopt::SolveArgs sweep_args;
  coopt::study::SweepSpec sweep;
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
  std::string sweep_emit, sweep_resume;
  CLI::Option* sweep_emit_opt =
      sweep_cmd->add_option("--emit-jobs", sweep_emit,
                            "write one independent coopt solve per point to FILE (GNU parallel, Slurm) instead of "
                            "running them; gather them with coopt merge");
  sweep_cmd->add_option("--resume", sweep_resume, "continue the interrupted sweep in DIR (same arguments): finished points are kept")
      ->excludes(sweep_emit_opt)->excludes(sweep_cmd->get_option("--out"));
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
  CLI::Option* pareto_emit_opt =
      pareto_cmd->add_option("--emit-jobs", pareto.emit_jobs,
                             "solve the unconstrained optimum here, then write one coopt solve per other point to FILE "
                             "(GNU parallel, Slurm), each from it; gather them with coopt merge");
  std::string pareto_resume;
  pareto_cmd->add_option("--resume", pareto_resume, "continue the interrupted front in DIR (same arguments): finished points are kept")
      ->excludes(pareto_emit_opt)->excludes(pareto_cmd->get_option("--out"));
  for (CLI::App* command : {list, describe_cmd})
    command->add_option("--plugin", plugins, "a shared library of problems built with COOPT_PLUGIN (repeatable)")
        ->allow_extra_args(false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kSolved : kBadInput;
  }
  if (plot_cmd->parsed()) return coopt::runPlot(plot_dir);
  if (merge_cmd->parsed()) {
    try {
      return coopt::mergeStudies(merge_dirs, merge_out, std::cout);
    } catch (const std::exception& e) {
      std::cerr << "coopt: error: " << e.what() << "\n";
      return kSolverFailed;
    }
  }
  if (sweep_cmd->parsed()) a = sweep_args;
  if (pareto_cmd->parsed()) a = pareto_args;
  if (sweep_cmd->parsed() && !sweep_resume.empty()) a.out = sweep_resume;
  if (pareto_cmd->parsed() && !pareto_resume.empty()) a.out = pareto_resume;
  pareto.resume = !pareto_resume.empty();
  if (*to_option) pareto.to = pareto_to;
  // Every command from here on may solve: a signal stops its solves, not the program.
  if (solve_cmd->parsed() || sweep_cmd->parsed() || pareto_cmd->parsed()) a.stop = coopt::installInterruptHandlers();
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
      sweep.mode = coopt::study::parseSweepMode(sweep_mode);
      return coopt::runSweep(registry, a, sweep, sweep_emit, !sweep_resume.empty());
    }
    if (pareto_cmd->parsed()) {
      if (const coopt::MultiTaskEntry* tasks = registry.findTasks(a.problem)) return coopt::runTaskFront(*tasks, a, pareto);
      return coopt::runPareto(registry, a, pareto);
    }
    run.random_guess = random_opt->count() > 0;
    if (multi_opt->count()) {
      multi.max_iter_given = solve_cmd->get_option("--max-iter")->count() > 0;
      multi.resume = !resume_dir.empty();
      if (multi.resume) a.out = resume_dir;
      return coopt::runMultistart(registry, a, multi, std::cout);
    }
    if (const coopt::MultiTaskEntry* tasks = registry.findTasks(a.problem)) {
      if (run.random_guess || !run.labels.empty()) {
        std::cerr << "coopt: " << a.problem << " is a problem of several tasks: --random-guess and --label "
                  << "are not supported for it yet\n";
        return kBadInput;
      }
      return coopt::runTasks(*tasks, a, std::cout);
    }
    return solve(registry, a, run);
  } catch (const std::exception& e) {  // a plugin's or a library's surprise: say it, don't crash
    std::cerr << "coopt: error: " << e.what() << "\n";
    return kSolverFailed;
  }
}
