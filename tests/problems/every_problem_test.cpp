// One suite for every problem coopt knows (compare Crocoddyl's all-models tests): the
// built-in ones and the example out-of-tree plugin. A problem added under problems/ is
// checked here without writing a test of its own.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "coopt/augmented_problem.h"
#include "coopt/derivative_check.h"
#include "coopt/phase_collocation.h"
#include "coopt/problem_registry.h"
#include "problems/every_problem.h"
#include "core/nlp_checks.h"
#include "study/solve_with.h"

namespace coopt {
namespace {

using testing::everyProblem;

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

std::vector<std::string> problemNames() {
  std::vector<std::string> names;
  for (const ProblemEntry& e : everyProblem().entries()) names.push_back(e.name);
  return names;
}

class EveryProblem : public ::testing::TestWithParam<std::string> {
 protected:
  TrajectoryProblem problem() const { return everyProblem().find(GetParam())->make(); }
};

// A random value in [lo, hi], infinite ends replaced by +-1.
double within(double lo, double hi, std::mt19937& rng) {
  const double a = std::max(lo, -1.0), b = std::min(hi, 1.0);
  return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

TEST_P(EveryProblem, IsValidAndItsGuessIsFinite) {
  const TrajectoryProblem p = problem();
  EXPECT_EQ(p.name, GetParam());
  ASSERT_NO_THROW(validate(p));
  const Trajectory g = p.initial_guess(p.defaults.knots);
  ASSERT_EQ(g.numKnots(), p.defaults.knots);
  Eigen::VectorXd xdot(p.plant->numStates());
  for (int k = 0; k < g.numKnots(); ++k) {
    const Eigen::VectorXd x = g.x.row(k).transpose(), u = g.u.row(k).transpose();
    p.plant->dynamics(x.data(), u.data(), g.p.data(), xdot.data());
    EXPECT_TRUE(xdot.allFinite()) << "knot " << k;
  }
}

// The plant's Jet Jacobian against central differences in x, u and p, at random points
// within the bounds; steps are 1e-6 of each argument's bound width.
TEST_P(EveryProblem, PlantJacobianMatchesFiniteDifferences) {
  const TrajectoryProblem p = problem();
  const Plant& plant = *p.plant;
  const int nx = plant.numStates(), nu = plant.numInputs(), np = plant.numParams();
  Eigen::VectorXd lo(nx + nu + np), hi(nx + nu + np);
  lo << p.state_bounds.lower, p.input_bounds.lower, p.param_bounds.lower;
  hi << p.state_bounds.upper, p.input_bounds.upper, p.param_bounds.upper;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd w(nx + nu + np);
    for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = within(lo(i), hi(i), rng);
    Eigen::VectorXd f(nx), fp(nx), fm(nx);
    Eigen::MatrixXd J(nx, nx + nu + np);
    plant.dynamicsJacobian(w.data(), w.data() + nx, w.data() + nx + nu, f.data(), J);
    for (Eigen::Index i = 0; i < w.size(); ++i) {
      const double step = 1e-6 * std::max(std::min(hi(i) - lo(i), 2.0), 1e-9);
      Eigen::VectorXd a = w, b = w;
      a(i) += step;
      b(i) -= step;
      plant.dynamics(a.data(), a.data() + nx, a.data() + nx + nu, fp.data());
      plant.dynamics(b.data(), b.data() + nx, b.data() + nx + nu, fm.data());
      const Eigen::VectorXd fd = (fp - fm) / (2 * step);
      for (int r = 0; r < nx; ++r)
        EXPECT_NEAR(J(r, i), fd(r), 1e-6 * (1 + std::abs(J(r, i)) + f.cwiseAbs().maxCoeff() * 1e-3))
            << "d f_" << r << " / d w_" << i << ", trial " << trial;
    }
  }
}

// The columns of an exact Hessian against central differences of an exact gradient:
// H(., i) ~ (g(w + s e_i) - g(w - s e_i)) / 2s, steps and tolerance as for the Jacobian
// above (g in place of f), plus the rounding floor of the difference, which matters where
// a step is small against a large gradient (the bat's masses: steps of 3e-8 kg against
// gradients of 1e4). H must also be symmetric.
template <typename Gradient>
void expectHessianMatchesGradientDifferences(const Eigen::MatrixXd& H, const Eigen::VectorXd& w,
                                             const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                             const Gradient& gradient, const std::string& what) {
  ASSERT_EQ(H.rows(), w.size());
  ASSERT_EQ(H.cols(), w.size());
  EXPECT_LE((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-12 * (1 + H.cwiseAbs().maxCoeff()))
      << what << ": not symmetric";
  const double g_max = gradient(w).cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    const double step = 1e-6 * std::max(std::min(hi(i) - lo(i), 2.0), 1e-9);
    Eigen::VectorXd a = w, b = w;
    a(i) += step;
    b(i) -= step;
    const Eigen::VectorXd ga = gradient(a), gb = gradient(b);
    const Eigen::VectorXd fd = (ga - gb) / (2 * step);
    for (Eigen::Index r = 0; r < w.size(); ++r) {
      // The difference's own floor: a few ulps of g_r, divided by the step.
      const double rounding = 10 * kEpsilon * std::max(std::abs(ga(r)), std::abs(gb(r))) / step;
      EXPECT_NEAR(H(r, i), fd(r), 1e-6 * (1 + std::abs(H(r, i)) + g_max * 1e-3) + rounding)
          << what << ": d^2 / d w_" << r << " d w_" << i;
    }
  }
}

// The plant's weighted Hessian sum_r c_r d^2 f_r / dw^2 against differences of the weighted
// Jacobian rows sum_r c_r d f_r / dw, and the costs' Hessians against differences of their
// gradients, at random points within the bounds with random weights c (sometimes one 0).
void expectSecondDerivativesMatch(const TrajectoryProblem& p, const std::string& what) {
  const Plant& plant = *p.plant;
  const int nx = plant.numStates(), nu = plant.numInputs(), np = plant.numParams(), n = nx + nu + np;
  Eigen::VectorXd lo(n), hi(n);
  lo << p.state_bounds.lower, p.input_bounds.lower, p.param_bounds.lower;
  hi << p.state_bounds.upper, p.input_bounds.upper, p.param_bounds.upper;
  std::mt19937 rng(13);
  for (int trial = 0; trial < 6; ++trial) {
    Eigen::VectorXd w(n), c(nx);
    for (Eigen::Index i = 0; i < n; ++i) w(i) = within(lo(i), hi(i), rng);
    for (Eigen::Index r = 0; r < nx; ++r) c(r) = within(-1.0, 1.0, rng);
    if (trial % 2 == 1) c(0) = 0.0;
    const auto weightedJacobian = [&](const Eigen::VectorXd& z) {
      Eigen::VectorXd f(nx);
      Eigen::MatrixXd J(nx, n);
      plant.dynamicsJacobian(z.data(), z.data() + nx, z.data() + nx + nu, f.data(), J);
      return Eigen::VectorXd(J.transpose() * c);
    };
    Eigen::MatrixXd H(n, n);
    plant.dynamicsHessian(w.data(), w.data() + nx, w.data() + nx + nu, c.data(), H);
    const std::string at = what + ", trial " + std::to_string(trial);
    expectHessianMatchesGradientDifferences(H, w, lo, hi, weightedJacobian, at + ", plant");
    // Both at once (Plant::dynamicsJacobianAndHessian): the same Hessian, and the values
    // and Jacobian of the separate calls to rounding.
    {
      Eigen::VectorXd f(nx), f_both(nx);
      Eigen::MatrixXd J(nx, n), J_both = Eigen::MatrixXd::Constant(nx, n, 7.0), H_both = Eigen::MatrixXd::Constant(n, n, 7.0);
      plant.dynamicsJacobian(w.data(), w.data() + nx, w.data() + nx + nu, f.data(), J);
      plant.dynamicsJacobianAndHessian(w.data(), w.data() + nx, w.data() + nx + nu, c.data(), f_both.data(), J_both, H_both);
      EXPECT_TRUE(H_both == H) << at << ": the Hessian of dynamicsJacobianAndHessian";
      const double scale = 1.0 + J.cwiseAbs().maxCoeff() + f.cwiseAbs().maxCoeff();
      EXPECT_LE((J_both - J).cwiseAbs().maxCoeff(), 1e-13 * scale) << at << ": its Jacobian";
      EXPECT_LE((f_both - f).cwiseAbs().maxCoeff(), 1e-13 * scale) << at << ": its values";
    }
    if (p.running_cost) {  // l(x, u) over [x | u]
      const Eigen::VectorXd xu = w.head(nx + nu);
      const auto gradient = [&](const Eigen::VectorXd& z) {
        Eigen::VectorXd g(nx + nu);
        p.running_cost->gradient(z.data(), z.data() + nx, g);
        return g;
      };
      Eigen::MatrixXd Hl(nx + nu, nx + nu);
      p.running_cost->hessian(xu.data(), xu.data() + nx, Hl);
      expectHessianMatchesGradientDifferences(Hl, xu, lo.head(nx + nu), hi.head(nx + nu), gradient,
                                              at + ", running cost");
    }
    if (p.final_cost) {
      const Eigen::VectorXd x = w.head(nx);
      const auto gradient = [&](const Eigen::VectorXd& z) {
        Eigen::VectorXd g(nx);
        p.final_cost->gradient(z.data(), g);
        return g;
      };
      Eigen::MatrixXd Hf(nx, nx);
      p.final_cost->hessian(x.data(), Hf);
      expectHessianMatchesGradientDifferences(Hf, x, lo.head(nx), hi.head(nx), gradient,
                                              at + ", final cost");
    }
  }
}

// The patterns the collocation's sparsity is built from (Plant::dynamicsPattern and the
// costs' pattern(), traced from their code) against the non-zeros of the exact derivatives
// at random points within the bounds with random weights: a check of the tracer, not a
// source of the patterns.
void expectPatternsCoverTheNonZeros(const TrajectoryProblem& p, const std::string& what) {
  const Plant& plant = *p.plant;
  const int nx = plant.numStates(), nu = plant.numInputs(), np = plant.numParams(), n = nx + nu + np;
  const DerivativePattern pattern = plant.dynamicsPattern();
  ASSERT_EQ(pattern.jacobian.rows(), nx);
  ASSERT_EQ(pattern.jacobian.cols(), n);
  ASSERT_EQ(pattern.hessian.rows(), n);
  ASSERT_EQ(pattern.hessian.cols(), n);
  EXPECT_TRUE((pattern.hessian == pattern.hessian.transpose()).all()) << what;
  Eigen::VectorXd lo(n), hi(n);
  lo << p.state_bounds.lower, p.input_bounds.lower, p.param_bounds.lower;
  hi << p.state_bounds.upper, p.input_bounds.upper, p.param_bounds.upper;
  std::mt19937 rng(19);
  const auto expectCovered = [&](const Eigen::MatrixXd& values, const DerivativePattern::Mask& mask, const std::string& of) {
    for (Eigen::Index r = 0; r < values.rows(); ++r)
      for (Eigen::Index c = 0; c < values.cols(); ++c)
        if (values(r, c) != 0.0) {
          EXPECT_TRUE(mask(r, c)) << what << ", " << of << " (" << r << ", " << c << ") = " << values(r, c);
        }
  };
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::VectorXd w(n), c(nx);
    for (Eigen::Index i = 0; i < n; ++i) w(i) = within(lo(i), hi(i), rng);
    for (Eigen::Index r = 0; r < nx; ++r) c(r) = within(-1.0, 1.0, rng);
    Eigen::VectorXd f(nx);
    Eigen::MatrixXd J(nx, n), H(n, n);
    plant.dynamicsJacobian(w.data(), w.data() + nx, w.data() + nx + nu, f.data(), J);
    plant.dynamicsHessian(w.data(), w.data() + nx, w.data() + nx + nu, c.data(), H);
    expectCovered(J, pattern.jacobian, "plant Jacobian");
    expectCovered(H, pattern.hessian, "plant Hessian");
    if (p.running_cost) {
      const DerivativePattern l = p.running_cost->pattern();
      Eigen::VectorXd g(nx + nu);
      Eigen::MatrixXd Hl(nx + nu, nx + nu);
      p.running_cost->gradient(w.data(), w.data() + nx, g);
      p.running_cost->hessian(w.data(), w.data() + nx, Hl);
      expectCovered(g.transpose(), l.jacobian, "running cost gradient");
      expectCovered(Hl, l.hessian, "running cost Hessian");
    }
    if (p.final_cost) {
      const DerivativePattern jf = p.final_cost->pattern();
      Eigen::VectorXd g(nx);
      Eigen::MatrixXd Hf(nx, nx);
      p.final_cost->gradient(w.data(), g);
      p.final_cost->hessian(w.data(), Hf);
      expectCovered(g.transpose(), jf.jacobian, "final cost gradient");
      expectCovered(Hf, jf.hessian, "final cost Hessian");
    }
  }
}

// Each named term of the problem language (coopt/problem_terms.h): its Jet Jacobian against
// central differences of its values, its weighted Hessian against differences of its
// weighted Jacobian, and its traced pattern covering both, at random arguments within the
// boxes (a path term's t and a boundary term's t_f within the duration bounds, capped at 2).
TEST_P(EveryProblem, TermDerivativesMatchFiniteDifferences) {
  const TrajectoryProblem p = problem();
  const int nx = p.plant->numStates(), nu = p.plant->numInputs(), np = p.plant->numParams();
  std::vector<std::pair<std::string, const TermFunction*>> terms;
  for (const auto& c : p.path_constraints) terms.emplace_back("path constraint " + c.name, c.function.get());
  for (const auto& c : p.boundary_constraints) terms.emplace_back("boundary constraint " + c.name, c.function.get());
  for (const auto& c : p.design_constraints) terms.emplace_back("design constraint " + c.name, c.function.get());
  for (const auto& m : p.mayer_terms) terms.emplace_back("cost term " + m.name, m.function.get());
  std::mt19937 rng(23);
  for (const auto& [what, f] : terms) {
    // The box of each argument, in the term's layout.
    const int na = f->numArguments(), m = f->numOutputs();
    Eigen::VectorXd lo(na), hi(na);
    int k = 0;
    const auto states = [&] {
      for (int i = 0; i < f->numStates(); ++i, ++k) lo(k) = p.state_bounds.lower(i), hi(k) = p.state_bounds.upper(i);
    };
    const auto params = [&] {
      for (int j = 0; j < f->numParams(); ++j, ++k) lo(k) = p.param_bounds.lower(j), hi(k) = p.param_bounds.upper(j);
    };
    const auto time = [&] { lo(k) = std::min(p.min_duration, 2.0), hi(k) = std::min(p.max_duration, 2.0), ++k; };
    if (f->arguments() == TermArguments::kPath) {
      states();
      for (int i = 0; i < f->numInputs(); ++i, ++k) lo(k) = p.input_bounds.lower(i), hi(k) = p.input_bounds.upper(i);
      params();
      lo(k) = 0.0, hi(k) = std::min(p.max_duration, 2.0), ++k;
    } else if (f->arguments() == TermArguments::kBoundary) {
      states();
      states();
      params();
      time();
    } else {
      params();
    }
    ASSERT_EQ(k, na) << what;
    ASSERT_LE(f->numStates(), nx) << what;
    ASSERT_LE(f->numParams(), np) << what;
    (void)nu;
    const DerivativePattern pattern = f->pattern();
    for (int trial = 0; trial < 4; ++trial) {
      Eigen::VectorXd a(na), c(m), out(m), op(m), om(m);
      for (int i = 0; i < na; ++i) a(i) = within(lo(i), hi(i), rng);
      for (int r = 0; r < m; ++r) c(r) = within(-1.0, 1.0, rng);
      Eigen::MatrixXd J(m, na), H(na, na);
      f->jacobian(a.data(), out.data(), J);
      f->hessian(a.data(), c.data(), H);
      for (int i = 0; i < na; ++i) {
        const double step = 1e-6 * std::max(std::min(hi(i) - lo(i), 2.0), 1e-9);
        Eigen::VectorXd ap = a, am = a;
        ap(i) += step;
        am(i) -= step;
        f->evaluate(ap.data(), op.data());
        f->evaluate(am.data(), om.data());
        for (int r = 0; r < m; ++r) {
          const double rounding = 10 * kEpsilon * std::max(std::abs(op(r)), std::abs(om(r))) / step;
          EXPECT_NEAR(J(r, i), (op(r) - om(r)) / (2 * step), 1e-6 * (1 + std::abs(J(r, i))) + rounding)
              << what << ": d out_" << r << " / d arg_" << i;
          if (J(r, i) != 0.0) {
            EXPECT_TRUE(pattern.jacobian(r, i)) << what << ": Jacobian (" << r << ", " << i << ")";
          }
        }
      }
      for (int i = 0; i < na; ++i)
        for (int j = 0; j < na; ++j)
          if (H(i, j) != 0.0) {
            EXPECT_TRUE(pattern.hessian(i, j)) << what << ": Hessian (" << i << ", " << j << ")";
          }
      const auto weightedJacobian = [&](const Eigen::VectorXd& z) {
        Eigen::VectorXd o(m);
        Eigen::MatrixXd Jz(m, na);
        f->jacobian(z.data(), o.data(), Jz);
        return Eigen::VectorXd(Jz.transpose() * c);
      };
      expectHessianMatchesGradientDifferences(H, a, lo, hi, weightedJacobian, what);
    }
  }
}

TEST_P(EveryProblem, DerivativePatternsCoverTheNonZeros) {
  const TrajectoryProblem p = problem();
  // Every built-in plant traces (no branch on its arguments), so none is left dense.
  const DerivativePattern pattern = p.plant->dynamicsPattern();
  EXPECT_FALSE(pattern.jacobian.all() && pattern.hessian.all()) << "dense: did the trace meet a branch?";
  expectPatternsCoverTheNonZeros(p, "as stated");
  expectPatternsCoverTheNonZeros(augmentProblem(p), "augmented");
}

// The problem as stated, and augmented: AugmentedPlant over its plant and the padded costs.
// A plant's model constants (coopt/model_constants.h), made parameters for the sensitivity
// report: the same dynamics and Jacobian at the plant's own values, and Jet derivatives in
// the constants against central differences of plants built with other values.
TEST_P(EveryProblem, ConstantsAsParametersMatchThePlantAndFiniteDifferences) {
  const TrajectoryProblem p = problem();
  const Plant& plant = *p.plant;
  const Eigen::VectorXd c = plant.constantValues();
  const std::shared_ptr<const Plant> promoted = plant.withConstantsAsParameters();
  ASSERT_EQ(promoted == nullptr, c.size() == 0);
  if (!promoted) GTEST_SKIP() << "no model constants";
  ASSERT_EQ(plant.constantNames().size(), static_cast<size_t>(c.size()));
  ASSERT_EQ(plant.constantUnits().size(), static_cast<size_t>(c.size()));
  const int nx = plant.numStates(), nu = plant.numInputs(), np = plant.numParams(), nc = static_cast<int>(c.size());
  ASSERT_EQ(promoted->numParams(), np + nc);
  Eigen::VectorXd lo(nx + nu + np), hi(nx + nu + np);
  lo << p.state_bounds.lower, p.input_bounds.lower, p.param_bounds.lower;
  hi << p.state_bounds.upper, p.input_bounds.upper, p.param_bounds.upper;
  std::mt19937 rng(17);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd w(nx + nu + np);
    for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = within(lo(i), hi(i), rng);
    Eigen::VectorXd wc(w.size() + nc);
    wc << w, c;
    Eigen::VectorXd f(nx), fc(nx), fp(nx), fm(nx);
    Eigen::MatrixXd J(nx, nx + nu + np), Jc(nx, nx + nu + np + nc);
    plant.dynamicsJacobian(w.data(), w.data() + nx, w.data() + nx + nu, f.data(), J);
    promoted->dynamicsJacobian(wc.data(), wc.data() + nx, wc.data() + nx + nu, fc.data(), Jc);
    EXPECT_LE((fc - f).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + f.cwiseAbs().maxCoeff()));
    EXPECT_LE((Jc.leftCols(nx + nu + np) - J).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + J.cwiseAbs().maxCoeff()));
    for (int j = 0; j < nc; ++j) {
      const double step = 1e-5 * std::max(std::abs(c(j)), 1e-3);
      Eigen::VectorXd a = c, b = c;
      a(j) += step;
      b(j) -= step;
      plant.withConstantValues(a)->dynamics(w.data(), w.data() + nx, w.data() + nx + nu, fp.data());
      plant.withConstantValues(b)->dynamics(w.data(), w.data() + nx, w.data() + nx + nu, fm.data());
      const Eigen::VectorXd fd = (fp - fm) / (2 * step);
      // Plus the difference's own rounding, 10 eps |f| / step (c_l = 1 cm: steps of 1e-7 m).
      for (int r = 0; r < nx; ++r)
        EXPECT_NEAR(Jc(r, nx + nu + np + j), fd(r), 1e-6 * (1.0 + std::abs(fd(r))) + 10 * kEpsilon * std::abs(f(r)) / step)
            << "d f(" << plant.stateNames()[r] << ") / d " << plant.constantNames()[j] << ", trial " << trial;
    }
  }
}

