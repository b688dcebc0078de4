// coopt/lobatto_defect.h: collocation at s Legendre-Gauss-Lobatto nodes per interval, in
// integral (Lobatto IIIA) form, whose state error at the knots is O(h^(2s-2)):
//   (x_j - x_0) / h = sum_k A_jk f_k,   j = 1 .. s-1,   A_jk = int_0^tau_j l_k(tau) dtau,
// with l_k the Lagrange basis on the nodes. The state is the degree-s polynomial whose
// slope interpolates f at the nodes, the input the degree-(s-1) polynomial through the
// node inputs. s = 2 is the trapezoid (Drake's and OptimTraj's "trapezoidal"), s = 3 is
// Hermite-Simpson in separated form (midpoint state and input are variables; the
// compressed form of thesis eqs. 3.7-3.9 eliminates the state and holds the input at the
// knots' average), s = 4 and 5 are orders 6 and 8.
//
// Dividing by h keeps the defects in the units of x' like Hermite-Simpson's (3.9), so
// Ipopt sees the same scaling whichever transcription is chosen.
#pragma once

#include "coopt/interval_defect.h"

namespace coopt {

class LobattoDefect final : public IntervalDefect {
 public:
  /// s in 2..5 nodes per interval; throws std::invalid_argument otherwise.
  LobattoDefect(const Plant& plant, int s);

  bool evaluate(const double* w, const double* p, double h, const NodeDynamics* f,
                Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* jacobian) override;
  void interpolate(const double* w, double h, const NodeDynamics* f, double tau,
                   Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xdot,
                   Eigen::Ref<Eigen::VectorXd> u) const override;
  /// g is linear in each f_k: node k's f Hessian takes -sum_j A_jk lambda_j; the rest is
  /// the (x_j - x_0)/h term's curvature in h.
  bool addDefectHessian(const double* w, const double* p, double h, const NodeDynamics* f,
                        const double* lambda, Eigen::Ref<Eigen::MatrixXd> block,
                        Eigen::VectorXd* node_weights) override;

  /// A_jk of the integral form (row 0 is zero, the last row is the quadrature weights).
  const Eigen::MatrixXd& integrationMatrix() const { return A_; }

 private:
  Eigen::MatrixXd basis_;  // column k: monomial coefficients of l_k(tau)
  Eigen::MatrixXd A_;
};

}  // namespace coopt
