// Each transcription's interval defect against trajectories it must hold exactly, its
// polynomial against the trajectory it stands for, its Jacobian against central
// differences, and the Lobatto tables against their textbook values.
#include "coopt/interval_defect.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "coopt/hermite_simpson.h"
#include "coopt/lobatto_defect.h"
#include "core/test_plants.h"

namespace coopt {
namespace {

// q(t) = sum c_k t^k moves the mass on a rail under u = m q'', x = [q, q'].
struct Polynomial {
  std::vector<double> c;
  double m;
  double q(double t, int d = 0) const {  // d-th derivative
    double s = 0.0;
    for (size_t k = d; k < c.size(); ++k) {
      double f = 1.0;
      for (int j = 0; j < d; ++j) f *= static_cast<double>(k - j);
      s += c[k] * f * std::pow(t, static_cast<double>(k - d));
    }
    return s;
  }
  Eigen::Vector2d x(double t) const { return {q(t), q(t, 1)}; }
  double u(double t) const { return m * q(t, 2); }
};

class IntervalDefectTest : public ::testing::TestWithParam<Transcription> {
 protected:
  // The interval [t0, t0 + h] sampled at the transcription's nodes; u_scale spoils the input.
  void sample(const IntervalDefect& d, const Polynomial& q, double t0, double h, double u_scale = 1.0) {
    const int s = d.numNodes();
    w.resize(3 * s);
    f.resize(s);
    for (int j = 0; j < s; ++j) {
      const double t = t0 + d.nodes()(j) * h;
      w.segment(3 * j, 2) = q.x(t);
      w(3 * j + 2) = q.u(t) * u_scale;
      f[j].resize(plant);
      plant.dynamicsJacobian(&w(3 * j), &w(3 * j + 2), &q.m, f[j].f.data(), f[j].jacobian);
    }
  }
  double defectNorm(IntervalDefect& d, double m, double h) {
    Eigen::VectorXd g(d.rows());
    EXPECT_TRUE(d.evaluate(w.data(), &m, h, f.data(), g, nullptr));
    return g.lpNorm<Eigen::Infinity>();
  }
  // The highest degree of q the transcription holds: its state polynomial's.
  static int exactDegree(Transcription t) {
    return t == Transcription::kTrapezoid ? 2 : t == Transcription::kHermiteSimpson ? 3 : theoreticalOrder(t) / 2 + 1;
  }
  AutoDiffPlant<testing::MassOnRail> plant;
  Eigen::VectorXd w;
  std::vector<NodeDynamics> f;
};

TEST_P(IntervalDefectTest, VanishesOnAPolynomialOfItsDegree) {
  const auto d = makeIntervalDefect(GetParam(), plant);
  Polynomial q{{0.3, -1.2, 2.5, -4.0, 1.1, -0.6}, 1.7};
  q.c.resize(exactDegree(GetParam()) + 1);
  sample(*d, q, 0.4, 0.25);
  EXPECT_LT(defectNorm(*d, q.m, 0.25), 1e-12);
  sample(*d, q, 0.4, 0.25, 1.1);
  EXPECT_GT(defectNorm(*d, q.m, 0.25), 1e-3);
  q.c.push_back(0.8);  // one degree more is beyond it
  sample(*d, q, 0.4, 0.25);
  EXPECT_GT(defectNorm(*d, q.m, 0.25), 1e-6);
}

TEST_P(IntervalDefectTest, InterpolatesThePolynomialItHolds) {
  const auto d = makeIntervalDefect(GetParam(), plant);
  Polynomial q{{1.0, 0.5, -0.7, 0.9, -0.4, 0.3}, 2.0};
  q.c.resize(exactDegree(GetParam()) + 1);
  const double t0 = 0.2, h = 0.6;
  sample(*d, q, t0, h);
  Eigen::VectorXd x(2), xdot(2), u(1);
  for (double tau : {0.0, 0.13, 0.5, 0.77, 1.0}) {
    d->interpolate(w.data(), h, f.data(), tau, x, xdot, u);
    const double t = t0 + tau * h;
    EXPECT_NEAR((x - q.x(t)).norm(), 0.0, 1e-13) << tau;
    EXPECT_NEAR(xdot(0), q.q(t, 1), 1e-12) << tau;
    EXPECT_NEAR(xdot(1), q.q(t, 2), 1e-12) << tau;
    EXPECT_NEAR(u(0), q.u(t), 1e-12) << tau;
  }
}

TEST_P(IntervalDefectTest, JacobianMatchesCentralDifferences) {
  const auto d = makeIntervalDefect(GetParam(), plant);
  const Polynomial q{{0.1, 0.7, -1.3, 0.5, 0.2, 0.9}, 1.3};
  const double h = 0.3;
  sample(*d, q, 0.0, h, 1.2);  // away from the solution, so every term counts
  Eigen::VectorXd g(d->rows()), gp(d->rows()), gm(d->rows());
  Eigen::MatrixXd J;
  ASSERT_TRUE(d->evaluate(w.data(), &q.m, h, f.data(), g, &J));
  ASSERT_EQ(J.cols(), d->jacobianCols());
  // Columns [w | m | h]; perturb each, re-evaluating the node dynamics as the NLP would.
  const double eps = 1e-6;
  for (int c = 0; c < d->jacobianCols(); ++c) {
    const auto evalAt = [&](double delta, Eigen::VectorXd& out) {
      Eigen::VectorXd w2 = w;
      double m = q.m, hh = h;
      if (c < w.size()) w2(c) += delta; else if (c == w.size()) m += delta; else hh += delta;
      std::vector<NodeDynamics> f2(f.size());
      for (int j = 0; j < d->numNodes(); ++j) {
        f2[j].resize(plant);
        plant.dynamics(&w2(3 * j), &w2(3 * j + 2), &m, f2[j].f.data());
      }
      d->evaluate(w2.data(), &m, hh, f2.data(), out, nullptr);
    };
    evalAt(eps, gp);
    evalAt(-eps, gm);
    const Eigen::VectorXd fd = (gp - gm) / (2 * eps);
    EXPECT_LT((J.col(c) - fd).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + fd.lpNorm<Eigen::Infinity>()))
        << toString(GetParam()) << " column " << c;
  }
}

INSTANTIATE_TEST_SUITE_P(All, IntervalDefectTest,
                         ::testing::Values(Transcription::kTrapezoid, Transcription::kHermiteSimpson,
                                           Transcription::kLobatto3, Transcription::kLobatto4,
                                           Transcription::kLobatto5),
                         [](const auto& info) {
                           std::string n = toString(info.param);
                           for (char& ch : n) if (ch == '-') ch = '_';
                           return n;
                         });

// Three Lobatto nodes are Hermite-Simpson in separated form: the Lobatto IIIA tableau
// with rows (0 0 0), (5/24 1/3 -1/24), (1/6 2/3 1/6) (Hairer & Wanner, table IV.5.7).
TEST(LobattoDefect, ThreeNodesAreTheLobattoIIIATableau) {
  AutoDiffPlant<testing::MassOnRail> plant;
  const LobattoDefect d(plant, 3);
  Eigen::Matrix3d A;
  A << 0, 0, 0, 5.0 / 24, 1.0 / 3, -1.0 / 24, 1.0 / 6, 2.0 / 3, 1.0 / 6;
  EXPECT_LT((d.integrationMatrix() - A).lpNorm<Eigen::Infinity>(), 1e-14);
}

// s Lobatto nodes integrate polynomials of degree 2s - 3 exactly, and no more.
TEST(LobattoDefect, QuadratureIsExactToDegreeTwoSMinusThree) {
  AutoDiffPlant<testing::MassOnRail> plant;
  for (int s = 2; s <= 5; ++s) {
    const LobattoDefect d(plant, s);
    const auto quad = [&](int k) {
      double sum = 0.0;
      for (int j = 0; j < s; ++j) sum += d.quadratureWeights()(j) * std::pow(d.nodes()(j), k);
      return sum;
    };
    for (int k = 0; k <= 2 * s - 3; ++k) EXPECT_NEAR(quad(k), 1.0 / (k + 1), 1e-14) << s << " nodes, t^" << k;
    EXPECT_GT(std::abs(quad(2 * s - 2) - 1.0 / (2 * s - 1)), 1e-6) << s;
  }
  EXPECT_THROW(LobattoDefect(plant, 6), std::invalid_argument);
}

TEST(HermiteSimpsonDefect, MidpointIsTheCubicAtHalfStep) {
  AutoDiffPlant<testing::MassOnRail> plant;
  const Polynomial q{{1.0, 0.5, -0.7, 0.9}, 2.0};
  const double t0 = 0.2, h = 0.6, m = q.m;
  Eigen::VectorXd w(6);
  w << q.x(t0), q.u(t0), q.x(t0 + h), q.u(t0 + h);
  std::vector<NodeDynamics> f(2);
  for (int j = 0; j < 2; ++j) {
    f[j].resize(plant);
    plant.dynamics(&w(3 * j), &w(3 * j + 2), &m, f[j].f.data());
  }
  HermiteSimpsonDefect d(plant);
  d.midpoint(w.data(), h, f.data(), false);
  EXPECT_NEAR((d.midpointState() - q.x(t0 + h / 2)).norm(), 0.0, 1e-13);
  EXPECT_NEAR(d.midpointInput()(0), q.u(t0 + h / 2), 1e-13);
}

}  // namespace
}  // namespace coopt