TEST_P(EveryProblem, PlantHessianMatchesFiniteDifferences) {
  const TrajectoryProblem p = problem();
  expectSecondDerivativesMatch(p, "shared");
  expectSecondDerivativesMatch(augmentProblem(p), "augmented");
}

// Every transcription in both formulations, on the uniform mesh and a non-uniform one
// (CollocationOptions::mesh), with the transcription's own cost quadrature, at the guess
// and at a random point: constraint Jacobian, objective gradient and the
// Hessian of the Lagrangian; Hermite-Simpson with its bounded midpoints too.
TEST_P(EveryProblem, NlpDerivativesMatchFiniteDifferencesForEveryTranscription) {
  for (const std::string& t : transcriptionNames())
    for (ParamFormulation f : {ParamFormulation::kShared, ParamFormulation::kAugmented})
      for (bool bound_midpoints : {false, true})
        for (bool meshed : {false, true}) {
      if (bound_midpoints && parseTranscription(t) != Transcription::kHermiteSimpson) continue;
      CollocationOptions options;
      options.knots = 4;
      options.formulation = f;
      options.transcription = parseTranscription(t);
      options.quadrature = CostQuadrature::kCollocation;
      options.bound_midpoints = bound_midpoints;
      if (meshed) options.mesh = {0.0, 0.15, 0.7, 1.0};  // steps of 0.45, 1.65 and 0.9 times the mean
      PhaseCollocation nlp(problem(), options);
      const std::string what =
          t + (bound_midpoints ? " (bounded midpoints), " : ", ") + toString(f) + (meshed ? ", a mesh" : "");
      testing::expectJacobianMatchesFiniteDifferences(nlp, nlp.initialPoint(), what + " at the guess");
      const Eigen::VectorXd z = testing::randomPointWithin(nlp, 5);
      testing::expectJacobianMatchesFiniteDifferences(nlp, z, what + " random");
      testing::expectGradientMatchesFiniteDifferences(nlp, z, what + " random");
      testing::expectHessianMatchesFiniteDifferences(nlp, nlp.initialPoint(), 3, what + " at the guess");
      testing::expectHessianMatchesFiniteDifferences(nlp, z, 4, what + " random");
    }
}

