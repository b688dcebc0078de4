// coopt/drawing.h: what a robot looks like, for figures and animations. A problem may
// give TrajectoryProblem::drawing, which maps one state (and the design parameters) to
// the outlines of its bodies in a vertical plane; `coopt solve` evaluates it along the
// collocated trajectory and writes the frames into solution.json ("drawing"), where
// `coopt plot` finds them. The plant's own kinematics should produce the outlines, so the
// picture is the model that was optimised, not a sketch of it.
//
//   p.drawing = [](const Eigen::VectorXd& x, const Eigen::VectorXd& alpha) {
//     return std::vector<coopt::Body>{{"cart", {{x(0) - 0.1, 0.0}, {x(0) + 0.1, 0.0}}}};
//   };
//
// Pitfalls:
//  1. The first point of the first body is the one whose path is traced (the bat's trunk
//     centre of mass, fig. 4.3); put the point worth following there.
//  2. Coordinates are metres in the plane of the figure: horizontal first, vertical second
//     (up positive).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace coopt {

/// One body as a polyline (closed when its last point repeats its first).
struct Body {
  std::string name;
  std::vector<Eigen::Vector2d> points;
  bool filled = false;  ///< draw as a filled polygon (e.g. the trunk) rather than a line
};

/// The bodies at state x with design parameters p (SI).
using Drawing = std::function<std::vector<Body>(const Eigen::VectorXd& x, const Eigen::VectorXd& p)>;

}  // namespace coopt
