// Every problem's drawing (coopt/drawing.h): it is set, finite and follows the state at
// both ends of the default guess; then each picture against geometry computed here
// independently: the bat's bodies against the reference kinematics of appendix A
// (bat_perch/bat_kinematics.h, A.12-A.21), the pendulums' positions against the plants'
// own energies, the sliding bodies against their states.
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "acrobot/acrobot_plant.h"
#include "cart_pole/cart_pole_plant.h"
#include "coopt/problem_registry.h"
#include "problems/every_problem.h"
#include "problems/bat_perch/bat_kinematics.h"

namespace coopt {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-12;

using testing::everyProblem;

TrajectoryProblem problem(const std::string& name) { return everyProblem().find(name)->make(); }

std::vector<Body> draw(const TrajectoryProblem& p, std::vector<double> x, std::vector<double> params) {
  return p.drawing(Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())),
                   Eigen::Map<Eigen::VectorXd>(params.data(), static_cast<Eigen::Index>(params.size())));
}

// The body called name; a failure (and an empty body) if there is none.
Body named(const std::vector<Body>& bodies, const std::string& name) {
  for (const Body& b : bodies)
    if (b.name == name) return b;
  ADD_FAILURE() << "no body " << name;
  return Body{};
}

// Signed area and area centroid of a closed polygon (shoelace).
double area(const Body& b) {
  double a = 0;
  for (size_t i = 0; i + 1 < b.points.size(); ++i)
    a += b.points[i].x() * b.points[i + 1].y() - b.points[i + 1].x() * b.points[i].y();
  return a / 2;
}
Eigen::Vector2d centroid(const Body& b) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (size_t i = 0; i + 1 < b.points.size(); ++i) {
    const Eigen::Vector2d &p = b.points[i], &q = b.points[i + 1];
    c += (p + q) * (p.x() * q.y() - q.x() * p.y());
  }
  return c / (6 * area(b));
}
bool contains(const Body& b, const Eigen::Vector2d& point) {
  for (const Eigen::Vector2d& p : b.points)
    if ((p - point).norm() < 1e-12) return true;
  return false;
}

std::vector<std::string> problemNames() {
  std::vector<std::string> names;
  for (const ProblemEntry& e : everyProblem().entries()) names.push_back(e.name);
  return names;
}

class EveryDrawing : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryDrawing, IsSetFiniteAndFollowsTheStateAtBothEndsOfTheGuess) {
  const TrajectoryProblem p = problem(GetParam());
  ASSERT_TRUE(p.drawing) << GetParam() << " has no drawing";
  const Trajectory g = p.initial_guess(p.defaults.knots);
  std::vector<std::vector<Body>> ends;
  for (int k : {0, g.numKnots() - 1}) {
    const std::vector<Body> bodies = p.drawing(g.x.row(k).transpose(), g.p);
    ASSERT_GE(bodies.size(), 1u) << "knot " << k;
    std::set<std::string> names;
    for (const Body& b : bodies) {
      EXPECT_TRUE(names.insert(b.name).second) << "body name '" << b.name << "' repeats";
      EXPECT_FALSE(b.name.empty());
      EXPECT_GE(b.points.size(), 2u) << b.name;
      for (const Eigen::Vector2d& pt : b.points) EXPECT_TRUE(pt.allFinite()) << b.name << ", knot " << k;
      if (b.filled && !b.points.empty()) {  // a closed polygon with an area
        EXPECT_GE(b.points.size(), 4u) << b.name;
        EXPECT_TRUE(b.points.front().isApprox(b.points.back(), 0.0)) << b.name << " is not closed";
        EXPECT_GT(std::abs(area(b)), 0.0) << b.name;
      }
    }
    ends.push_back(bodies);
  }
  // The guess moves between its ends, so the picture must too.
  bool moved = ends[0].size() != ends[1].size();
  for (size_t i = 0; !moved && i < ends[0].size(); ++i)
    for (size_t j = 0; !moved && j < ends[0][i].points.size() && j < ends[1][i].points.size(); ++j)
      moved = (ends[0][i].points[j] - ends[1][i].points[j]).norm() > 1e-9;
  EXPECT_TRUE(moved) << "the drawing ignores the state";
}

