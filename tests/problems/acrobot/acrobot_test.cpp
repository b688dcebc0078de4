// Spong's acrobot: the plant's physics, then the swing-up with link 2 fixed and free.
//
// References, computed independently of the default transcription (trapezoid quadrature on
// 401 and 801 knots, Richardson-extrapolated; 401-knot Simpson agrees to 5e-5): the
// nominal design l2 = 2 m costs 174.91006 N^2 m^2 s; free, l2 = 2.20356 m costs 153.88661.
#include "acrobot/acrobot.h"

#include <cmath>
#include <random>
#include <vector>

#include <boost/numeric/odeint.hpp>
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "acrobot/acrobot_plant.h"
#include "study/solve_with.h"

namespace coopt {
namespace {

constexpr double kPi = 3.14159265358979323846;

study::SolveReport solveWithLength(double lo, double hi, const Trajectory* warm_start = nullptr) {
  TrajectoryProblem p = acrobot::makeProblem();
  p.param_bounds.lower(0) = lo;
  p.param_bounds.upper(0) = hi;
  return solveWith(p, p.defaults, IpoptOptions{}, warm_start);
}

void expectSwingUp(const study::SolveReport& o) {
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  EXPECT_TRUE(o.verified) << "elbow deviation " << o.headline_error << " rad";
  const Trajectory& tr = o.trajectory;
  EXPECT_NEAR(tr.duration(), acrobot::kDuration, 1e-12);
  EXPECT_LT(tr.x.row(0).norm(), 1e-8);
  const Eigen::Vector4d upright(kPi, 0.0, 0.0, 0.0);
  EXPECT_LT((tr.x.row(tr.numKnots() - 1).transpose() - upright).norm(), 1e-8);
  EXPECT_LE(tr.u.cwiseAbs().maxCoeff(), acrobot::kMaxTorque + 1e-8);
}

// The energy, coded apart from the equations of motion, must change at the rate of the
// elbow motor's power: dE/dt = grad E . f(x, u) = tau q2_dot, at any state and torque.
TEST(Acrobot, EnergyChangesAtTheElbowPower) {
  const acrobot::AcrobotDynamics plant;
  using Jet = ceres::Jet<double, 4>;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-5.0, 5.0), torque(-25.0, 25.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double x[4] = {angle(rng), angle(rng), rate(rng), rate(rng)}, u = torque(rng), l2 = 1.5 + 0.05 * trial;
    double xdot[4];
    plant(x, &u, &l2, xdot);
    Jet xj[4];
    for (int i = 0; i < 4; ++i) xj[i] = Jet(x[i], i);
    const Jet e = plant.energy(xj, Jet(l2));
    double rate_of_energy = 0.0;
    for (int i = 0; i < 4; ++i) rate_of_energy += e.v(i) * xdot[i];
    EXPECT_NEAR(rate_of_energy, u * x[3], 1e-10 * (1.0 + std::abs(e.a) + std::abs(u * x[3]))) << "trial " << trial;
  }
}

// Unforced and frictionless, the chaotic double pendulum keeps its energy.
TEST(Acrobot, UnforcedPlantConservesEnergy) {
  const acrobot::AcrobotDynamics plant;
  const double l2 = acrobot::kNominalLink2, u = 0.0;
  std::vector<double> x = {2.0, -1.0, 0.5, 3.0};
  const double e0 = plant.energy(x.data(), l2);
  namespace odeint = boost::numeric::odeint;
  odeint::integrate_adaptive(odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<std::vector<double>>()),
                             [&](const std::vector<double>& s, std::vector<double>& ds, double) {
                               plant(s.data(), &u, &l2, ds.data());
                             },
                             x, 0.0, 10.0, 1e-3);
  EXPECT_NEAR(plant.energy(x.data(), l2), e0, 1e-8 * std::abs(e0));
}

// The best l2 is interior: the cost is a well in l2 (160.5 at 2.1 m, 153.9 at 2.2 m, 164.2
// at 2.3 m), a length whose swing suits the 2 s horizon; Spong's 2 m costs 14 % more.
TEST(Acrobot, FreeLinkLengthIsInteriorAndBeatsTheNominalDesign) {
  const study::SolveReport nominal = solveWithLength(acrobot::kNominalLink2, acrobot::kNominalLink2);
  expectSwingUp(nominal);
  EXPECT_NEAR(nominal.solver.objective, 174.91006, 2e-3);  // 121 knots: 174.9102
  const study::SolveReport free = solveWithLength(acrobot::kMinLink2, acrobot::kMaxLink2);
  expectSwingUp(free);
  const double best = free.trajectory.p(0);
  EXPECT_NEAR(best, 2.20356, 1e-3);
  EXPECT_NEAR(free.solver.objective, 153.88661, 2e-3);
  EXPECT_LT(free.solver.objective, nominal.solver.objective - 15.0);
  // Stationary, not merely better: fixed a little either side, l2 costs more. The side
  // solves start from the optimum, as a designer's check would (from the default guess
  // the exact-Hessian Newton path at l2 = 2.18 or 2.22 strays to a point it calls
  // infeasible; L-BFGS happens to converge).
  for (double step : {-0.02, 0.02}) {
    const study::SolveReport side = solveWithLength(best + step, best + step, &free.trajectory);
    ASSERT_EQ(side.solver.status, SolverStatus::kSolveSucceeded) << step;
    EXPECT_GT(side.solver.objective, free.solver.objective + 0.05) << step;
  }
}

TEST(Acrobot, GuessDoesNotUseTheAnswer) {
  const TrajectoryProblem p = acrobot::makeProblem();
  const Trajectory g = p.initial_guess(p.defaults.knots);
  EXPECT_NEAR(g.p(0), acrobot::kNominalLink2, 1e-15);
  EXPECT_EQ(g.u.norm(), 0.0);
  EXPECT_EQ(g.x.rightCols(3).norm(), 0.0);
  EXPECT_NEAR(g.x(g.numKnots() - 1, 0), kPi, 1e-12);
}

}  // namespace
}  // namespace coopt