// Everything the solver asks of the NLP at z: objective gradient, constraints, Jacobian and
// Hessian values, and whether each call succeeded.
struct NlpValues {
  Eigen::VectorXd gradient, g, jacobian, hessian;
  bool ok = true;
  bool operator==(const NlpValues& o) const {
    return ok == o.ok && gradient == o.gradient && g == o.g && jacobian == o.jacobian && hessian == o.hessian;
  }
};

NlpValues valuesAt(PhaseCollocation& nlp, const Eigen::VectorXd& z, const Eigen::VectorXd& lambda) {
  NlpValues v;
  v.gradient.setConstant(nlp.numVariables(), 7.0);  // garbage in: every entry must be written
  v.g.setConstant(nlp.numConstraints(), 7.0);
  v.jacobian.setConstant(static_cast<int>(nlp.jacobianRows().size()), 7.0);
  v.hessian.setConstant(static_cast<int>(nlp.hessianRows().size()), 7.0);
  // In a solver's order: the values first (the nodes' f without Jets), then the derivatives.
  v.ok = nlp.constraints(z.data(), v.g.data()) && nlp.objectiveGradient(z.data(), v.gradient.data()) &&
         nlp.jacobianValues(z.data(), v.jacobian.data()) && nlp.hessianValues(z.data(), 0.7, lambda.data(), v.hessian.data());
  return v;
}

