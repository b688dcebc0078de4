// Warm starts (coopt/study/solve.h, WarmStartKind): from a nearby optimum the barrier starts
// small and stays on its branch, checked against an independent cold solve; a failed warm
// start falls back to the problem's guess and says so; a guess is left a guess. The
// optimum's multipliers start the duals too: on its own layout, or carried to another mesh
// (coopt/multiplier_places.h).
#include "coopt/study/solve.h"

#include <cmath>

#include <gtest/gtest.h>

#include "bat_perch/bat_perch.h"
#include "coopt/study/problem_edit.h"
#include "mass_rail/mass_rail.h"

namespace coopt::study {
namespace {

SolveOptions withKnots(const TrajectoryProblem& p, int knots) {
  SolveOptions o;
  CollocationOptions c = p.defaults;
  c.knots = knots;
  o.collocation = c;
  return o;
}

// Issue 21's figure: 161 knots from the 81-knot optimum in at most 20 iterations (Ipopt's
// default barrier took 58, to the 302.7 ms optimum), to the optimum the problem's own guess
// reaches on 161 knots.
TEST(WarmStart, TheBatOn161KnotsFromIts81KnotOptimumTakesAHandfulOfIterations) {
  const TrajectoryProblem p = bat_perch::makeProblem();
  const SolveReport coarse = solve(p, withKnots(p, 81));
  ASSERT_TRUE(coarse.good());
  SolveOptions warm = withKnots(p, 161);
  warm.warm_start = coarse.trajectory;
  warm.warm_start_kind = WarmStartKind::kNearbyOptimum;
  const SolveReport fine = solve(p, warm);
  ASSERT_TRUE(fine.good()) << fine.solver.message;
  EXPECT_TRUE(fine.start.warm);
  EXPECT_TRUE(fine.start.near_optimum);
  EXPECT_FALSE(fine.start.fell_back);
  EXPECT_LE(fine.solver.iterations, 20);
  const SolveReport cold = solve(p, withKnots(p, 161));
  ASSERT_TRUE(cold.good());
  EXPECT_FALSE(cold.start.warm);
  EXPECT_GT(cold.solver.iterations, fine.solver.iterations);
  EXPECT_NEAR(fine.solver.objective / cold.solver.objective, 1.0, 1e-5);
  // With the 81-knot multipliers carried to 161 knots: fewer iterations, the same optimum.
  // They miss the finer mesh's defects, so Ipopt starts them as a moved start (its adaptive
  // barrier), which ends nearer the NLP's optimum than a tol of 1e-8 leaves the others:
  // 1.5e-8 from 161 knots' 265.783408 ms at tol 1e-12, where fine is 1.6e-6 above it.
  warm.warm_multipliers = coarse.multipliers;
  const SolveReport dual = solve(p, warm);
  ASSERT_TRUE(dual.good()) << dual.solver.message;
  EXPECT_TRUE(dual.start.with_multipliers && dual.start.multipliers_mapped && dual.start.moved);
  EXPECT_LT(dual.solver.iterations, fine.solver.iterations);
  SolveOptions tight = withKnots(p, 161);
  tight.ipopt.tolerance = 1e-12;
  const SolveReport exact = solve(p, tight);
  ASSERT_TRUE(exact.solver.converged());
  EXPECT_NEAR(dual.solver.objective / exact.solver.objective, 1.0, 1e-7);
  EXPECT_NEAR(fine.solver.objective / exact.solver.objective, 1.0, 1e-5);
}

// Three iterations are too few from anywhere: the warm solve fails, the fallback from the
// problem's guess runs (and fails too), and the report says both.
TEST(WarmStart, AFailedWarmStartIsSolvedAgainFromTheGuessAndSaysSo) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  const SolveReport first = solve(p, SolveOptions{});
  ASSERT_TRUE(first.good());
  SolveOptions o;
  o.warm_start = first.trajectory;
  o.warm_start_kind = WarmStartKind::kNearbyOptimum;
  o.ipopt.max_iterations = 1;
  const SolveReport r = solve(p, o);
  EXPECT_TRUE(r.start.fell_back);
  EXPECT_FALSE(r.start.warm);  // the report is the fallback's
  EXPECT_EQ(r.start.warm_status, SolverStatus::kMaximumIterationsExceeded);
  EXPECT_EQ(r.start.warm_iterations, 1);
  EXPECT_EQ(r.solver.status, SolverStatus::kMaximumIterationsExceeded);
  // Converged warm starts keep their own report.
  o.ipopt.max_iterations = 3000;
  const SolveReport again = solve(p, o);
  EXPECT_TRUE(again.good());
  EXPECT_FALSE(again.start.fell_back);
  EXPECT_NEAR(again.solver.objective, first.solver.objective, 1e-8);
}

// A guess (multistart's random starts) keeps Ipopt's own barrier: the same iterations as
// with mu_init = 0.1 given outright, and no near-optimum mark.
TEST(WarmStart, AGuessIsStartedAsAnyGuess) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  SolveOptions o;
  o.warm_start = p.initial_guess(p.defaults.knots);
  const SolveReport r = solve(p, o);
  EXPECT_TRUE(r.start.warm);
  EXPECT_FALSE(r.start.near_optimum);
  o.ipopt.raw.emplace_back("mu_init", "0.1");
  EXPECT_EQ(solve(p, o).solver.iterations, r.solver.iterations);
}

