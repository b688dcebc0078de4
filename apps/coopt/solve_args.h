// solve_args.h: the options of one solve, shared by every command that solves (solve, its
// multi-start, sweep, pareto): how they are declared on the command line, how they become a
// problem with its collocation and Ipopt options, and how they are written back as the
// arguments of a self-contained `coopt solve` command (a job for GNU parallel or Slurm).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "coopt/io/solve_request.h"
#include "coopt/problem_registry.h"
#include "coopt/study/solve.h"

namespace coopt {

/// A solve's request (coopt/io/solve_request.h) and what only the command line has.
struct SolveArgs : io::SolveRequest {
  std::string out = "results";
  std::vector<std::string> plugins;  ///< shared libraries of problems
  bool plot = false;
};

/// Declares the problem name, --plugin, the collocation, settings, warm-start and Ipopt
/// options on `command` (not --out or --plot, which each command words its own way).
void addSolveOptions(CLI::App& command, SolveArgs& args);

/// io::prepareSolve of the request (the problem with its settings, collocation, Ipopt
/// options and --init warm start); throws std::invalid_argument naming what is wrong.
inline study::SolveSetup prepareSolve(const ProblemRegistry& registry, const SolveArgs& args) {
  return io::prepareSolve(registry, args);
}

/// `args` with --plugin and --config made absolute, so they mean the same from anywhere (a
/// job's command line, a resume from another folder).
SolveArgs portable(const SolveArgs& args);

/// The arguments after `coopt solve` that reproduce `args` (problem name first; --out and
/// --plot are left to the caller), e.g. for a job list.
std::vector<std::string> solveArguments(const SolveArgs& args);

}  // namespace coopt
