// coopt/manipulator_plant.h: a Plant for a mechanism written in manipulator form,
//
//   H(q, p) qdd + N(q, v, p) = tau(q, v, u, p),     x = [q; v],  xdot = [v; qdd],
//
// whose Jacobian and weighted Hessian come from differentiating H, N and tau separately,
// each over only the arguments it depends on, instead of the whole of xdot = f(x, u, p).
// That is exact, gives the same numbers as AutoDiffPlant on the composed dynamics
// (manipulatorDynamics below), and costs several times less for a robot:
//   - the top half of xdot is v, so it is never differentiated;
//   - the solve with H is done once, on values: qdd' = H^-1 (tau' - N' - H' qdd);
//   - H, N and tau are each seeded on their active arguments only (active_arguments.h):
//     for the bat, H on 7 of its 9, N on 11 of 15, tau on 3 of 18;
//   - the weighted Hessian sum_i w_i qdd_i'' uses the adjoint mu = H^-1 w (H symmetric):
//       sum_i w_i qdd_i'' = mu^T tau'' - mu^T N'' - mu^T (H'' qdd) - D^T A - A^T D,
//     with A = dqdd/dz and D = d(H mu)/dz (mu held fixed), so no second derivative ever
//     passes through the solve.
//
// The functor contract (the AutoDiffPlant names, with kDof in place of kStates = 2 kDof):
//   - static constexpr int kDof, kInputs, kParams (kParams may be 0);
//   - stateNames() (2 kDof: positions then velocities), inputNames(), paramNames();
//   - template <typename T> void massMatrix(const T* q, const T* p,
//                                           Eigen::Matrix<T, kDof, kDof>& H) const;
//     symmetric positive definite, both triangles filled;
//   - template <typename T> void biasForces(const T* q, const T* v, const T* p,
//                                           Eigen::Matrix<T, kDof, 1>& N) const;
//     Coriolis, centrifugal and gravity terms: every force the inputs do not apply;
//   - template <typename T> void inputForces(const T* q, const T* v, const T* u, const T* p,
//                                            Eigen::Matrix<T, kDof, 1>& tau) const;
//     the generalised forces of the inputs (B u for a constant input map B).
//
// Pitfalls:
//  1. Everything in AutoDiffPlant's pitfalls (plant.h) applies to the three functions.
//  2. The active arguments, and dynamicsPattern(), are traced at construction from the
//     three functions' code (active_arguments.h, dependency_tracer.h): a function that
//     branches on an argument is taken to depend on all of them (dense, never sampled).
//  3. H's values must be symmetric: only its lower triangle is factorised.
#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <ceres/jet.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "coopt/active_arguments.h"
#include "coopt/autodiff_plant.h"
#include "coopt/functor_plant.h"
#include "coopt/hessian_jet.h"
#include "coopt/spd_solve.h"

namespace coopt {

/// xdot = [v; H^-1 (tau - N)] for any scalar T: the dynamics a manipulator-form functor
/// stands for, written once. A functor can define its own first-order operator() with it,
/// and AutoDiffPlant then differentiates the same dynamics the other way.
template <typename Functor, typename T>
void manipulatorDynamics(const Functor& functor, const T* x, const T* u, const T* p, T* xdot) {
  constexpr int n = Functor::kDof;
  Eigen::Matrix<T, n, n> H;
  Eigen::Matrix<T, n, 1> N, tau;
  functor.massMatrix(x, p, H);
  functor.biasForces(x, x + n, p, N);
  functor.inputForces(x, x + n, u, p, tau);
  const Eigen::Matrix<T, n, 1> rhs = tau - N;
  const Eigen::Matrix<T, n, 1> qdd = solveSpd(H, rhs);
  for (int i = 0; i < n; ++i) {
    xdot[i] = x[n + i];
    xdot[n + i] = qdd(i);
  }
}

template <typename Functor>
class ManipulatorPlant final : public FunctorPlant<Functor, 2 * Functor::kDof> {
 public:
  static constexpr int kDof = Functor::kDof, kInputs = Functor::kInputs, kParams = Functor::kParams;
  static constexpr int kStates = 2 * kDof, kWidth = kStates + kInputs + kParams;
  // Each function's arguments packed in the order of its parameter list.
  static constexpr int kMassArgs = kDof + kParams, kBiasArgs = kStates + kParams;

  explicit ManipulatorPlant(Functor functor = Functor())
      : FunctorPlant<Functor, kStates>(std::move(functor)),
        mass_(detectActiveArguments<kMassArgs>(
            [this](const auto* a) { return mass(a); })),
        bias_(detectActiveArguments<kBiasArgs>(
            [this](const auto* a) { return bias(a); })),
        input_(detectActiveArguments<kWidth>(
            [this](const auto* a) { return input(a); })) {}

