// coopt/spd_solve.h: x = H^-1 r for a small symmetric positive definite H, differentiated
// implicitly. Use it in a plant where its dynamics solve with a mass matrix:
//
//   const Eigen::Matrix<T, 6, 1> qdd = coopt::solveSpd(H, rhs);   // not H.llt().solve(rhs)
//
// With T = double it is Eigen's LLT. With T = ceres::Jet or coopt::HessianJet the
// factorisation runs once, on the values, and the derivatives come from differentiating
// H x = r instead of the factorisation's own arithmetic:
//   H x' = r' - H' x,                                   (first order)
//   H x'' = r'' - H'' x - H' x'^T - x' H'^T,              (second order, per pair of inputs)
// which gives the same numbers as differentiating the LLT step by step, for a fraction of
// the work: the derivative parts meet only double matrices and one factorisation.
//
// Pitfalls:
//  1. H must be symmetric positive definite at the value; an indefinite H gives a
//     non-finite or wrong x, as Eigen's LLT does (its info() is not checked here).
//  2. With T = coopt::DependencyTracer (dependency_tracer.h) it gives the structure of
//     the same formulas: H^-1 is dense in general, so every x_i depends on every entry of
//     H and r; x is linear in r, so its second derivatives pair H's inputs with H's and
//     r's, and add H'' and r'' (never r' with r').
//  3. Only the lower triangle of H's values is factorised, but its derivatives are read
//     in full: H must be symmetric in its derivatives too (mirror the triangles).
#pragma once

#include <array>

#include <ceres/jet.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "coopt/dependency_tracer.h"
#include "coopt/hessian_jet.h"

namespace coopt {

template <int n>
Eigen::Matrix<double, n, 1> solveSpd(const Eigen::Matrix<double, n, n>& H, const Eigen::Matrix<double, n, 1>& r) {
  return H.llt().solve(r);
}

namespace internal {

// What both overloads share: the factorisation of H's values, x's value, and
// D = r' - H' x, a column per input direction (Scalar: ceres::Jet or HessianJet, both
// with a value .a and a gradient .v).
template <typename Scalar, int n, int N>
struct SpdFirstOrder {
  Eigen::LLT<Eigen::Matrix<double, n, n>> llt;
  Eigen::Matrix<double, n, 1> x0;
  Eigen::Matrix<double, n, N> D;

  SpdFirstOrder(const Eigen::Matrix<Scalar, n, n>& H, const Eigen::Matrix<Scalar, n, 1>& r) {
    Eigen::Matrix<double, n, n> H0;
    Eigen::Matrix<double, n, 1> r0;
    for (int i = 0; i < n; ++i) {
      r0(i) = r(i).a;
      for (int j = 0; j < n; ++j) H0(i, j) = H(i, j).a;
    }
    llt.compute(H0);
    x0 = llt.solve(r0);
    for (int i = 0; i < n; ++i) {
      D.row(i) = r(i).v.transpose();
      for (int j = 0; j < n; ++j) D.row(i) -= x0(j) * H(i, j).v.transpose();
    }
  }
};

}  // namespace internal

template <int n, int N>
Eigen::Matrix<ceres::Jet<double, N>, n, 1> solveSpd(const Eigen::Matrix<ceres::Jet<double, N>, n, n>& H,
                                                  const Eigen::Matrix<ceres::Jet<double, N>, n, 1>& r) {
  const internal::SpdFirstOrder<ceres::Jet<double, N>, n, N> first(H, r);
  const Eigen::Matrix<double, n, N> dx = first.llt.solve(first.D);
  Eigen::Matrix<ceres::Jet<double, N>, n, 1> x;
  for (int i = 0; i < n; ++i) {
    x(i).a = first.x0(i);
    x(i).v = dx.row(i).transpose();
  }
  return x;
}

template <int n, int N>
Eigen::Matrix<HessianJet<N>, n, 1> solveSpd(const Eigen::Matrix<HessianJet<N>, n, n>& H,
                                           const Eigen::Matrix<HessianJet<N>, n, 1>& r) {
  const internal::SpdFirstOrder<HessianJet<N>, n, N> first(H, r);
  const Eigen::Matrix<double, n, n> Hinv = first.llt.solve(Eigen::Matrix<double, n, n>::Identity());
  const Eigen::Matrix<double, n, N> dx = Hinv * first.D;
  // S_i = r_i'' - sum_j (x_j H_ij'' + H_ij' x_j'^T + x_j' H_ij'^T); then x'' = H^-1 S.
  std::array<Eigen::Matrix<double, N, N>, n> S;
  // Lower triangles throughout, as HessianJet keeps.
  for (int i = 0; i < n; ++i) {
    auto Si = S[i].template triangularView<Eigen::Lower>();
    Si = r(i).h;
    for (int j = 0; j < n; ++j) {
      Si -= first.x0(j) * H(i, j).h;
      const Eigen::Matrix<double, N, N> outer = H(i, j).v * dx.row(j);
      Si -= outer;
      Si -= outer.transpose();
    }
  }
  Eigen::Matrix<HessianJet<N>, n, 1> x;
  for (int i = 0; i < n; ++i) {
    x(i).a = first.x0(i);
    x(i).v = dx.row(i).transpose();
    auto xi = x(i).h.template triangularView<Eigen::Lower>();
    xi = Hinv(i, 0) * S[0];
    for (int m = 1; m < n; ++m) xi += Hinv(i, m) * S[m];
  }
  return x;
}

template <int n, int N>
Eigen::Matrix<DependencyTracer<N>, n, 1> solveSpd(const Eigen::Matrix<DependencyTracer<N>, n, n>& H,
                                                 const Eigen::Matrix<DependencyTracer<N>, n, 1>& r) {
  // x'' = H^-1 (r'' - H'' x - H' x'^T - x' H'^T): pitfall 2.
  DependencyTracer<N> h, all;
  for (int i = 0; i < n * n; ++i) h += H(i);  // a sum: the union of H's sets, no pairs added
  all = h;
  for (int i = 0; i < n; ++i) all += r(i);
  const DependencyTracer<N> x = all + h * all;  // the pairs of H' with x' (h * all), first of all
  Eigen::Matrix<DependencyTracer<N>, n, 1> out;
  for (int i = 0; i < n; ++i) out(i) = x;
  return out;
}

}  // namespace coopt
