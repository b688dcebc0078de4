// bat_perch/bat_plant.h: the five-body perching-bat model of thesis chapter 4.1 as a
// manipulator-form functor (see coopt/manipulator_plant.h for the contract).
//
//   q = [q_y, b_x, b_z, q_fl, q_t, q_m]      (4.1): pitch, trunk position, wing, tail, shifter
//   x = [q; qd],  u = [u_fl, u_t, u_m],  p = alpha = [alpha_fl, alpha_t, alpha_m]  (4.8)
//
// H and N are the closed forms printed in appendix A, read with the corrections in
// thesis/NOTES.md: `q_c` is q_m, and the first term of N1 is 2 alpha_m q_m qd_m qd_y.
// All quantities are SI (Table A.1 lists grams; they are kilograms here).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <ceres/jet.h>
#include <Eigen/Core>

#include "coopt/manipulator_plant.h"

namespace coopt::bat_perch {

// C is the scalar of the model constants: double in every solve, a Jet only when the
// sensitivity report differentiates through them (coopt/model_constants.h).
template <typename C = double>
struct BatDynamicsT {
  static constexpr int kDof = 6, kStates = 12, kInputs = 3, kParams = 3, kConstants = 6;

  // Table A.1 (SI). The link masses alpha are NOT here: they are design parameters and
  // must arrive as T-typed arguments so that their Jacobian columns are differentiated.
  C b_lx = C(0.1);   // trunk length [m]; also the wings' side
  C b_ly = C(0.04);  // trunk width [m]; also the tail's side
  C b_lz = C(0.04);  // trunk height [m]
  C c_l = C(0.01);   // shifter cube side [m]
  C m_b = C(0.050);  // trunk mass [kg]
  C gravity = C(9.81); // [m/s^2]

  std::vector<std::string> constantNames() const { return {"b_lx", "b_ly", "b_lz", "c_l", "m_b", "gravity"}; }
  std::vector<std::string> constantUnits() const { return {"m", "m", "m", "m", "kg", "m/s^2"}; }
  std::array<double, kConstants> constantValues() const {
    return {b_lx, b_ly, b_lz, c_l, m_b, gravity};  // used with C = double only
  }
  /// A copy whose constants are c, in constantNames() order.
  template <typename T>
  BatDynamicsT<T> withConstants(const T* c) const {
    BatDynamicsT<T> d;
    d.b_lx = c[0];
    d.b_ly = c[1];
    d.b_lz = c[2];
    d.c_l = c[3];
    d.m_b = c[4];
    d.gravity = c[5];
    return d;
  }

  std::vector<std::string> stateNames() const {
    return {"q_y",  "b_x",  "b_z",  "q_fl",  "q_t",  "q_m",
            "qd_y", "bd_x", "bd_z", "qd_fl", "qd_t", "qd_m"};
  }
  std::vector<std::string> inputNames() const { return {"u_fl", "u_t", "u_m"}; }
  std::vector<std::string> paramNames() const { return {"alpha_fl", "alpha_t", "alpha_m"}; }

  /// Generalised mass matrix H(q, alpha) = d^2 T / d qd^2 (4.5), closed form of appendix A.
  /// It depends on q_y, q_fl, q_t, q_m only: the trunk position b_x, b_z does not enter.
  template <typename T>
  void massMatrix(const T* q, const T* alpha, Eigen::Matrix<T, 6, 6>& H) const {
    using std::cos;
    using std::sin;
    const T &qy = q[0], &qfl = q[3], &qt = q[4], &qm = q[5];
    const T &afl = alpha[0], &at = alpha[1], &am = alpha[2];
    const T sy = sin(qy), cy = cos(qy), sfl = sin(qfl), cfl = cos(qfl), ct = cos(qt);
    const T sty = sin(qt + qy), cty = cos(qt + qy);
    const C lx = b_lx, ly = b_ly, lz = b_lz;
    const T mass = m_b + 2.0 * afl + at + am;  // total mass M

    H.setZero();  // H14, H16, H23, H45, H46, H56 vanish
    H(0, 0) = (lx * lx + lz * lz) * m_b / 12.0 + at * (lx * lx / 4.0 + ly * ly / 3.0) +
              afl * (lx * lx / 6.0) + am * (c_l * c_l / 6.0) + am * qm * qm +
              (2.0 * lx * lx / 3.0) * afl * sfl * sfl + (lx * ly / 2.0) * at * ct;
    H(0, 1) = (lx / 2.0) * at * sy - am * qm * sy + (ly / 2.0) * at * sty + lx * afl * cy * sfl;
    H(0, 2) = (lx / 2.0) * at * cy - am * qm * cy + (ly / 2.0) * at * cty - lx * afl * sfl * sy;
    H(0, 4) = (ly / 12.0) * at * (4.0 * ly + 3.0 * lx * ct);
    H(1, 1) = mass;
    H(1, 3) = lx * afl * cfl * sy;
    H(1, 4) = (ly / 2.0) * at * sty;
    H(1, 5) = am * cy;
    H(2, 2) = mass;
    H(2, 3) = lx * afl * cfl * cy;
    H(2, 4) = (ly / 2.0) * at * cty;
    H(2, 5) = -am * sy;
    H(3, 3) = (2.0 * lx * lx / 3.0) * afl;
    H(4, 4) = (ly * ly / 3.0) * at;
    H(5, 5) = am;
    // The thesis prints both triangles; they are equal, so mirror the upper one.
    for (int r = 1; r < 6; ++r)
      for (int c = 0; c < r; ++c) H(r, c) = H(c, r);
  }