// The Jacobian and Hessian split among threads (PhaseCollocation::setThreads) sum every
// entry in the same order as one thread: the values are the same bits for 1, 2 and 3
// threads, on 7 intervals (chunks that end mid-mesh), in every transcription and
// formulation, with free steps and the trapezoid cost rule too. One object evaluated at a
// second point agrees with a fresh one there (what it keeps between calls is right).
TEST_P(EveryProblem, ThreadsGiveTheSameBitsInEveryTranscription) {
  for (const std::string& t : transcriptionNames())
    for (ParamFormulation f : {ParamFormulation::kShared, ParamFormulation::kAugmented})
      for (int variant = 0; variant < 3; ++variant) {
        CollocationOptions options;
        options.knots = 8;
        options.formulation = f;
        options.transcription = parseTranscription(t);
        if (variant == 1) options.time_steps = TimeSteps::kFree;
        if (variant == 2) options.quadrature = CostQuadrature::kTrapezoid;
        const std::string what = t + ", " + toString(f) + ", variant " + std::to_string(variant);
        PhaseCollocation one(problem(), options);
        const Eigen::VectorXd z1 = testing::randomPointWithin(one, 11), z2 = testing::randomPointWithin(one, 12);
        Eigen::VectorXd lambda(one.numConstraints());
        std::mt19937 rng(13);
        for (int r = 0; r < lambda.size(); ++r) lambda(r) = within(-1.0, 1.0, rng);
        const NlpValues first = valuesAt(one, z1, lambda), second = valuesAt(one, z2, lambda);
        ASSERT_TRUE(first.ok && second.ok) << what;
        PhaseCollocation fresh(problem(), options);
        EXPECT_TRUE(valuesAt(fresh, z2, lambda) == second) << what << ": an object's second point";
        for (int threads : {2, 3}) {
          PhaseCollocation many(problem(), options);
          many.setThreads(threads);
          ASSERT_EQ(many.threads(), threads);
          EXPECT_TRUE(valuesAt(many, z1, lambda) == first) << what << ", " << threads << " threads";
          EXPECT_TRUE(valuesAt(many, z2, lambda) == second) << what << ", " << threads << " threads, second point";
        }
      }
}

