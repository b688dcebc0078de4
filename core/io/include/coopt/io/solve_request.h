// coopt/io/solve_request.h: one solve asked for by name and text, as every front end asks
// for it: the command line's `coopt solve NAME --knots 41 --set KEY=VALUE ...` and
// Python's `coopt.solve(name, knots=41, ...)` fill the same request, and prepareSolve turns
// it into a problem with its options, so both solve the same thing from the same words.
//
//   coopt::io::SolveRequest request;
//   request.problem = "bat_perch";
//   request.set = {"bounds.alpha_m=0.01:0.05"};
//   coopt::study::SolveSetup setup = coopt::io::prepareSolve(coopt::builtinProblems(), request);
//
// Order: the config file's settings, then each of `set`, then the collocation fields (a mesh
// sets the knots unless they are given, and then they must agree), then
// the Ipopt fields and the raw options, then the warm start (read for the edited problem).
#pragma once

#include <string>
#include <vector>

#include "coopt/ipopt_options.h"
#include "coopt/problem_registry.h"
#include "coopt/stop_token.h"
#include "coopt/study/mesh_refinement.h"
#include "coopt/study/solve.h"

namespace coopt::io {

struct SolveRequest {
  std::string problem;  ///< a name in the registry
  int knots = 0;        ///< 0: the problem's
  std::string transcription, formulation, time_steps, quadrature;  ///< empty: the problem's
  IpoptOptions ipopt;
  std::vector<std::string> raw;  ///< Ipopt options as NAME=VALUE, after `ipopt`
  std::string init;              ///< a solution.json to start from
  std::string init_document;     ///< or its text (io::solutionDocument); not both
  std::string config;            ///< a JSON file of settings
  std::vector<std::string> set;  ///< KEY=VALUE settings, after the config file's
  std::string mesh_file;          ///< a mesh (readMeshFile): the knots' fractions of t_f
  std::vector<double> mesh;       ///< or the mesh itself; not both
  double refine = 0.0;             ///< > 0: refine the mesh to this tolerance (coopt/study/mesh_refinement.h)
  int refine_max_passes = 8;       ///< its limits (study::RefinementOptions)
  int refine_max_intervals = 1000;
  bool bound_midpoints = false;    ///< CollocationOptions::bound_midpoints
  bool check_derivatives = false;  ///< finite-difference check where the solve starts and ends
  int threads = 0;                 ///< evaluation threads, 0 = the hardware's (study::SolveOptions::threads)
  StopToken stop;                  ///< the caller's; never text
};

/// A mesh file: the knots' places as fractions of the duration, from 0 to 1, increasing,
/// separated by white space, commas or new lines; '#' starts a comment. Throws
/// std::invalid_argument naming the file, the line and what is wrong (validateMesh).
std::vector<double> readMeshFile(const std::string& path);

/// The problem with its settings applied, and the options to solve it. Throws
/// std::invalid_argument naming what is wrong (unknown problem, a bad setting or option, a
/// warm start that does not fit).
study::SolveSetup prepareSolve(const ProblemRegistry& registry, const SolveRequest& request);

/// The request's refinement options (tolerance 0: none).
study::RefinementOptions refinementOf(const SolveRequest& request);

/// What the request asks for once prepared: one solve, or a mesh refinement (refine > 0).
study::SolveReport solvePrepared(const study::SolveSetup& setup, const SolveRequest& request);

}  // namespace coopt::io