INSTANTIATE_TEST_SUITE_P(Every, EveryDrawing, ::testing::ValuesIn(problemNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ---- bat_perch: side view (x, z) of the reference kinematics of appendix A.
namespace ref = bat_perch::reference;
const ref::Geometry kBat;  // Table A.1: b_lx = 0.1, b_ly = 0.04, b_lz = 0.04, c_l = 0.01 m
const std::array<std::array<double, 6>, 4> kBatPoses = {{
    {-kPi / 3, 0.0, 0.0, 0.0, 0.0, 0.0},  // (4.9) start, wings flat
    {-1.0, 0.13, -2.4, 0.7, -0.9, 0.025},
    {-kPi, 0.0, 0.0, kPi / 2, kPi / 2, -0.04},  // (4.9) end, joints at their bounds
    {0.3, -0.1, -0.5, -1.2, 0.4, 0.0},
}};

struct BatPicture {
  std::vector<Body> bodies;
  std::array<Eigen::Vector2d, 5> p;     // p_1..p_5 (A.17-A.21) in x-z
  std::array<Eigen::Matrix3d, 5> R;     // R_1..R_5 (A.12-A.16)
  Eigen::Vector2d inTrunk(double x, double y, double z) const {  // p_1 + R_1 [x, y, z]
    const Eigen::Vector3d w = R[0] * Eigen::Vector3d(x, y, z);
    return p[0] + Eigen::Vector2d(w.x(), w.z());
  }
};

BatPicture batPicture(const std::array<double, 6>& q) {
  std::vector<double> x(q.begin(), q.end());
  x.resize(12, 0.5);  // rates do not move the picture
  BatPicture b;
  b.bodies = draw(problem("bat_perch"), x, {0.01, 0.01, 0.03});
  std::array<ref::Vec3<double>, 5> p;
  ref::pose(q.data(), kBat, p, b.R);
  for (int i = 0; i < 5; ++i) b.p[i] = Eigen::Vector2d(p[i].x(), p[i].z());
  return b;
}

TEST(BatDrawing, FirstPointIsTheTrunkCentreOfMass) {
  for (const auto& q : kBatPoses) {
    const BatPicture b = batPicture(q);
    ASSERT_FALSE(b.bodies.empty());
    EXPECT_EQ(b.bodies[0].name, "trunk");
    ASSERT_FALSE(b.bodies[0].points.empty());
    EXPECT_NEAR((b.bodies[0].points[0] - Eigen::Vector2d(q[1], q[2])).norm(), 0.0, kTol);  // (b_x, b_z), A.17
    EXPECT_NEAR((b.bodies[0].points[0] - b.p[0]).norm(), 0.0, kTol);
  }
}

TEST(BatDrawing, TrunkIsItsBoxSeenFromTheSideTurnedByThePitch) {
  for (const auto& q : kBatPoses) {
    const BatPicture b = batPicture(q);
    const Body trunk = named(b.bodies, "trunk");
    EXPECT_TRUE(trunk.filled);
    for (double sx : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0})
        EXPECT_TRUE(contains(trunk, b.inTrunk(sx * kBat.blx / 2, 0, sz * kBat.blz / 2)))
            << "corner (" << sx << ", " << sz << ") missing at q_y = " << q[0];
    for (const Eigen::Vector2d& pt : trunk.points) {  // nothing outside the box
      const Eigen::Vector3d d = b.R[0].transpose() * Eigen::Vector3d(pt.x() - q[1], 0, pt.y() - q[2]);
      EXPECT_LE(std::abs(d.x()), kBat.blx / 2 + kTol);
      EXPECT_LE(std::abs(d.z()), kBat.blz / 2 + kTol);
    }
    EXPECT_NEAR(std::abs(area(trunk)), kBat.blx * kBat.blz, kTol);
    EXPECT_NEAR((centroid(trunk) - b.p[0]).norm(), 0.0, 1e-10);
  }
  // Pitch q_y about y turns the nose (body x) from +x towards -z: at q_y = pi/2 it points down.
  const BatPicture down = batPicture({kPi / 2, 0, 0, 0, 0, 0});
  EXPECT_TRUE(contains(named(down.bodies, "trunk"), Eigen::Vector2d(kBat.blz / 2, -kBat.blx / 2)));
}

TEST(BatDrawing, WingRunsFromItsJointThroughItsCentreOfMassToItsTip) {
  for (const auto& q : kBatPoses) {
    const BatPicture b = batPicture(q);
    const Body wing = named(b.bodies, "wing");
    ASSERT_EQ(wing.points.size(), 2u);
    const Eigen::Vector2d joint = b.inTrunk(0, kBat.bly / 2, 0);  // the joint, A.18
    EXPECT_NEAR((wing.points[0] - joint).norm(), 0.0, kTol);
    // Its midpoint is the wing's centre of mass; both wings coincide from the side.
    const Eigen::Vector2d mid = (wing.points[0] + wing.points[1]) / 2;
    EXPECT_NEAR((mid - b.p[1]).norm(), 0.0, kTol) << "left wing, q_fl = " << q[3];
    EXPECT_NEAR((mid - b.p[2]).norm(), 0.0, kTol) << "right wing, q_fl = " << q[3];
    EXPECT_NEAR((wing.points[1] - wing.points[0]).norm(), kBat.blx * std::abs(std::sin(q[3])), kTol);
  }
  // Folded up (q_fl = pi/2) the wing shows its full side b_lx, along the trunk's z axis.
  const BatPicture up = batPicture({0, 0, 0, kPi / 2, 0, 0});
  EXPECT_NEAR((named(up.bodies, "wing").points[1] - Eigen::Vector2d(0, 0.1)).norm(), 0.0, kTol);
}

TEST(BatDrawing, TailHangsFromTheRearFaceAtItsJointAngle) {
  for (const auto& q : kBatPoses) {
    const BatPicture b = batPicture(q);
    const Body tail = named(b.bodies, "tail");
    ASSERT_EQ(tail.points.size(), 2u);
    EXPECT_NEAR((tail.points[0] - b.inTrunk(-kBat.blx / 2, 0, 0)).norm(), 0.0, kTol);  // A.20
    EXPECT_NEAR(((tail.points[0] + tail.points[1]) / 2 - b.p[3]).norm(), 0.0, kTol);  // its CoM
    EXPECT_NEAR((tail.points[1] - tail.points[0]).norm(), kBat.bly, kTol);
  }
}

TEST(BatDrawing, ShifterIsItsCubeAtItsCoordinate) {
  for (const auto& q : kBatPoses) {
    const BatPicture b = batPicture(q);
    const Body shifter = named(b.bodies, "shifter");
    EXPECT_TRUE(shifter.filled);
    EXPECT_NEAR(std::abs(area(shifter)), kBat.cl * kBat.cl, kTol);
    EXPECT_NEAR((centroid(shifter) - b.p[4]).norm(), 0.0, 1e-10);  // A.21
    EXPECT_NEAR((b.p[4] - b.inTrunk(q[5], 0, 0)).norm(), 0.0, kTol);
  }
}

// ---- cart_pole: the tip is where the plant's Lagrangian puts the point mass.
TEST(CartPoleDrawing, PoleTipIsThePointMassOfTheLagrangian) {
  const TrajectoryProblem p = problem("cart_pole");
  const cart_pole::CartPoleDynamics plant;
  for (double l : {0.45, 0.5, 0.55})
    for (const std::array<double, 4>& x : {std::array<double, 4>{0.3, 2.1, 0.7, -1.9},
                                           std::array<double, 4>{-1.2, -0.4, -0.5, 3.0}}) {
      auto tipAt = [&](double q1, double q2) { return draw(p, {q1, q2, 0, 0}, {l})[0].points[0]; };
      const std::vector<Body> bodies = draw(p, {x[0], x[1], x[2], x[3]}, {l});
      const Body pole = bodies[0];
      EXPECT_EQ(pole.name, "pole");
      ASSERT_EQ(pole.points.size(), 2u);
      const Eigen::Vector2d pivot = pole.points[1];
      EXPECT_NEAR((pole.points[0] - pivot).norm(), l, kTol);
      EXPECT_NEAR(pivot.x(), x[0], kTol);
      EXPECT_NEAR((centroid(named(bodies, "cart")) - pivot).norm(), 0.0, 1e-10);  // the pivot is the cart's centre
      // Potential: V = m2 g (tip height above the pivot).
      const double rest[4] = {x[0], x[1], 0, 0};
      EXPECT_NEAR(plant.m2 * plant.gravity * (pole.points[0].y() - pivot.y()), plant.energy(rest, l), 1e-12);
      // Kinetic: the tip's velocity, by central differences along the rates, gives T.
      const double e = 1e-6;
      const Eigen::Vector2d v =
          (tipAt(x[0] + e * x[2], x[1] + e * x[3]) - tipAt(x[0] - e * x[2], x[1] - e * x[3])) / (2 * e);
      const double kinetic = 0.5 * plant.m1 * x[2] * x[2] + 0.5 * plant.m2 * v.squaredNorm();
      EXPECT_NEAR(kinetic, plant.energy(x.data(), l) - plant.energy(rest, l), 1e-8);
    }
}

// ---- acrobot: link lengths, joint angles, and heights against the plant's potential.
TEST(AcrobotDrawing, LinksHaveTheirLengthsAnglesAndPotentialEnergy) {
  const TrajectoryProblem p = problem("acrobot");
  const acrobot::AcrobotDynamics plant;
  for (double l2 : {1.5, 2.0, 2.5})
    for (const std::array<double, 2>& q : {std::array<double, 2>{0.4, 1.1}, std::array<double, 2>{2.9, -2.0}}) {
      const std::vector<Body> bodies = draw(p, {q[0], q[1], 0, 0}, {l2});
      const Body link2 = bodies[0], link1 = named(bodies, "link1");
      EXPECT_EQ(link2.name, "link2");
      ASSERT_EQ(link2.points.size(), 2u);
      ASSERT_EQ(link1.points.size(), 2u);
      const Eigen::Vector2d tip = link2.points[0], elbow = link2.points[1];
      EXPECT_NEAR((link1.points[0] - elbow).norm(), 0.0, kTol);
      EXPECT_NEAR(link1.points[1].norm(), 0.0, kTol);  // the fixed pivot
      EXPECT_NEAR(elbow.norm(), 1.0, kTol);             // l1 = 1 m (Spong 1994)
      EXPECT_NEAR((tip - elbow).norm(), l2, kTol);
      // q1 from straight down, q2 relative to link 1, both counter-clockwise.
      const Eigen::Vector2d a = elbow, b = tip - elbow;
      EXPECT_NEAR(std::atan2(a.x(), -a.y()), q[0], 1e-12);
      EXPECT_NEAR(std::remainder(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)) - q[1], 2 * kPi), 0.0, 1e-12);
      // Uniform rods: V = g (m1 z_mid1 + m2 z_mid2).
      const double rest[4] = {q[0], q[1], 0, 0};
      const double v = plant.gravity * (plant.m1 * elbow.y() / 2 + plant.m2 * (elbow + tip).y() / 2);
      EXPECT_NEAR(v, plant.energy(rest, l2), 1e-12);
    }
}

