// brachistochrone/brachistochrone_plant.h: a bead sliding without friction under gravity
// along a wire whose slope is the input, as an AutoDiffPlant functor (autodiff_plant.h).
//
// Convention: x to the right, y DOWNWARD (so the drop is positive), theta the path angle
// below the horizontal. The speed v along the path changes only through gravity's
// tangential component (the usual state form, e.g. Bryson & Ho, Applied Optimal Control):
//   x' = v cos(theta),   y' = v sin(theta),   v' = g sin(theta).
// The design parameter is the drop height h of the end point. A knot constraint is a
// constant A x = b, so h must enter the dynamics: the vertical state is eta = y / h, the
// fraction of the drop done, with eta' = v sin(theta) / h, and the end condition is eta = 1.
//
//   x = [x, eta, v],  u = [theta],  p = [h]
#pragma once

#include <array>
#include <string>
#include <vector>

namespace coopt::brachistochrone {

// C is the constant's scalar: double in a solve, a Jet in the sensitivity report
// (coopt/model_constants.h).
template <typename C = double>
struct BrachistochroneDynamicsT {
  static constexpr int kStates = 3, kInputs = 1, kParams = 1, kConstants = 1;
  C gravity = C(9.81);  // [m/s^2]

  std::vector<std::string> constantNames() const { return {"gravity"}; }
  std::vector<std::string> constantUnits() const { return {"m/s^2"}; }
  std::array<double, 1> constantValues() const { return {gravity}; }  // used with C = double only
  template <typename T>
  BrachistochroneDynamicsT<T> withConstants(const T* c) const {
    return BrachistochroneDynamicsT<T>{c[0]};
  }

  std::vector<std::string> stateNames() const { return {"x", "eta", "v"}; }
  std::vector<std::string> inputNames() const { return {"theta"}; }
  std::vector<std::string> paramNames() const { return {"drop"}; }

  // The drop h is the T-typed p[0], never a member, so its Jacobian column is kept.
  template <typename T>
  void operator()(const T* x, const T* u, const T* p, T* xdot) const {
    const T s = sin(u[0]);
    xdot[0] = x[2] * cos(u[0]);
    xdot[1] = x[2] * s / p[0];
    xdot[2] = gravity * s;
  }
};

using BrachistochroneDynamics = BrachistochroneDynamicsT<>;

}  // namespace coopt::brachistochrone
