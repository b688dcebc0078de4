#include "solve_args.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "coopt/io/settings.h"

namespace coopt {
void addSolveOptions(CLI::App& c, SolveArgs& a) {
  c.add_option("problem", a.problem, "problem name (see coopt list)")->required();
  c.add_option("--plugin", a.plugins, "a shared library of problems built with COOPT_PLUGIN (repeatable)")
      ->allow_extra_args(false);
  c.add_option("--knots", a.knots, "knots K = intervals + 1 (default: the problem's)")->check(CLI::Range(2, 100000));
  c.add_option("--transcription", a.transcription,
               "defects per interval: trapezoid, hermite-simpson, lgl3, lgl4 or lgl5 (default: the problem's)")
      ->check(CLI::IsMember(transcriptionNames()));
  c.add_option("--formulation", a.formulation, "shared alpha block or augmented state (default: the problem's)")
      ->check(CLI::IsMember({"shared", "augmented"}));
  c.add_option("--time-steps", a.time_steps, "equal or free per-interval steps (default: the problem's)")
      ->check(CLI::IsMember({"equal", "free"}));
  c.add_option("--quadrature", a.quadrature, "running-cost quadrature (default: the problem's)")
      ->check(CLI::IsMember({"trapezoid", "collocation"}));
  c.add_option("--mesh", a.mesh_file,
               "a mesh file: each knot's place as a fraction of t_f, 0 to 1 increasing (sets the knots)");
  c.add_option("--refine", a.refine,
               "refine the mesh until every interval's error estimate is at most TOL (solution.json: refinement)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            double v = 0.0;
            return CLI::detail::lexical_cast(text, v) && v > 0.0 && std::isfinite(v)
                       ? std::string()
                       : "the tolerance TOL must be a positive number, not " + text;
          },
          "TOL > 0"));
  c.add_option("--refine-max-iter", a.refine_max_passes, "solves of a refinement at most")->capture_default_str();
  c.add_option("--refine-max-intervals", a.refine_max_intervals, "intervals of a refinement at most")
      ->capture_default_str();
  c.add_flag("--bound-midpoints", a.bound_midpoints,
             "hermite-simpson: keep each interval's midpoint state within the state bounds too");
  c.add_option("--set", a.set, "change the problem: KEY=VALUE (repeatable; coopt describe NAME lists the keys)")
      ->allow_extra_args(false);
  c.add_option("--config", a.config, "a JSON file of settings, applied before --set");
  c.add_option("--init", a.init, "start from a saved DIR/solution.json of this problem (any mesh or transcription)");
  c.add_option("--tol", a.ipopt.tolerance, "Ipopt tol")->capture_default_str();
  c.add_option("--max-iter", a.ipopt.max_iterations, "Ipopt max_iter")->capture_default_str();
  c.add_option("--hessian", a.ipopt.hessian_approximation,
               "Hessian of the Lagrangian: auto (exact when available), exact, limited-memory")
      ->capture_default_str();
  c.add_option("--scaling", a.ipopt.scaling, "auto (from the bounds and the guess), gradient-based (Ipopt's own), off")
      ->capture_default_str();
  c.add_option("--print-level", a.ipopt.print_level, "Ipopt print_level 0..12")->capture_default_str();
  c.add_flag("--check-derivatives", a.check_derivatives,
             "check every derivative of the NLP against finite differences where the solve starts and ends");
  c.add_option("--threads", a.threads, "threads that evaluate the Jacobian and Hessian (0: the hardware's; same results for any)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  c.add_option("--ipopt", a.raw, "any Ipopt option, NAME=VALUE (repeatable)")
      ->allow_extra_args(false);  // one NAME=VALUE per --ipopt, so it never eats the problem name
}

SolveArgs portable(const SolveArgs& args) {
  const auto absolute = [](const std::string& path) { return std::filesystem::absolute(path).lexically_normal().string(); };
  SolveArgs p = args;
  for (std::string& plugin : p.plugins) plugin = absolute(plugin);
  if (!p.config.empty()) p.config = absolute(p.config);
  if (!p.mesh_file.empty()) p.mesh_file = absolute(p.mesh_file);
  return p;
}

std::vector<std::string> solveArguments(const SolveArgs& a) {
  std::vector<std::string> v{a.problem};
  auto add = [&v](const std::string& flag, const std::string& value) {
    if (value.empty()) return;
    v.push_back(flag);
    v.push_back(value);
  };
  for (const std::string& p : a.plugins) add("--plugin", p);
  if (a.knots > 0) add("--knots", std::to_string(a.knots));
  add("--transcription", a.transcription);
  add("--formulation", a.formulation);
  add("--time-steps", a.time_steps);
  add("--quadrature", a.quadrature);
  add("--mesh", a.mesh_file);
  if (a.refine > 0.0) {
    add("--refine", io::exactText(a.refine));
    add("--refine-max-iter", std::to_string(a.refine_max_passes));
    add("--refine-max-intervals", std::to_string(a.refine_max_intervals));
  }
  if (a.bound_midpoints) v.push_back("--bound-midpoints");
  add("--config", a.config);
  for (const std::string& s : a.set) add("--set", s);
  add("--init", a.init);
  add("--tol", io::exactText(a.ipopt.tolerance));
  add("--max-iter", std::to_string(a.ipopt.max_iterations));
  add("--hessian", a.ipopt.hessian_approximation);
  add("--scaling", a.ipopt.scaling);
  add("--print-level", std::to_string(a.ipopt.print_level));
  for (const std::string& r : a.raw) add("--ipopt", r);
  if (a.check_derivatives) v.push_back("--check-derivatives");
  return v;
}

}  // namespace coopt
