// coopt from your own program: a problem defined in code, solved, verified and checked
// against its closed form, without the coopt command line.
//
// The problem: a cart of mass m on a rail moves a distance d in a fixed time T, from rest to
// rest, pushed by a force u (x'' = u / m), minimising the effort integral of u^2 dt; the mass
// is a design parameter in [m_lo, m_hi]. The optimal push ramps down linearly,
// u(t) = m (6 d / T^2) (1 - 2 t / T), so J(m) = 12 m^2 d^2 / T^3: the lightest cart wins,
// J* = 12 m_lo^2 d^2 / T^3, and the lower bound is worth dJ*/dm_lo = 24 m_lo d^2 / T^3.
// A piecewise-linear input makes the Hermite-Simpson transcription exact here, so the
// solve must meet both to the solver's tolerance (Ipopt relaxes each bound by 1e-8 of itself
// while it iterates, which moves m, and J with it, by a few parts in 1e8).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <coopt/autodiff_plant.h>
#include <coopt/cost.h>
#include <coopt/io/solution_files.h>
#include <coopt/study/solve.h>

namespace {

constexpr double kDistance = 1.0, kTime = 2.0, kMassLo = 0.5, kMassHi = 2.0;

// The dynamics, written once for doubles and for the Jets that differentiate them.
struct Cart {
  static constexpr int kStates = 2, kInputs = 1, kParams = 1;
  std::vector<std::string> stateNames() const { return {"x", "v"}; }
  std::vector<std::string> inputNames() const { return {"u"}; }
  std::vector<std::string> paramNames() const { return {"m"}; }
  template <typename T>
  void operator()(const T* x, const T* u, const T* p, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0] / p[0];
  }
};

coopt::TrajectoryProblem cartProblem() {
  coopt::TrajectoryProblem p;
  p.name = "effort_cart";
  p.description = "rest-to-rest cart in a fixed time, minimum effort, its mass as design";
  p.plant = std::make_shared<coopt::AutoDiffPlant<Cart>>();
  p.state_bounds = {Eigen::Vector2d(-10.0, -10.0), Eigen::Vector2d(10.0, 10.0)};
  p.input_bounds = {Eigen::VectorXd::Constant(1, -100.0), Eigen::VectorXd::Constant(1, 100.0)};
  p.param_bounds = {Eigen::VectorXd::Constant(1, kMassLo), Eigen::VectorXd::Constant(1, kMassHi)};
  p.min_duration = p.max_duration = kTime;
  p.initial = {Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.0, 0.0)};
  p.final = {Eigen::Matrix2d::Identity(), Eigen::Vector2d(kDistance, 0.0)};
  p.running_cost = std::make_shared<coopt::AutoDiffRunningCost<coopt::InputSquared<2, 1>>>();
  p.cost_description = "minimum integral of u^2 over T";
  p.objective_name = "effort";
  p.objective_unit = "N^2 s";
  p.defaults.knots = 11;
  p.defaults.quadrature = coopt::CostQuadrature::kCollocation;  // exact for a piecewise-linear u
  p.state_units = {"m", "m/s"};
  p.input_units = {"N"};
  p.param_units = {"kg"};
  p.headline_state = 0;
  p.headline_tolerance = 1e-6;
  p.headline_unit = "m";
  p.param_unit = "kg";
  p.reference = {12.0 * kMassLo * kMassLo * kDistance * kDistance / std::pow(kTime, 3), coopt::ReferenceKind::kExact,
                 0.0, "J* = 12 m_lo^2 d^2 / T^3"};
  p.initial_guess = [](int knots) {  // x linear from 0 to d, no force, the mass mid-range
    return coopt::linearGuess(knots, kTime, Eigen::Vector2d::Zero(), Eigen::Vector2d(kDistance, 0.0), 1,
                              Eigen::VectorXd::Constant(1, 1.0));
  };
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const coopt::TrajectoryProblem problem = cartProblem();
  coopt::study::SolveOptions options;  // the problem's mesh, coopt's Ipopt defaults
  const coopt::study::SolveReport r = coopt::study::solve(problem, options);
  if (!r.solver.converged()) {
    std::cerr << "the solve failed: " << coopt::statusName(r.solver.status) << "\n";
    return 1;
  }
  const double exact = problem.reference.value, bound_value = 24.0 * kMassLo * kDistance * kDistance / std::pow(kTime, 3);
  const double error = coopt::study::referenceError(r) / exact;
  std::printf("status        %s in %d iterations\n", coopt::statusName(r.solver.status).c_str(), r.solver.iterations);
  std::printf("effort        %.12g N^2 s (closed form %.12g, relative error %.2g)\n", r.solver.objective, exact, error);
  std::printf("mass          %.9g kg (lower bound %g)\n", r.trajectory.p(0), kMassLo);
  for (const coopt::ParameterSensitivity& s : r.sensitivities)
    std::printf("sensitivity   dJ*/d(%s %s) = %.9g (closed form %.9g)\n", s.name.c_str(), s.kind.c_str(), s.derivative,
                bound_value);
  std::printf("verification  x max deviation %.3g m: %s\n", r.headline_error, r.verified ? "PASSED" : "FAILED");
  if (argc > 1) {
    coopt::io::writeSolutionFiles(r, argv[1]);
    std::printf("wrote         %s/solution.json\n", argv[1]);
  }
  const bool sensitivity_ok = r.sensitivities.size() == 1 &&
                              std::abs(r.sensitivities[0].derivative - bound_value) <= 1e-6 * bound_value;
  return r.verified && std::abs(error) < 1e-6 && sensitivity_ok ? 0 : 3;
}