  /// Coriolis, centrifugal and gravity terms N(q, qd, alpha) of (4.4), closed form of
  /// appendix A. Independent of b_x, b_z, bd_x and bd_z.
  template <typename T>
  void biasForces(const T* q, const T* qd, const T* alpha, Eigen::Matrix<T, 6, 1>& N) const {
    using std::cos;
    using std::sin;
    const T &qy = q[0], &qfl = q[3], &qt = q[4], &qm = q[5];
    const T &vy = qd[0], &vfl = qd[3], &vt = qd[4], &vm = qd[5];
    const T &afl = alpha[0], &at = alpha[1], &am = alpha[2];
    const T sy = sin(qy), cy = cos(qy), sfl = sin(qfl), cfl = cos(qfl);
    const T st = sin(qt), ct = cos(qt), sty = sin(qt + qy), cty = cos(qt + qy);
    const C lx = b_lx, ly = b_ly, g = gravity;
    const T vy2 = vy * vy, vfl2 = vfl * vfl, vt2 = vt * vt;

    N(0) = 2.0 * am * qm * vm * vy +
           g * ((lx / 2.0) * at * cy - am * qm * cy + (ly / 2.0) * at * ct * cy -
                lx * afl * sfl * sy - (ly / 2.0) * at * st * sy) -
           (lx * ly / 4.0) * at * vt2 * st +
           (2.0 * lx * lx / 3.0) * afl * vfl * vy * sin(2.0 * qfl) -
           (lx * ly / 2.0) * at * vt * vy * st;
    N(1) = (ly / 2.0) * at * (vt2 + vy2 + 2.0 * vt * vy) * cty - 2.0 * am * vm * vy * sy +
           (lx / 2.0) * at * vy2 * cy - am * qm * vy2 * cy -
           lx * afl * (vfl2 + vy2) * sfl * sy + 2.0 * lx * afl * vfl * vy * cfl * cy;
    N(2) = g * (m_b + am + at + 2.0 * afl) - 2.0 * am * vm * vy * cy -
           (ly / 2.0) * at * (vt2 + vy2 + 2.0 * vt * vy) * sty - (lx / 2.0) * at * vy2 * sy +
           am * qm * vy2 * sy - lx * afl * (vfl2 + vy2) * cy * sfl -
           2.0 * lx * afl * vfl * vy * cfl * sy;
    N(3) = (lx / 3.0) * afl * cfl * (3.0 * g * cy - 2.0 * lx * vy2 * sfl);
    N(4) = (ly / 4.0) * at * (lx * st * vy2 + 2.0 * g * cty);
    N(5) = -am * (qm * vy2 + g * sy);
  }

  /// The inputs are the generalised forces of the three joints: B u with B = [0_3x3; I_3]
  /// (A.10).
  template <typename T>
  void inputForces(const T* /*q*/, const T* /*qd*/, const T* u, const T* /*alpha*/,
                   Eigen::Matrix<T, 6, 1>& tau) const {
    for (int i = 0; i < 3; ++i) {
      tau(i) = T(0.0);
      tau(3 + i) = u[i];
    }
  }

  /// xdot = [qd; H^-1 (B u - N)] (4.7), composed by coopt::manipulatorDynamics. The
  /// problem uses ManipulatorPlant, which differentiates H, N and B u separately; this
  /// first-order form lets AutoDiffPlant differentiate the composition as a check.
  template <typename T>
  void operator()(const T* x, const T* u, const T* p, T* xdot) const {
    coopt::manipulatorDynamics(*this, x, u, p, xdot);
  }
};

using BatDynamics = BatDynamicsT<>;

}  // namespace coopt::bat_perch
