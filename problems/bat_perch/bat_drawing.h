// bat_perch/bat_drawing.h: the side view (world x-z plane, x forward, z up) of the bat of
// thesis ch. 4.1, from the kinematics of appendix A (doubles only, positions only):
//   "trunk"   filled b_lx x b_lz rectangle, centre p1 = (b_x, b_z) (A.17), turned by
//             R1 = R_y(q_y) (A.12). Its points start at p1 and run out along the body x
//             axis to the front face before going round the corners and back (zero area
//             added): the first point is the trunk's centre of mass (fig. 4.3), and the
//             spur shows the heading.
//   "wing"    line from the wing joint p1 + R1 [0, b_ly/2, 0] to the tip, b_lx further along
//             R2 [0, 1, 0], R2 = R1 R_x(q_fl) (A.13, A.18); its midpoint is p2. Both wings
//             (A.14, A.19 read with R3) look the same from the side, so one is drawn. The
//             plate's hinge runs along the trunk's x axis, so seen from the side the line
//             is foreshortened to b_lx |sin q_fl| (zero with the wings spread flat).
//   "tail"    line from the joint p1 + R1 [-b_lx/2, 0, 0] to the tip, b_ly further along
//             R4 [-1, 0, 0], R4 = R1 R_y(q_t) (A.15, A.20 read with R4, NOTES.md); midpoint p4.
//   "shifter" filled c_l square centred at p5 = p1 + R1 [q_m, 0, 0] (A.21), turned by R5 = R1.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "bat_perch/bat_plant.h"
#include "coopt/drawing.h"

namespace coopt::bat_perch {

/// The bodies above, in that order, at state x = [q; qd] (4.1), with the dimensions of
/// `geometry` (Table A.1). The link masses do not change the picture.
std::vector<Body> drawBat(const BatDynamics& geometry, const Eigen::VectorXd& x);

}  // namespace coopt::bat_perch
