// Mesh refinement (coopt/study/mesh_refinement.h): the split rule, the knots at switches,
// and refinement to a tolerance on the brachistochrone and the mass rail against their
// closed forms.
#include "coopt/study/mesh_refinement.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "brachistochrone/brachistochrone.h"
#include "brachistochrone_floor/brachistochrone_floor.h"
#include "goddard_rocket/goddard_rocket.h"
#include "mass_rail/mass_rail.h"

namespace coopt::study {
namespace {

TEST(MeshRefinement, SplitsAnIntervalByItsPredictedErrorAndNoOther) {
  // (1e-3 / 1e-6)^(1/4) = 5.6: six parts wanted, four allowed; 1e-9 is within the tolerance.
  EXPECT_EQ(refinedMesh({0.0, 0.5, 1.0}, {1e-3, 1e-9}, 1e-6, 4, 4),
            (std::vector<double>{0.0, 0.125, 0.25, 0.375, 0.5, 1.0}));
  // (8e-6 / 1e-6)^(1/3) = 2: halved.
  EXPECT_EQ(refinedMesh({0.0, 0.5, 1.0}, {1e-9, 8e-6}, 1e-6, 3, 4), (std::vector<double>{0.0, 0.5, 0.75, 1.0}));
  EXPECT_EQ(refinedMesh({0.0, 1.0}, {1e-9}, 1e-6, 4, 4), (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(refinedMesh({0.0, 1.0}, {NAN}, 1e-6, 4, 3), (std::vector<double>{0.0, 1.0 / 3, 2.0 / 3, 1.0}));
  EXPECT_THROW(refinedMesh({0.0, 1.0}, {1.0, 2.0}, 1e-6, 4, 4), std::invalid_argument);
  EXPECT_EQ(residualOrder(Transcription::kHermiteSimpson), 4);
  EXPECT_EQ(residualOrder(Transcription::kLobatto5), 6);
}

TEST(MeshRefinement, BracketsASwitchByAShrinkingShareOfItsRamp) {
  InputSwitch w;
  w.time = 0.5;  // of a 2 s trajectory: at fraction 0.25
  w.ramp_start = 0.4;
  w.ramp_end = 0.6;
  // d = max(0.005 * 0.2, sqrt(1e-10) * 2 / 4) = 1e-3 s either side, 5e-4 of t_f; the knot at 0.2 stays.
  const std::vector<KnotTarget> t = switchTargets({w}, 2.0, 1e-10, 0.005);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].time, 0.5);
  EXPECT_NEAR(t[0].half_width, 1e-3, 1e-15);
  const std::vector<double> m = meshWithKnotsAt({0.0, 0.2, 0.25, 0.3, 1.0}, t, 2.0);
  ASSERT_EQ(m.size(), 7u);
  EXPECT_EQ(m[1], 0.2);
  EXPECT_NEAR(m[2], 0.25 - 5e-4, 1e-15);
  EXPECT_EQ(m[3], 0.25);
  EXPECT_NEAR(m[4], 0.25 + 5e-4, 1e-15);
  EXPECT_EQ(m[5], 0.3);
  // A loose tolerance floors the bracket at sqrt(tol) t_f / 4 = 0.05 s, and drops the knots inside it.
  EXPECT_EQ(meshWithKnotsAt({0.0, 0.24, 0.26, 1.0}, switchTargets({w}, 2.0, 1e-2, 0.005), 2.0),
            (std::vector<double>{0.0, 0.225, 0.25, 0.275, 1.0}));
  // A target too near an end to bracket, or of no width, is left alone.
  EXPECT_EQ(meshWithKnotsAt({0.0, 1.0}, {{1e-5, 1e-3}, {0.5, 0.0}}, 2.0), (std::vector<double>{0.0, 1.0}));
  // A junction is bracketed by a share of the interval that holds it.
  ConstraintJunction j;
  j.time = 0.3;
  j.bracket_start = 0.2;
  j.bracket_end = 0.4;
  const std::vector<KnotTarget> jt = junctionTargets({j}, 0.1);
  ASSERT_EQ(jt.size(), 1u);
  EXPECT_EQ(jt[0].time, 0.3);
  EXPECT_NEAR(jt[0].half_width, 0.02, 1e-15);
  // Resolved: a ramp at most sqrt(tol) t_f wide.
  w.ramp_start = 0.0;
  w.ramp_end = 2e-5;
  EXPECT_TRUE(switchesResolved({w}, 2.0, 1e-10));
  EXPECT_FALSE(switchesResolved({w}, 1.0, 1e-10));
  EXPECT_TRUE(switchesResolved({}, 1.0, 1e-10));
}

// The cart's force jumps at t*/2 (mass_rail.h). From 20 knots, none at the switch, the
// refinement finds it, knots land on it, and the ramp's excess time (t* / sqrt(1 - w^2 /
// (3 T^2)) - t*, tests/problems/mass_rail) falls below 1e-9 s within three solves. Ipopt's
// tolerance and its bound relaxation (each ~1e-8 in t_f) are tightened to see it.
TEST(MeshRefinement, PutsKnotsOnTheCartsSwitchAndMeetsTheClosedForm) {
  SolveSetup setup{mass_rail::makeProblem(), {}};
  CollocationOptions c = setup.problem.defaults;
  c.knots = 20;
  setup.options.collocation = c;
  setup.options.ipopt.tolerance = 1e-10;
  setup.options.ipopt.bound_relax_factor = 0.0;
  RefinementOptions r;
  r.tolerance = 1e-9;
  const SolveReport s = refineMesh(setup, r);
  const double exact = setup.problem.reference.value;
  ASSERT_TRUE(s.good()) << s.solver.message;
  EXPECT_TRUE(meetsTolerance(s, r.tolerance));
  EXPECT_LE(s.refinement.size(), 3u);
  EXPECT_GT(s.refinement.front().objective - exact, 1e-4);  // the uniform mesh's ramp
  EXPECT_LT(std::abs(s.solver.objective - exact), 1e-9);
  ASSERT_EQ(s.refinement.back().switches.size(), 1u);
  EXPECT_NEAR(s.refinement.back().switches[0].time, exact / 2, 1e-6);
  double nearest = 1.0;
  for (int k = 0; k < s.trajectory.numKnots(); ++k)
    nearest = std::min(nearest, std::abs(s.trajectory.t(k) - exact / 2));
  EXPECT_LT(nearest, 1e-6);
  for (size_t k = 1; k < s.refinement.size(); ++k) {
    EXPECT_TRUE(s.refinement[k].warm_started);
    EXPECT_FALSE(s.refinement[k].restarted);
    EXPECT_LE(s.refinement[k].iterations, 10);  // warm, from a small barrier parameter
  }
}

// Two carts sharing their mass, 1 m and 1.5 m moves, refined together: each task on its own
// mesh gets knots on its own switch, and each meets the continuous closed form t*(d) =
// 2 sqrt(d m_lo / F) (mass_rail.h) at the lightest cart, as the single cart does above.
TEST(MeshRefinement, EachTaskOfAProgramIsRefinedOnItsOwnMeshToItsClosedForm) {
  CoDesignProblem carts;
  carts.name = "carts";
  for (double distance : {1.0, 1.5}) {
    TrajectoryProblem rail = mass_rail::makeProblem();
    rail.final.b(0) = distance;
    rail.defaults.knots = 20;
    carts.tasks.push_back({distance == 1.0 ? "short" : "long", rail, 1.0});
  }
  SolveOptions options;
  options.ipopt.tolerance = 1e-10;
  options.ipopt.bound_relax_factor = 0.0;
  RefinementOptions r;
  r.tolerance = 1e-9;
  const ProgramReport s = refineMesh(carts, options, r);
  ASSERT_TRUE(s.good()) << s.solver.message;
  EXPECT_NEAR(s.params(0), mass_rail::kMassLo, 1e-9);
  for (const TaskReport& t : s.tasks) {
    const double distance = t.name == "short" ? 1.0 : 1.5;
    const double exact = 2.0 * std::sqrt(distance * mass_rail::kMassLo / mass_rail::kMaxForce);
    EXPECT_TRUE(meetsTolerance(t.report, r.tolerance)) << t.name;
    ASSERT_GE(t.report.refinement.size(), 2u) << t.name;
    EXPECT_GT(t.report.refinement.front().objective - exact, 1e-4) << t.name;  // the uniform mesh's ramp
    EXPECT_LT(std::abs(t.report.solver.objective - exact), 1e-8) << t.name;
    double nearest = 1.0;
    for (int k = 0; k < t.report.trajectory.numKnots(); ++k)
      nearest = std::min(nearest, std::abs(t.report.trajectory.t(k) - exact / 2));
    EXPECT_LT(nearest, 1e-6) << t.name << ": no knot on its switch";
    EXPECT_TRUE(t.report.refinement.back().warm_started) << t.name;
  }
}

// The floor's arc begins at t_j = pi sqrt(c / (2 g)) (brachistochrone_floor.h): the refined
// mesh has a knot within 1e-3 s of it, and t_f meets the closed form to 1e-7 relative.
TEST(MeshRefinement, PutsAKnotWhereThePathConstraintBecomesActive) {
  namespace bf = brachistochrone_floor;
  SolveSetup setup{bf::makeProblem(), {}};
  RefinementOptions r;
  r.tolerance = 1e-8;
  const SolveReport s = refineMesh(setup, r);
  ASSERT_TRUE(s.good()) << s.solver.message;
  EXPECT_TRUE(meetsTolerance(s, r.tolerance));
  const double t_j = bf::kPi * std::sqrt(bf::kFloorDepth / (2.0 * bf::kGravity));
  ASSERT_GE(s.refinement.size(), 2u);
  ASSERT_EQ(s.refinement[s.refinement.size() - 2].junctions.size(), 1u);  // the pass that placed the knots
  double nearest = 1.0;
  for (const double k : s.options.mesh) nearest = std::min(nearest, std::abs(k * s.trajectory.duration() - t_j));
  EXPECT_LT(nearest, 1e-3);
  EXPECT_NEAR(s.solver.objective, bf::optimalTime(bf::kFloorDepth), 1e-7 * s.solver.objective);
}

// After burn-out the rocket's mass hovers within 1e-4 of its bound for 0.1 s before the
// interior point settles on it. The junction's knots bracket it within its own interval;
// bracketed by that whole stretch instead, a pass dropped 14 knots around it and the
// estimate swung between 2e-5 and 1.5e-4 for 8 passes. Now each pass adds intervals, and
// the optimum agrees with the default uniform mesh's to 1e-5.
TEST(MeshRefinement, AJunctionIsBracketedWithinItsInterval) {
  SolveSetup setup{goddard_rocket::makeProblem(), {}};
  RefinementOptions r;
  r.tolerance = 1e-6;
  const SolveReport s = refineMesh(setup, r);
  ASSERT_TRUE(s.good()) << s.solver.message;
  EXPECT_TRUE(meetsTolerance(s, r.tolerance));
  EXPECT_LE(s.refinement.size(), 4u);
  for (size_t k = 1; k < s.refinement.size(); ++k) EXPECT_GT(s.refinement[k].intervals, s.refinement[k - 1].intervals);
  const SolveReport uniform = solve(setup);
  ASSERT_TRUE(uniform.good());
  EXPECT_NEAR(s.solver.objective / uniform.solver.objective, 1.0, 1e-5);
  ASSERT_FALSE(s.refinement.front().junctions.empty());
  const ConstraintJunction& j = s.refinement.front().junctions.front();
  EXPECT_LE(j.bracket_start, j.time);
  EXPECT_LE(j.time, j.bracket_end);
  EXPECT_LT(j.bracket_end - j.bracket_start, 0.01 * s.trajectory.duration());
}

TEST(MeshRefinement, MeetsTheToleranceAndTheClosedForm) {
  SolveSetup setup{brachistochrone::makeProblem(), {}};
  CollocationOptions c = setup.problem.defaults;
  c.knots = 6;
  setup.options.collocation = c;
  RefinementOptions r;
  r.tolerance = 1e-8;
  const SolveReport s = refineMesh(setup, r);
  ASSERT_TRUE(s.good()) << s.solver.message;
  EXPECT_TRUE(meetsTolerance(s, r.tolerance)) << s.residual.max;
  ASSERT_GE(s.refinement.size(), 2u);
  EXPECT_EQ(s.refinement.front().intervals, 5);
  EXPECT_EQ(s.refinement.back().intervals, s.options.knots - 1);
  for (size_t k = 1; k < s.refinement.size(); ++k) EXPECT_GT(s.refinement[k].intervals, s.refinement[k - 1].intervals);
  EXPECT_LE(s.refinement.back().worst, r.tolerance);
  // Each pass starts from the pass before, its multipliers carried to the new mesh.
  EXPECT_TRUE(s.start.near_optimum && s.start.multipliers_mapped);
  // The closed form (a cycloid, brachistochrone.h) to the refined mesh's accuracy.
  EXPECT_NEAR(s.solver.objective, s.problem.reference.value, 1e-6 * s.problem.reference.value);
}

TEST(MeshRefinement, StopsAtItsLimitsAndRefusesABadTolerance) {
  SolveSetup setup{brachistochrone::makeProblem(), {}};
  RefinementOptions r;
  r.tolerance = 1e-15;
  r.max_passes = 2;
  const SolveReport s = refineMesh(setup, r);
  EXPECT_EQ(s.refinement.size(), 2u);
  EXPECT_FALSE(meetsTolerance(s, r.tolerance));
  EXPECT_TRUE(stoppedShort(s, r.tolerance));
  EXPECT_NE(shortfall(s, r.tolerance).find("(2 solves, 80 intervals) with the largest estimate"), std::string::npos)
      << shortfall(s, r.tolerance);
  // The cart's residual is zero on any mesh: one solve leaves only its switch unresolved.
  SolveSetup rail{mass_rail::makeProblem(), {}};
  RefinementOptions once;
  once.tolerance = 1e-9;
  once.max_passes = 1;
  const SolveReport o = refineMesh(rail, once);
  EXPECT_TRUE(stoppedShort(o, once.tolerance));
  EXPECT_NE(shortfall(o, once.tolerance).find("the switch of force at t = 0.70"), std::string::npos)
      << shortfall(o, once.tolerance);
  r.max_passes = 8;
  r.max_intervals = 30;
  EXPECT_LE(refineMesh(setup, r).options.knots - 1, 30);
  r.tolerance = 0.0;
  EXPECT_THROW(refineMesh(setup, r), std::invalid_argument);
}

}  // namespace
}  // namespace coopt::study
