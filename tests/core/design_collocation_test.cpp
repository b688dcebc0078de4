// DesignCollocation against answers computed another way: every single problem's one-phase
// program against its phase's own transcription (to the bit), the carts of mass_rail (their
// closed form, tasks of different lengths sharing the mass; a program constraint tying a
// phase's final state to the design, its multiplier by name), one task against study::solve
// of the same problem, and every multi-task problem's derivatives against finite differences.
#include "coopt/design_collocation.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "coopt/derivative_check.h"
#include "coopt/ipopt_solver.h"
#include "coopt/study/solve.h"
#include "mass_rail/mass_rail.h"
#include "problems/every_problem.h"

namespace coopt {
namespace {

// The cart moved over `distance` (mass_rail moves it over 1 m).
TrajectoryProblem rail(double distance) {
  TrajectoryProblem p = mass_rail::makeProblem();
  p.final.b(0) = distance;
  p.reference = ReferenceObjective{};
  return p;
}

// The first-order hold's bang-bang time over N intervals (mass_rail_test.cpp's rampTime):
// t* = 2 sqrt(d m / F) / sqrt(1 - 4 / (3 N^2)).
double rampTime(double distance, double mass, int knots) {
  const double n = knots - 1;
  return 2.0 * std::sqrt(distance * mass / mass_rail::kMaxForce) / std::sqrt(1.0 - 4.0 / (3.0 * n * n));
}

CoDesignProblem rails(TaskCombination combination) {
  CoDesignProblem m;
  m.name = "rails";
  m.tasks = {{"short", rail(1.0), 1.0}, {"long", rail(1.5), 2.0}};
  m.combination = combination;
  return m;
}

// Every value of two NLPs at z, bit for bit.
void expectSameBits(Nlp& a, Nlp& b, const Eigen::VectorXd& z, const std::string& what) {
  const int n = a.numVariables(), m = a.numConstraints();
  double fa = 0.0, fb = 0.0;
  ASSERT_EQ(a.objective(z.data(), fa), b.objective(z.data(), fb)) << what;
  EXPECT_EQ(fa, fb) << what;
  Eigen::VectorXd ga(n), gb(n), ca(m), cb(m);
  ASSERT_TRUE(a.objectiveGradient(z.data(), ga.data()) && b.objectiveGradient(z.data(), gb.data())) << what;
  EXPECT_EQ(ga, gb) << what;
  ASSERT_TRUE(a.constraints(z.data(), ca.data()) && b.constraints(z.data(), cb.data())) << what;
  EXPECT_EQ(ca, cb) << what;
  Eigen::VectorXd ja(a.jacobianRows().size()), jb(b.jacobianRows().size());
  ASSERT_TRUE(a.jacobianValues(z.data(), ja.data()) && b.jacobianValues(z.data(), jb.data())) << what;
  EXPECT_EQ(ja, jb) << what;
  Eigen::VectorXd lambda(m), ha(a.hessianRows().size()), hb(b.hessianRows().size());
  for (int r = 0; r < m; ++r) lambda(r) = 0.5 + 0.5 * std::sin(1.0 + r) * (r % 2 ? -1.0 : 1.0);
  ASSERT_TRUE(a.hessianValues(z.data(), 0.7, lambda.data(), ha.data()) &&
              b.hessianValues(z.data(), 0.7, lambda.data(), hb.data()))
      << what;
  EXPECT_EQ(ha, hb) << what;
}

// A single problem is the one-phase program: the same variables, rows, entries, bounds,
// scales and values as its phase's own transcription, for every problem coopt knows, in
// both formulations.
TEST(DesignCollocation, EverySingleProblemIsItsOnePhaseProgramToTheBit) {
  for (const ProblemEntry& entry : testing::everyProblem().entries()) {
    const TrajectoryProblem problem = entry.make();
    for (ParamFormulation formulation : {ParamFormulation::kShared, ParamFormulation::kAugmented}) {
      CollocationOptions options = problem.defaults;
      options.formulation = formulation;
      options.knots = std::min(options.knots, 9);
      options.mesh.clear();
      const std::string what = entry.name + (formulation == ParamFormulation::kShared ? " (shared)" : " (augmented)");
      PhaseCollocation phase(problem, options);
      DesignCollocation program(problem, options);
      ASSERT_EQ(program.numVariables(), phase.numVariables()) << what;
      ASSERT_EQ(program.numConstraints(), phase.numConstraints()) << what;
      EXPECT_EQ(program.jacobianRows(), phase.jacobianRows()) << what;
      EXPECT_EQ(program.jacobianCols(), phase.jacobianCols()) << what;
      EXPECT_EQ(program.hessianRows(), phase.hessianRows()) << what;
      EXPECT_EQ(program.hessianCols(), phase.hessianCols()) << what;
      const int n = phase.numVariables(), m = phase.numConstraints();
      Eigen::VectorXd lo(n), hi(n), lo2(n), hi2(n), glo(m), ghi(m), glo2(m), ghi2(m);
      phase.variableBounds(lo, hi);
      program.variableBounds(lo2, hi2);
      EXPECT_TRUE(lo == lo2 && hi == hi2) << what;
      phase.constraintBounds(glo, ghi);
      program.constraintBounds(glo2, ghi2);
      EXPECT_TRUE(glo == glo2 && ghi == ghi2) << what;
      double fs = 0.0, fs2 = 0.0;
      Eigen::VectorXd vs(n), vs2(n), cs(m), cs2(m);
      ASSERT_EQ(phase.scaleFactors(fs, vs, cs), program.scaleFactors(fs2, vs2, cs2)) << what;
      EXPECT_TRUE(fs == fs2 && vs == vs2 && cs == cs2) << what;
      const Eigen::VectorXd z0 = phase.initialPoint();
      EXPECT_EQ(program.initialPoint(), z0) << what;
      expectSameBits(phase, program, z0, what + " at its guess");
      Eigen::VectorXd z1 = z0;
      for (int c = 0; c < n; ++c) z1(c) += 1e-3 * std::cos(0.3 * c) * (1.0 + std::abs(z0(c)));
      expectSameBits(phase, program, z1.cwiseMax(lo).cwiseMin(hi), what + " off its guess");
      if (m > 0) EXPECT_EQ(program.constraintLabel(0, z0.data()), phase.constraintLabel(0, z0.data())) << what;
      EXPECT_EQ(program.variableLabel(n - 1, z0.data()), phase.variableLabel(n - 1, z0.data())) << what;
    }
  }
}

// The bat's solve through the program ends where its phase's own does, to the bit, in as
// many iterations.
TEST(DesignCollocation, TheBatSolvedAsItsProgramIsItsPhaseSolvedToTheBit) {
  const ProblemEntry* bat = testing::everyProblem().find("bat_perch");
  ASSERT_NE(bat, nullptr);
  const TrajectoryProblem problem = bat->make();
  PhaseCollocation phase(problem);
  DesignCollocation program(problem);
  const IpoptSolver solver(IpoptOptions{});
  const SolverResult a = solver.solve(phase), b = solver.solve(program);
  ASSERT_TRUE(a.converged() && b.converged());
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.constraint_multipliers, b.constraint_multipliers);
}

// A program constraint ties a phase's final state to the design: the cart must stop at
// q(t_f) = c m, c = 2 m/kg. t*(d, m) grows with both, so m* = m_lo and d = c m_lo = 1 m
// (mass_rail's own move, rampTime). Its multiplier is -dt*/db for q(t_f) - c m = b, and
// q(t_f) = c m_lo + b moves the cart d + b: -dt*/dd = -t* / (2 d).
struct StopAtMassTimes {
  static constexpr int kArguments = 2, kOutputs = 1;
  template <typename T>
  void operator()(const T* v, T* c) const {
    c[0] = v[0] - 2.0 * v[1];
  }
};

CoDesignProblem railStoppingAtItsMass() {
  TrajectoryProblem rail = mass_rail::makeProblem();
  rail.final = LinearKnotConstraint{Eigen::RowVector2d(0.0, 1.0), Eigen::VectorXd::Zero(1)};  // at rest only
  rail.reference = ReferenceObjective{};
  CoDesignProblem program = onePhase(rail);
  program.constraints.push_back(makeProgramConstraint(
      "stop", StopAtMassTimes{},
      {ProgramVariable::state("mass_rail", "q", kLastKnot), ProgramVariable::design("mass")}, Eigen::VectorXd::Zero(1),
      Eigen::VectorXd::Zero(1)));
  return program;
}

TEST(DesignCollocation, AProgramConstraintOnAFinalStateAndTheDesignMeetsItsClosedForm) {
  const CoDesignProblem problem = railStoppingAtItsMass();
  DesignCollocation nlp(problem);
  const ConstraintBinding& stop = nlp.binding("stop");
  EXPECT_EQ(stop.rows, 1);
  EXPECT_EQ(stop.first_row, nlp.numConstraints() - 1);
  EXPECT_EQ(nlp.constraintLabel(stop.first_row, nlp.initialPoint().data()), "constraint stop, output 0");
  const SolverResult r = IpoptSolver(IpoptOptions{}).solve(nlp);
  ASSERT_TRUE(r.converged()) << r.message;
  const double t = rampTime(1.0, mass_rail::kMassLo, problem.tasks[0].problem.defaults.knots);
  EXPECT_NEAR(nlp.design(r.z.data())(0), mass_rail::kMassLo, 1e-7);
  EXPECT_NEAR(r.objective, t, 1e-6);
  EXPECT_NEAR(stop.multipliers(r.constraint_multipliers)(0), -t / 2.0, 1e-5);
  EXPECT_THROW(nlp.binding("no such"), std::out_of_range);
}

TEST(DesignCollocation, AProgramConstraintOnAVariableNoPhaseHasIsRefusedByName) {
  const auto refused = [](CoDesignProblem problem, const std::string& says) {
    try {
      DesignCollocation nlp(problem);
      ADD_FAILURE() << "accepted: " << says;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  CoDesignProblem p = railStoppingAtItsMass();
  p.constraints[0].variables[0].name = "x";
  refused(p, "'mass_rail' has no state 'x'");
  p = railStoppingAtItsMass();
  p.constraints[0].variables[1].name = "m";
  refused(p, "no parameter 'm'");
  p = railStoppingAtItsMass();
  p.constraints[0].variables[0].phase = "flight";
  refused(p, "no phase or task is named 'flight'");
  p = railStoppingAtItsMass();
  p.constraints[0].variables[0].knot = 99;
  refused(p, "knot 99");
  p = railStoppingAtItsMass();
  p.constraints[0].variables.pop_back();
  refused(p, "a function of 1 arguments");
  p = railStoppingAtItsMass();
  p.constraints.push_back(p.constraints[0]);
  refused(p, "appears twice");
}

TEST(DesignCollocation, CartsSharingTheirMassMeetTheClosedForm) {
  const int knots = mass_rail::makeProblem().defaults.knots;
  const double t_short = rampTime(1.0, mass_rail::kMassLo, knots), t_long = rampTime(1.5, mass_rail::kMassLo, knots);
  // Each t* grows with m, so every combination wants the lightest cart.
  const study::ProgramReport weighted = study::solve(rails(TaskCombination::kWeightedSum));
  ASSERT_TRUE(weighted.good()) << weighted.solver.message;
  EXPECT_NEAR(weighted.params(0), mass_rail::kMassLo, 1e-7);
  EXPECT_NEAR(weighted.tasks[0].report.solver.objective, t_short, 1e-6);
  EXPECT_NEAR(weighted.tasks[1].report.solver.objective, t_long, 1e-6);
  EXPECT_NEAR(weighted.solver.objective, t_short + 2.0 * t_long, 3e-6);
  const study::ProgramReport worst = study::solve(rails(TaskCombination::kWorstCase));
  ASSERT_TRUE(worst.good()) << worst.solver.message;
  EXPECT_NEAR(worst.params(0), mass_rail::kMassLo, 1e-7);
  EXPECT_NEAR(worst.solver.objective, 2.0 * t_long, 3e-6);  // max(w_k t_k) = 2 t_long
  EXPECT_NEAR(worst.tasks[0].report.solver.objective, t_short, 1e-6);  // re-solved at the shared mass
  EXPECT_TRUE(worst.tasks[0].resolved_at_design);
}

TEST(DesignCollocation, OneTaskIsTheSameOptimumAsSolvingItAlone) {
  CoDesignProblem one;
  one.name = "one";
  one.tasks = {{"rail", rail(1.0), 1.0}};
  const study::ProgramReport shared = study::solve(one);
  const study::SolveReport alone = study::solve(rail(1.0));
  ASSERT_TRUE(shared.good() && alone.good());
  EXPECT_NEAR(shared.solver.objective, alone.solver.objective, 1e-9 * alone.solver.objective);
  EXPECT_NEAR((shared.tasks[0].report.trajectory.x - alone.trajectory.x).cwiseAbs().maxCoeff(), 0.0, 1e-6);
}

TEST(DesignCollocation, EachPatternEntryIsThereOnceAndPSharesItsColumns) {
  DesignCollocation nlp(rails(TaskCombination::kWeightedSum));
  std::set<std::pair<int, int>> jacobian, hessian;
  for (size_t e = 0; e < nlp.jacobianRows().size(); ++e)
    EXPECT_TRUE(jacobian.insert({nlp.jacobianRows()[e], nlp.jacobianCols()[e]}).second) << "Jacobian entry " << e;
  for (size_t e = 0; e < nlp.hessianRows().size(); ++e) {
    EXPECT_GE(nlp.hessianRows()[e], nlp.hessianCols()[e]);
    EXPECT_TRUE(hessian.insert({nlp.hessianRows()[e], nlp.hessianCols()[e]}).second) << "Hessian entry " << e;
  }
  // The first task's z is the program's first columns, the mass in its place; the second
  // task's mass is that column, the rest of it its own.
  const PhaseCollocation& a = nlp.task(0);
  const int mass = a.parameterColumns(0).front();
  EXPECT_EQ(nlp.taskColumns(0)[mass], mass);
  EXPECT_EQ(nlp.taskColumns(1)[nlp.task(1).parameterColumns(0).front()], mass);
  EXPECT_EQ(nlp.numParams(), 1);
  EXPECT_EQ(nlp.taskOfColumn(mass), -1);
  EXPECT_EQ(nlp.numVariables(), a.numVariables() + nlp.task(1).numVariables() - 1);
  EXPECT_EQ(nlp.numConstraints(), a.numConstraints() + nlp.task(1).numConstraints());
}

TEST(DesignCollocation, RefusesTasksThatDoNotShareTheirDesign) {
  CoDesignProblem m = rails(TaskCombination::kWeightedSum);
  m.tasks[1].problem.param_bounds.upper(0) = 3.0;
  try {
    DesignCollocation nlp(m);
    FAIL() << "accepted different design bounds";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("task 'long'"), std::string::npos) << e.what();
  }
  m = rails(TaskCombination::kWeightedSum);
  m.tasks[1].name = "short";
  EXPECT_THROW(validate(m), std::invalid_argument);
  m = rails(TaskCombination::kWeightedSum);
  m.tasks[0].weight = -1.0;
  EXPECT_THROW(validate(m), std::invalid_argument);
  m.tasks[0].weight = m.tasks[1].weight = 0.0;  // nothing to minimise
  EXPECT_THROW(validate(m), std::invalid_argument);
  std::vector<CollocationOptions> options = tasksDefaults(rails(TaskCombination::kWeightedSum));
  options[1].formulation = ParamFormulation::kAugmented;
  EXPECT_THROW(DesignCollocation(rails(TaskCombination::kWeightedSum), options), std::invalid_argument);
}

// Every multi-task problem coopt knows (phases with their links), both combinations, a bound on
// the last task's objective, on coarse meshes (the same
// templated code), at its guess with multipliers of both signs.
TEST(EveryCoDesignProblem, DerivativesMatchFiniteDifferences) {
  for (const MultiTaskEntry& entry : testing::everyProblem().multiTaskEntries()) {
    for (TaskCombination combination : {TaskCombination::kWeightedSum, TaskCombination::kWorstCase}) {
      CoDesignProblem problem = entry.make();
      if (problem.phased() && combination == TaskCombination::kWorstCase) continue;  // phases' objectives add
      problem.combination = combination;
      problem.tasks.back().objective_upper = 1.0;  // a front's epsilon row too (study/task_front.h)
      std::vector<CollocationOptions> options = tasksDefaults(problem);
      for (CollocationOptions& o : options) o.knots = 7;
      DesignCollocation nlp(problem, options);
      Eigen::VectorXd lambda(nlp.numConstraints());
      for (int r = 0; r < lambda.size(); ++r) lambda(r) = 0.5 + 0.5 * std::sin(1.0 + r) * (r % 2 ? -1.0 : 1.0);
      const DerivativeCheck check = checkDerivatives(nlp, nlp.initialPoint(), 0.7, lambda);
      EXPECT_TRUE(check.passed()) << entry.name << " (" << toString(combination) << "): gradient "
                                  << check.gradient_error << ", Jacobian " << check.jacobian_error << ", Hessian "
                                  << check.hessian_error
                                  << (check.worst_hessian.empty() ? "" : ", worst " + check.worst_hessian[0].what);
    }
  }
}

}  // namespace
}  // namespace coopt