// ---- brachistochrone: the bead at (x, -eta h) (y is down in the plant), the line x = D.
TEST(BrachistochroneDrawing, BeadIsAtItsPositionAndTheTargetIsTheLineXEqualsD) {
  const TrajectoryProblem p = problem("brachistochrone");
  for (double h : {0.2, 0.637, 2.0})
    for (const std::array<double, 3>& x :
         {std::array<double, 3>{0.25, 0.4, 1.0}, std::array<double, 3>{1.0, 1.0, 3.0}}) {
      const std::vector<Body> bodies = draw(p, {x[0], x[1], x[2]}, {h});
      const Body bead = bodies[0], target = named(bodies, "target");
      EXPECT_EQ(bead.name, "bead");
      EXPECT_NEAR((bead.points[0] - Eigen::Vector2d(x[0], -x[1] * h)).norm(), 0.0, kTol);
      EXPECT_NEAR((centroid(bead) - bead.points[0]).norm(), 0.0, 1e-10);
      ASSERT_EQ(target.points.size(), 2u);
      for (const Eigen::Vector2d& pt : target.points) EXPECT_NEAR(pt.x(), 1.0, kTol);  // D = 1 m
      // It spans the end point (D, -h) where eta = 1.
      EXPECT_LE(std::min(target.points[0].y(), target.points[1].y()), -h);
      EXPECT_GE(std::max(target.points[0].y(), target.points[1].y()), -h);
    }
}