  /// The arguments each function was found to depend on, in its packed order.
  const ActiveArguments<kMassArgs>& massMatrixArguments() const { return mass_; }
  const ActiveArguments<kBiasArgs>& biasForceArguments() const { return bias_; }
  const ActiveArguments<kWidth>& inputForceArguments() const { return input_; }


  void dynamics(const double* x, const double* u, const double* p, double* xdot) const override {
    Values values;
    evaluateValues(x, u, p, values, false);
    for (int i = 0; i < kDof; ++i) {
      xdot[i] = x[kDof + i];
      xdot[kDof + i] = values.qdd(i);
    }
  }

  void dynamicsJacobian(const double* x, const double* u, const double* p, double* xdot,
                        Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    const Packed z(x, u, p);
    Values values;
    Mat R = Mat::Zero();  // d(tau - N - H qdd)/dz, qdd held fixed
    firstOrderPass(z, values, R);
    writeFirstOrder(x, values, values.inverse.lazyProduct(R), xdot, jacobian);
  }

  /// The structure of manipulatorDynamics, traced (dependency_tracer.h): the same H, N
  /// and tau code, the solve with H through solveSpd's tracer overload.
  DerivativePattern dynamicsPattern() const override {
    return tracePattern<kWidth>(kStates, [this](const auto* w, auto* xdot) {
      manipulatorDynamics(functor_, w, w + kStates, w + kStates + kInputs, xdot);
    });
  }

  // The report differentiates the composed first-order form once, so plain forward mode
  // over [x | u | p | c] is enough there.
  std::shared_ptr<const Plant> withConstantValues(const Eigen::VectorXd& values) const override {
    return plantWithConstantValues<ManipulatorPlant>(functor_, values);
  }
  // The report differentiates the composed first-order form once: plain forward mode.
  std::shared_ptr<const Plant> withConstantsAsParameters() const override { return plantWithConstantsAsParameters(functor_); }

  void dynamicsHessian(const double* x, const double* u, const double* p, const double* weights,
                       Eigen::Ref<Eigen::MatrixXd> hessian) const override {
    Values values;
    Mat A;
    if (!hessianPass(x, u, p, weights, values, A, hessian)) hessian.setZero();
  }

  void dynamicsJacobianAndHessian(const double* x, const double* u, const double* p, const double* weights,
                                  double* xdot, Eigen::Ref<Eigen::MatrixXd> jacobian,
                                  Eigen::Ref<Eigen::MatrixXd> hessian) const override {
    Values values;
    Mat A;
    if (!hessianPass(x, u, p, weights, values, A, hessian)) {  // no curvature asked for
      hessian.setZero();
      dynamicsJacobian(x, u, p, xdot, jacobian);
      return;
    }
    writeFirstOrder(x, values, A, xdot, jacobian);
  }

 private:
  using Vector = Eigen::Matrix<double, kDof, 1>;
  using Matrix = Eigen::Matrix<double, kDof, kDof>;
  using Mat = Eigen::Matrix<double, kDof, kWidth>;
  using Square = Eigen::Matrix<double, kWidth, kWidth>;

  // A small H is cheapest inverted once, from its Cholesky factor L by substitution:
  // Eigen's LLT solves a matrix right-hand side with its blocked (large-matrix) kernels.
  struct Values {
    Matrix H, inverse;
    Vector N, tau, qdd;
    // qdd, and H^-1 when the derivatives need it.
    void finish(bool with_inverse = true) {
      const Eigen::LLT<Matrix> llt(H);
      if (llt.info() != Eigen::Success) {  // not positive definite: no dynamics, say so
        inverse.setConstant(std::numeric_limits<double>::quiet_NaN());
        qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
        return;
      }
      if (!with_inverse) {
        qdd = llt.solve(tau - N);
        return;
      }
      const Matrix& L = llt.matrixLLT();  // lower triangle: L
      Matrix Linv = Matrix::Zero();
      for (int j = 0; j < kDof; ++j) {
        Linv(j, j) = 1.0 / L(j, j);
        for (int i = j + 1; i < kDof; ++i) {
          double sum = 0.0;
          for (int k = j; k < i; ++k) sum += L(i, k) * Linv(k, j);
          Linv(i, j) = -sum / L(i, i);
        }
      }
      inverse.noalias() = Linv.transpose().lazyProduct(Linv);
      qdd.noalias() = inverse * (tau - N);
    }
  };

  // xdot = [v; qdd] and its Jacobian [[0 I 0 ...]; A], A = dqdd/dz.
  static void writeFirstOrder(const double* x, const Values& values, const Mat& A, double* xdot,
                              Eigen::Ref<Eigen::MatrixXd> jacobian) {
    for (int i = 0; i < kDof; ++i) {
      xdot[i] = x[kDof + i];
      xdot[kDof + i] = values.qdd(i);
    }
    jacobian.setZero();
    for (int i = 0; i < kDof; ++i) jacobian(i, kDof + i) = 1.0;
    jacobian.bottomRows(kDof) = A;
  }

