// bat_perch/bat_drawing.cpp: the bat's side view; see bat_drawing.h (appendix A, A.12-A.21).
#include "bat_perch/bat_drawing.h"

#include <cmath>

namespace coopt::bat_perch {
namespace {

// The x and z components of R_y(a) [vx, vy, vz]; R_y leaves the y component out of both.
Eigen::Vector2d rotateY(double a, double vx, double vz) {
  return {std::cos(a) * vx + std::sin(a) * vz, -std::sin(a) * vx + std::cos(a) * vz};
}

}  // namespace

std::vector<Body> drawBat(const BatDynamics& geometry, const Eigen::VectorXd& x) {
  const double qy = x(0), qfl = x(3), qt = x(4), qm = x(5);
  const Eigen::Vector2d p1(x(1), x(2));  // (A.17)
  // A point given in the trunk frame (A.12).
  auto trunk = [&](double vx, double vz) -> Eigen::Vector2d { return p1 + rotateY(qy, vx, vz); };
  const double hx = geometry.b_lx / 2, hz = geometry.b_lz / 2, hc = geometry.c_l / 2;

  Body body{"trunk", {p1, trunk(hx, 0), trunk(hx, hz), trunk(-hx, hz), trunk(-hx, -hz), trunk(hx, -hz),
                      trunk(hx, 0), p1}, true};
  // R2 [0, b_lx, 0] = R1 [0, b_lx cos q_fl, b_lx sin q_fl] (A.13); the joint is at p1 in x-z.
  const Eigen::Vector2d wing_tip = trunk(0, geometry.b_lx * std::sin(qfl));
  // R4 = R_y(q_y) R_y(q_t) = R_y(q_y + q_t) (A.15).
  const Eigen::Vector2d tail_joint = trunk(-hx, 0);
  const Eigen::Vector2d tail_tip = tail_joint + rotateY(qy + qt, -geometry.b_ly, 0);
  Body shifter{"shifter", {trunk(qm - hc, -hc), trunk(qm + hc, -hc), trunk(qm + hc, hc), trunk(qm - hc, hc),
                           trunk(qm - hc, -hc)}, true};  // (A.16, A.21)
  return {body, Body{"wing", {p1, wing_tip}, false}, Body{"tail", {tail_joint, tail_tip}, false}, shifter};
}

}  // namespace coopt::bat_perch