// The library's own checker (coopt/derivative_check.h, `coopt solve --check-derivatives`)
// passes on every problem, in both formulations and a low- and a high-order transcription.
TEST_P(EveryProblem, DerivativeCheckPassesAtTheGuess) {
  for (const auto& [t, f, bound_midpoints] :
       {std::tuple{Transcription::kHermiteSimpson, ParamFormulation::kShared, false},
        std::tuple{Transcription::kHermiteSimpson, ParamFormulation::kAugmented, true},
        std::tuple{Transcription::kLobatto4, ParamFormulation::kAugmented, false}}) {
    CollocationOptions options;
    options.knots = 4;
    options.formulation = f;
    options.transcription = t;
    options.bound_midpoints = bound_midpoints;
    PhaseCollocation nlp(problem(), options);
    const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(nlp.numConstraints(), -1.0, 1.0);
    const DerivativeCheck c = checkDerivatives(nlp, nlp.initialPoint(), 1.0, lambda);
    EXPECT_TRUE(c.passed()) << toString(t) << ", " << toString(f) << ": gradient " << c.gradient_error << ", Jacobian "
                            << c.jacobian_error << ", Hessian " << c.hessian_error;
  }
}

// On a graded mesh of as many knots, denser at both ends (tau = s - 0.3 sin(2 pi s) / (2 pi):
// steps from 0.7 to 1.3 times the mean; at 0.5 to 1.5 the acrobot's guess is infeasible),
// each problem solves, its re-simulation agrees with the collocation, and its optimum is
// the uniform mesh's to 3e-3: the steps follow the mesh in the dynamics, the cost and the
// verification alike.
TEST_P(EveryProblem, SolvesOnAGradedMesh) {
  const TrajectoryProblem p = problem();
  CollocationOptions options = p.defaults;
  const int n = options.knots - 1;
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    options.mesh.push_back(k == n ? 1.0 : s - 0.3 * std::sin(2.0 * M_PI * s) / (2.0 * M_PI));
  }
  const study::SolveReport o = solveWith(p, options, IpoptOptions{});
  ASSERT_TRUE(o.solver.converged()) << o.solver.message;
  EXPECT_TRUE(o.resimulationPassed()) << o.problem.headline_state << " deviates by " << o.headline_error;
  const study::SolveReport uniform = solveWith(p, p.defaults, IpoptOptions{});
  ASSERT_TRUE(uniform.solver.converged());
  // The two meshes' discretisation errors differ; the largest, 1.7e-3 of the mass rail's
  // bang-bang time on the uniform mesh, bounds the difference.
  EXPECT_NEAR(o.solver.objective, uniform.solver.objective, 3e-3 * std::max(1.0, std::abs(uniform.solver.objective)));
  const double tf = o.trajectory.duration();
  const int per_interval = (o.trajectory.numKnots() - 1) / n;
  for (int k = 0; k <= n; ++k) EXPECT_NEAR(o.trajectory.t(k * per_interval), options.mesh[k] * tf, 1e-12 * tf);
}