  // The weighted Hessian, with the values and A = dqdd/dz it passes through; false (and
  // nothing computed) when every weight of qdd is 0: the top half of xdot is linear in z.
  bool hessianPass(const double* x, const double* u, const double* p, const double* weights, Values& values,
                   Mat& A, Eigen::Ref<Eigen::MatrixXd> hessian) const {
    const Vector w = Eigen::Map<const Vector>(weights + kDof);
    if ((w.array() == 0.0).all()) return false;
    const Packed z(x, u, p);
    evaluateValues(x, u, p, values, true);  // qdd and mu are needed to contract each pass
    const Vector mu = values.inverse * w;
    Mat R = Mat::Zero(), D = Mat::Zero();
    Square G = Square::Zero();
    secondOrderPass(z, mu, values.qdd, R, D, G);
    A = values.inverse.lazyProduct(R);
    // D^T A + A^T D: D is non-zero only in the mass matrix's active columns.
    for (int k = 0; k < mass_.count; ++k) {
      const int i = massColumn(mass_.index[k]);
      const Eigen::Matrix<double, 1, kWidth> DtA = D.col(i).transpose() * A;
      G.row(i) -= DtA;
      G.col(i) -= DtA.transpose();
    }
    hessian = G;
    return true;
  }

  void evaluateValues(const double* x, const double* u, const double* p, Values& values,
                      bool with_inverse) const {
    functor_.massMatrix(x, p, values.H);
    functor_.biasForces(x, x + kDof, p, values.N);
    functor_.inputForces(x, x + kDof, u, p, values.tau);
    values.finish(with_inverse);
  }

  // The plant's arguments [x | u | p] in each function's packed order.
  struct Packed {
    std::array<double, kMassArgs> mass;
    std::array<double, kBiasArgs> bias;
    std::array<double, kWidth> input;
    Packed(const double* x, const double* u, const double* p) {
      for (int i = 0; i < kDof; ++i) mass[i] = x[i];
      for (int i = 0; i < kStates; ++i) bias[i] = input[i] = x[i];
      for (int i = 0; i < kInputs; ++i) input[kStates + i] = u[i];
      for (int i = 0; i < kParams; ++i)
        mass[kDof + i] = bias[kStates + i] = input[kStates + kInputs + i] = p[i];
    }
  };

  // Column of the plant Jacobian that packed argument i of each function is.
  static constexpr int massColumn(int i) { return i < kDof ? i : kStates + kInputs + (i - kDof); }
  static constexpr int biasColumn(int i) { return i < kStates ? i : kStates + kInputs + (i - kStates); }
  static constexpr int inputColumn(int i) { return i; }

  // The three functions on packed arguments, returning their Eigen result.
  template <typename T>
  Eigen::Matrix<T, kDof, kDof> mass(const T* a) const {
    Eigen::Matrix<T, kDof, kDof> H;
    functor_.massMatrix(a, a + kDof, H);
    return H;
  }
  template <typename T>
  Eigen::Matrix<T, kDof, 1> bias(const T* a) const {
    Eigen::Matrix<T, kDof, 1> N;
    functor_.biasForces(a, a + kDof, a + kStates, N);
    return N;
  }
  template <typename T>
  Eigen::Matrix<T, kDof, 1> input(const T* a) const {
    Eigen::Matrix<T, kDof, 1> tau;
    functor_.inputForces(a, a + kDof, a + kStates, a + kStates + kInputs, tau);
    return tau;
  }

  // The arguments as constants, with direction k seeded on the k-th active one.
  template <typename Scalar, std::size_t kArgs>
  static std::array<Scalar, kArgs> seeded(const std::array<double, kArgs>& values,
                                          const ActiveArguments<int(kArgs)>& active) {
    std::array<Scalar, kArgs> s;  // zero derivatives; set in place, as a copy costs (N + 1)^2
    for (std::size_t i = 0; i < kArgs; ++i) s[i].a = values[i];
    for (int k = 0; k < active.count; ++k) s[active.index[k]].v(k) = 1.0;
    return s;
  }

  template <int W>
  using JetOf = ceres::Jet<double, W>;

  // Evaluates fn with Scalar = ScalarOf<W>, W the padded width of its active arguments,
  // each seeded in turn, and hands its result (an Eigen matrix, read by linear index:
  // column-major) to use().
  template <template <int> class ScalarOf, int kArgs, typename Fn, typename Use>
  static void pass(const std::array<double, kArgs>& z, const ActiveArguments<kArgs>& active,
                   const Fn& fn, const Use& use) {
    withPaddedWidth<kArgs>(active.count, [&](auto width) {
      using Scalar = ScalarOf<decltype(width)::value>;
      const std::array<Scalar, kArgs> args = seeded<Scalar>(z, active);
      use(fn(args.data()));
    });
  }

