#include "coopt/study/mesh_ladder.h"

#include <cmath>

#include <gtest/gtest.h>

#include "brachistochrone/brachistochrone.h"
#include "mass_rail/mass_rail.h"

namespace coopt::study {
namespace {

TEST(ObservedOrder, FitsTheFinestPointsAboveTheFloor) {
  const std::vector<int> n = {10, 20, 40, 80, 160};
  const std::vector<double> none(5, 0.0);
  std::vector<double> e;
  for (int k : n) e.push_back(3.0 * std::pow(k, -4.0));
  OrderFit fit = observedOrder(n, e, none);
  EXPECT_NEAR(fit.order, 4.0, 1e-12);
  EXPECT_EQ(fit.from, 40);
  EXPECT_EQ(fit.to, 160);
  // The finest point sits on its floor (the solver's tolerance): it is left out.
  e.back() = 1e-12;
  fit = observedOrder(n, e, std::vector<double>(5, 1e-10));
  EXPECT_NEAR(fit.order, 4.0, 1e-12);
  EXPECT_EQ(fit.from, 20);
  EXPECT_EQ(fit.to, 80);
  // A coarse pre-asymptotic point beyond the three finest does not count.
  e.front() = 1.0;
  e.back() = 3.0 * std::pow(160, -4.0);
  EXPECT_NEAR(observedOrder(n, e, none).order, 4.0, 1e-12);
  // Errors that stop falling (the solver's floor) end the stretch.
  EXPECT_TRUE(std::isnan(observedOrder({10, 20, 40}, {2e-10, 4e-10, 8e-10}, {0.0, 0.0, 0.0}).order));
  fit = observedOrder({10, 20, 40, 80}, {1e-4, 1e-6, 1e-8, 0.9e-8}, {0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(fit.order, std::log2(100.0), 1e-12);
  EXPECT_EQ(fit.to, 40);
  // Failed solves (NaN) are skipped; one usable point is no order.
  EXPECT_TRUE(std::isnan(observedOrder({10, 20}, {1e-3, std::nan("")}, {0.0, 0.0}).order));
}

// The mass on a rail from its default mesh (20 intervals) down and up: every rung converges,
// the rungs other than the anchor start warm, and the bang-bang time converges from above.
TEST(ConvergenceLadder, WarmStartsFromTheDefaultMeshOutwards) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  const std::vector<LadderRung> rungs = runLadder(p, Transcription::kHermiteSimpson, {40, 10, 20}, IpoptOptions{});
  ASSERT_EQ(rungs.size(), 3u);
  double previous = 1e9;
  for (const LadderRung& r : rungs) {
    ASSERT_TRUE(r.success) << r.intervals << ": " << r.status;
    EXPECT_TRUE(r.on_branch) << r.intervals;
    EXPECT_EQ(r.warm_started, r.intervals != 20) << r.intervals;  // 20 is nearest the default 20 intervals
    EXPECT_GT(r.objective, p.reference.value) << r.intervals;
    EXPECT_LT(r.objective, previous) << r.intervals;
    previous = r.objective;
  }
  EXPECT_EQ(rungs[0].intervals, 10);
  EXPECT_EQ(rungs[2].intervals, 40);
}

// The brachistochrone's t_f against the cycloid converges at each transcription's
// theoretical order (issue 4's criterion: within 0.5), on meshes above the solver's floor
// at tol 1e-10. Measured: trapezoid 1.99, hermite-simpson 4.00, lgl3 4.00, lgl4 5.68.
TEST(ConvergenceLadder, BrachistochroneTimeConvergesAtTheTheoreticalOrders) {
  const TrajectoryProblem p = brachistochrone::makeProblem();
  IpoptOptions ipopt;
  ipopt.tolerance = 1e-10;
  const struct {
    Transcription transcription;
    std::vector<int> intervals;
  } cases[] = {{Transcription::kTrapezoid, {40, 80, 160}},
               {Transcription::kHermiteSimpson, {10, 20, 40}},
               {Transcription::kLobatto3, {10, 20}},
               {Transcription::kLobatto4, {3, 4, 6}}};
  for (const auto& c : cases) {
    const std::vector<LadderRung> rungs = runLadder(p, c.transcription, c.intervals, ipopt);
    std::vector<double> errors;
    for (const LadderRung& r : rungs) {
      ASSERT_TRUE(r.on_branch) << toString(c.transcription) << " " << r.intervals << ": " << r.status;
      errors.push_back(std::abs(r.objective - p.reference.value));
    }
    const OrderFit fit = observedOrder(c.intervals, errors, std::vector<double>(errors.size(), 1e-11));
    EXPECT_NEAR(fit.order, theoreticalOrder(c.transcription), 0.5) << toString(c.transcription);
    EXPECT_EQ(fit.from, c.intervals.front()) << toString(c.transcription);
    EXPECT_EQ(fit.to, c.intervals.back()) << toString(c.transcription);
  }
}

}  // namespace
}  // namespace coopt::study