// From its default guess with its default options, each problem solves, meets its
// boundary conditions, keeps every bound of every variable to 1e-8 of the variable's
// typical magnitude, and passes its own re-simulation and bound checks.
TEST_P(EveryProblem, SolvesFromItsDefaultGuess) {
  const TrajectoryProblem p = problem();
  const study::SolveReport o = solveWith(p, p.defaults, IpoptOptions{});
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  const Trajectory& tr = o.trajectory;
  const Eigen::VectorXd x0 = tr.x.row(0).transpose(), xN = tr.x.row(tr.numKnots() - 1).transpose();
  if (p.initial.rows() > 0) {
    EXPECT_LT((p.initial.A * x0 - p.initial.b).cwiseAbs().maxCoeff(), 1e-6);
  }
  if (p.final.rows() > 0) {
    EXPECT_LT((p.final.A * xN - p.final.b).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_LE(o.bounds.returned_point.relative, BoundCheck::kVariableTolerance) << o.bounds.returned_point.what;
  EXPECT_TRUE(o.bounds.passed(p.bound_tolerance))
      << o.bounds.collocation.what << " " << o.bounds.collocation.relative << "; " << o.bounds.resimulation.what << " "
      << o.bounds.resimulation.relative;
  EXPECT_TRUE(o.verified) << o.problem.headline_state << " deviates by " << o.headline_error;
}

INSTANTIATE_TEST_SUITE_P(Builtin, EveryProblem, ::testing::ValuesIn(problemNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace coopt