// ---- mass_rail: the cart centred at q, the goal marked at d.
TEST(MassRailDrawing, CartIsCentredAtItsPositionAndTheTargetAtD) {
  const TrajectoryProblem p = problem("mass_rail");
  for (double q : {-0.7, 0.0, 0.4, 1.0}) {
    const std::vector<Body> bodies = draw(p, {q, 2.0}, {1.0});
    const Body cart = bodies[0], target = named(bodies, "target");
    EXPECT_EQ(cart.name, "cart");
    EXPECT_TRUE(cart.filled);
    EXPECT_NEAR((cart.points[0] - Eigen::Vector2d(q, 0.0)).norm(), 0.0, kTol);
    EXPECT_NEAR((centroid(cart) - cart.points[0]).norm(), 0.0, 1e-10);
    ASSERT_FALSE(target.points.empty());
    for (const Eigen::Vector2d& pt : target.points) EXPECT_NEAR(pt.x(), 1.0, kTol);  // d = 1 m
  }
}

// ---- the example plugin: the rod from the bob to the pivot.
TEST(PendulumPluginDrawing, RodRunsFromTheBobToThePivot) {
  const TrajectoryProblem p = problem("pendulum_swing_up");
  for (double l : {0.3, 0.65, 1.0})
    for (double theta : {0.0, 0.8, kPi, -2.5}) {
      const Body rod = draw(p, {theta, 1.0}, {l})[0];
      ASSERT_EQ(rod.points.size(), 2u);
      EXPECT_NEAR((rod.points[0] - l * Eigen::Vector2d(std::sin(theta), -std::cos(theta))).norm(), 0.0, kTol);
      EXPECT_NEAR(rod.points[1].norm(), 0.0, kTol);
    }
}

}  // namespace
}  // namespace coopt