  // The values (H, N, tau, then qdd), and R = d(tau - N - H qdd)/dz with qdd held fixed.
  // The mass matrix comes last: its derivatives are contracted with qdd as they come.
  void firstOrderPass(const Packed& z, Values& values, Mat& R) const {
    pass<JetOf, kBiasArgs>(z.bias, bias_, [this](const auto* a) { return bias(a); },
                                 [&](const auto& out) {
      for (int r = 0; r < kDof; ++r) {
        values.N(r) = out(r).a;
        for (int k = 0; k < bias_.count; ++k) R(r, biasColumn(bias_.index[k])) -= out(r).v(k);
      }
    });
    pass<JetOf, kWidth>(z.input, input_, [this](const auto* a) { return input(a); },
                              [&](const auto& out) {
      for (int r = 0; r < kDof; ++r) {
        values.tau(r) = out(r).a;
        for (int k = 0; k < input_.count; ++k) R(r, input_.index[k]) += out(r).v(k);
      }
    });
    pass<JetOf, kMassArgs>(z.mass, mass_, [this](const auto* a) { return mass(a); },
                                        [&](const auto& out) {
      for (int i = 0; i < kDof * kDof; ++i) values.H(i) = out(i).a;
      values.finish();
      for (int r = 0; r < kDof; ++r) {
        auto dHqdd = zeroLike(out(r, 0).v);
        for (int c = 0; c < kDof; ++c) dHqdd += values.qdd(c) * out(r, c).v;
        for (int k = 0; k < mass_.count; ++k) R(r, massColumn(mass_.index[k])) -= dHqdd(k);
      }
    });
  }

  // G += the second-derivative terms of the adjoint formula (see the top of this file),
  // R = d(tau - N - H qdd)/dz and D = d(H mu)/dz, qdd and mu held fixed.
  void secondOrderPass(const Packed& z, const Vector& mu, const Vector& qdd, Mat& R, Mat& D,
                       Square& G) const {
    pass<HessianJet, kBiasArgs>(z.bias, bias_, [this](const auto* a) { return bias(a); },
                                      [&](const auto& out) {
      auto S = zeroLike(out(0).h);  // its lower triangle, as HessianJet keeps
      for (int r = 0; r < kDof; ++r) {
        S.template triangularView<Eigen::Lower>() -= mu(r) * out(r).h;
        for (int k = 0; k < bias_.count; ++k) R(r, biasColumn(bias_.index[k])) -= out(r).v(k);
      }
      scatter(S, bias_, &biasColumn, G);
    });
    pass<HessianJet, kWidth>(z.input, input_, [this](const auto* a) { return input(a); },
                                   [&](const auto& out) {
      auto S = zeroLike(out(0).h);
      for (int r = 0; r < kDof; ++r) {
        S.template triangularView<Eigen::Lower>() += mu(r) * out(r).h;
        for (int k = 0; k < input_.count; ++k) R(r, input_.index[k]) += out(r).v(k);
      }
      scatter(S, input_, &inputColumn, G);
    });
    pass<HessianJet, kMassArgs>(z.mass, mass_, [this](const auto* a) { return mass(a); },
                                             [&](const auto& out) {
      auto S = zeroLike(out(0).h);
      for (int c = 0; c < kDof; ++c)
        for (int r = 0; r < kDof; ++r) {
          const auto& h = out(r, c);
          S.template triangularView<Eigen::Lower>() -= (mu(r) * qdd(c)) * h.h;
          for (int k = 0; k < mass_.count; ++k) {
            const int col = massColumn(mass_.index[k]);
            R(r, col) -= h.v(k) * qdd(c);
            D(r, col) += h.v(k) * mu(c);
          }
        }
      scatter(S, mass_, &massColumn, G);
    });
  }

  template <typename M>
  static M zeroLike(const M&) { return M::Zero(); }

  // G(column(i), column(j)) += S(k, l) for the k-th and l-th active arguments i and j;
  // S is a lower triangle.
  template <typename S, int kArgs>
  static void scatter(const S& s, const ActiveArguments<kArgs>& active, int (*column)(int), Square& G) {
    for (int k = 0; k < active.count; ++k)
      for (int l = 0; l < active.count; ++l)
        G(column(active.index[k]), column(active.index[l])) += s(std::max(k, l), std::min(k, l));
  }

  using FunctorPlant<Functor, kStates>::functor_;
  ActiveArguments<kMassArgs> mass_;
  ActiveArguments<kBiasArgs> bias_;
  ActiveArguments<kWidth> input_;
};

}  // namespace coopt