SolveOptions warmFrom(const SolveReport& r, SolveOptions o) {
  o.warm_start = r.trajectory;
  o.warm_multipliers = r.multipliers;
  o.warm_start_kind = WarmStartKind::kNearbyOptimum;
  return o;
}

// Issue 21: the bat re-solved from its own optimum with its own multipliers is already
// there: Ipopt finds the start optimal (measured: 0 iterations; at most 3 allowed) and ends
// at the optimum the cold solve found, where the primal point alone takes longer.
TEST(WarmStart, TheBatFromItsOwnOptimumAndMultipliersConvergesInAFewIterations) {
  const TrajectoryProblem p = bat_perch::makeProblem();
  const SolveReport cold = solve(p, SolveOptions{});
  ASSERT_TRUE(cold.good());
  ASSERT_TRUE(cold.multipliers);
  const SolveReport warm = solve(p, warmFrom(cold, {}));
  ASSERT_TRUE(warm.good()) << warm.solver.message;
  EXPECT_TRUE(warm.start.with_multipliers);
  EXPECT_FALSE(warm.start.multipliers_unused);
  EXPECT_FALSE(warm.start.fell_back);
  EXPECT_FALSE(warm.start.moved);  // it meets its own constraints: kept where it is
  EXPECT_LE(warm.solver.iterations, 3);
  EXPECT_LT(warm.solver.iterations, cold.solver.iterations);
  EXPECT_NEAR(warm.trajectory.duration() / cold.trajectory.duration(), 1.0, 1e-9);
  EXPECT_NEAR(warm.solver.objective / cold.solver.objective, 1.0, 1e-9);
  // Without them the same point takes longer: the duals are what is saved.
  SolveOptions primal_only = warmFrom(cold, {});
  primal_only.warm_multipliers.reset();
  const SolveReport primal = solve(p, primal_only);
  ASSERT_TRUE(primal.solver.converged());
  EXPECT_FALSE(primal.start.with_multipliers);
  EXPECT_LT(warm.solver.iterations, primal.solver.iterations);
}

