// solve_args.h: the options of one solve, shared by every command that solves (solve, its
// multi-start, sweep, pareto): how they are declared on the command line, how they become a
// problem with its collocation and Ipopt options, and how they are written back as the
// arguments of a self-contained `coopt solve` command (a job for GNU parallel or Slurm).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "coopt/ipopt_options.h"
#include "coopt/problem_registry.h"
#include "coopt/stop_token.h"
#include "coopt/study/solve.h"

namespace coopt {

struct SolveArgs {
  std::string problem, out = "results";
  std::vector<std::string> plugins;  ///< shared libraries of problems
  int knots = 0;                     ///< 0: the problem's
  std::string transcription, formulation, time_steps, quadrature;  ///< empty: the problem's
  IpoptOptions ipopt;
  std::vector<std::string> raw;  ///< --ipopt NAME=VALUE
  bool plot = false;
  std::string init;              ///< a solution.json to start from
  std::string config;            ///< a JSON file of settings
  std::vector<std::string> set;  ///< KEY=VALUE settings, after the config file's
  bool bound_midpoints = false;    ///< CollocationOptions::bound_midpoints
  bool check_derivatives = false;  ///< finite-difference check where the solve starts and ends
  StopToken stop;                  ///< the interrupt handlers' (interrupt.h); never an argument
};

/// Declares the problem name, --plugin, the collocation, settings, warm-start and Ipopt
/// options on `command` (not --out or --plot, which each command words its own way).
void addSolveOptions(CLI::App& command, SolveArgs& args);

/// The problem with its settings applied, and the options to solve it (collocation, Ipopt,
/// the warm start if --init was given). Throws std::invalid_argument naming what is wrong
/// (unknown problem, a bad setting or option, an --init file that does not fit).
study::SolveSetup prepareSolve(const ProblemRegistry& registry, const SolveArgs& args);

/// `args` with --plugin and --config made absolute, so they mean the same from anywhere (a
/// job's command line, a resume from another folder).
SolveArgs portable(const SolveArgs& args);

/// The arguments after `coopt solve` that reproduce `args` (problem name first; --out and
/// --plot are left to the caller), e.g. for a job list.
std::vector<std::string> solveArguments(const SolveArgs& args);

}  // namespace coopt