// Issue 21's sweep, one step of it: alpha_m fixed at 27.5 g, started from the 30 g optimum
// and its multipliers. That start misses the new point's dynamics, so it is a moved start
// (Ipopt's adaptive barrier; measured: 11 iterations, where the monotone barrier from 1e-7
// took 13 and the problem's guess 42), and it ends at the optimum an independent cold solve
// at tol 1e-12 reaches (272.129 ms), nearer it than the cold solve's tolerance leaves that.
TEST(WarmStart, ASweepsNeighbourIsAMovedStartThatEndsAtTheColdOptimum) {
  SolveSetup at30{bat_perch::makeProblem(), {}};
  apply(edit::FixParameter{"alpha_m", 0.030}, at30);
  const SolveReport from = solve(at30);
  ASSERT_TRUE(from.solver.converged());
  SolveSetup at275{bat_perch::makeProblem(), {}};
  apply(edit::FixParameter{"alpha_m", 0.0275}, at275);
  SolveSetup warm = at275;
  warm.options = warmFrom(from, {});
  const SolveReport r = solve(warm);
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_TRUE(r.start.near_optimum && r.start.with_multipliers && r.start.moved);
  EXPECT_FALSE(r.start.fell_back);
  EXPECT_LE(r.solver.iterations, 15);
  SolveSetup tight = at275;
  tight.options.ipopt.tolerance = 1e-12;
  const SolveReport exact = solve(tight);
  ASSERT_TRUE(exact.solver.converged());
  const SolveReport cold = solve(at275);
  ASSERT_TRUE(cold.solver.converged());
  const double warm_gap = std::abs(r.solver.objective / exact.solver.objective - 1.0);
  EXPECT_LT(warm_gap, 1e-7);
  EXPECT_LT(warm_gap, std::abs(cold.solver.objective / exact.solver.objective - 1.0));
}

// Multipliers of 21 knots index no row of 31 knots' NLP: they are carried to its mesh, to the
// optimum the primal-only warm start reaches, and the report says so.
TEST(WarmStart, MultipliersOfAnotherMeshAreCarriedToItAndTheReportSaysSo) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  const SolveReport coarse = solve(p, withKnots(p, 21));
  ASSERT_TRUE(coarse.good());
  const SolveReport with = solve(p, warmFrom(coarse, withKnots(p, 31)));
  SolveOptions primal_only = warmFrom(coarse, withKnots(p, 31));
  primal_only.warm_multipliers.reset();
  const SolveReport without = solve(p, primal_only);
  ASSERT_TRUE(with.good());
  EXPECT_TRUE(with.start.near_optimum);
  EXPECT_TRUE(with.start.with_multipliers && with.start.multipliers_mapped);
  EXPECT_FALSE(with.start.multipliers_unused || without.start.multipliers_unused || without.start.multipliers_mapped);
  EXPECT_LE(with.solver.iterations, without.solver.iterations);
  // The same optimum to the solver's tolerance: a tol of 1e-8 leaves t_f up to 6e-8 above
  // the 31-knot NLP's (1.41526229 s at tol 1e-12), and the two starts stop 2e-8 apart.
  EXPECT_NEAR(with.solver.objective / without.solver.objective, 1.0, 1e-7);
  // A layout this problem cannot have (a tampered file's): not used, and no throw.
  SolveOptions bad = warmFrom(coarse, withKnots(p, 31));
  bad.warm_multipliers->layout.collocation.knots = 1;
  const SolveReport b = solve(p, bad);
  ASSERT_TRUE(b.good());
  EXPECT_TRUE(b.start.multipliers_unused);
  EXPECT_FALSE(b.start.with_multipliers || b.start.multipliers_mapped);
  // A guess is no optimum: its multipliers are not used either.
  SolveOptions guess = warmFrom(coarse, withKnots(p, 21));
  guess.warm_start_kind = WarmStartKind::kGuess;
  const SolveReport g = solve(p, guess);
  EXPECT_FALSE(g.start.with_multipliers);
  EXPECT_TRUE(g.start.multipliers_unused);
}

// A warm start with multipliers that fails is solved again from the guess, without them,
// and the report says what the failed attempt had.
TEST(WarmStart, AFailedWarmStartWithMultipliersFallsBackAndSaysSo) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  const SolveReport first = solve(p, SolveOptions{});
  ASSERT_TRUE(first.good());
  SolveOptions o = warmFrom(first, {});
  auto edited = p;
  edited.param_bounds.lower(0) *= 1.5;  // a neighbour the optimum is not already the answer of
  o.ipopt.max_iterations = 1;
  const SolveReport r = solve(edited, o);
  EXPECT_TRUE(r.start.fell_back);
  EXPECT_TRUE(r.start.with_multipliers);  // the failed attempt's
  EXPECT_EQ(r.start.warm_iterations, 1);
  EXPECT_EQ(r.start.warm_status, SolverStatus::kMaximumIterationsExceeded);
}

}  // namespace
}  // namespace coopt::study

namespace coopt::study {
namespace {

// One solve path: a single problem's report is its one-phase program's only report, to the
// bit, and a program of several phases refuses one trajectory as its warm start by name.
TEST(OneSolvePath, ASingleProblemIsReportedAsItsOnePhaseProgram) {
  const TrajectoryProblem rail = mass_rail::makeProblem();
  const SolveReport alone = solve(rail);
  const ProgramReport program = solve(onePhase(rail));
  ASSERT_EQ(program.tasks.size(), 1u);
  const SolveReport& phase = program.tasks[0].report;
  ASSERT_TRUE(alone.good() && program.good());
  EXPECT_EQ(phase.solver.iterations, alone.solver.iterations);
  EXPECT_EQ(phase.solver.objective, alone.solver.objective);
  EXPECT_EQ(program.solver.objective, alone.solver.objective);
  EXPECT_EQ(phase.trajectory.x, alone.trajectory.x);
  EXPECT_EQ(program.params, alone.trajectory.p);
}

// A program constraint's value and multiplier are reported by name: the cart must stop at
// q(t_f) = 2 m/kg m (tests/core/design_collocation_test.cpp has the closed form): active,
// value 0, multiplier -t*/(2 d) with d = 1 m.
struct StopAtTwiceTheMass {
  static constexpr int kArguments = 2, kOutputs = 1;
  template <typename T>
  void operator()(const T* v, T* c) const {
    c[0] = v[0] - 2.0 * v[1];
  }
};

TEST(OneSolvePath, AProgramConstraintIsReportedByName) {
  TrajectoryProblem rail = mass_rail::makeProblem();
  rail.final = LinearKnotConstraint{Eigen::RowVector2d(0.0, 1.0), Eigen::VectorXd::Zero(1)};
  CoDesignProblem program = onePhase(rail);
  program.constraints.push_back(makeProgramConstraint(
      "stop", StopAtTwiceTheMass{},
      {ProgramVariable::state("mass_rail", "q", kLastKnot), ProgramVariable::design("mass")}, Eigen::VectorXd::Zero(1),
      Eigen::VectorXd::Zero(1)));
  const ProgramReport r = solve(program);
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  ASSERT_EQ(r.program_constraints.size(), 1u);
  EXPECT_EQ(r.program_constraints[0].name, "stop");
  EXPECT_NEAR(r.program_constraints[0].value(0), 0.0, 1e-8);
  EXPECT_NEAR(r.program_constraints[0].multipliers(0), -r.solver.objective / 2.0, 1e-5);
}

TEST(OneSolvePath, APhasedProgramRefusesOneTrajectoryAsItsWarmStart) {
  CoDesignProblem two = onePhase(mass_rail::makeProblem());
  two.tasks.push_back({"again", mass_rail::makeProblem(), 1.0});
  SolveOptions options;
  options.warm_start = mass_rail::makeProblem().initial_guess(21);
  try {
    solve(two, options);
    FAIL() << "accepted one trajectory for two tasks";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a warm start of one trajectory for a program of 2 tasks"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace coopt::study
