// The derivative checker catches a wrong derivative and names it in the problem's terms,
// and passes the same plant with its derivatives right.
#include "coopt/derivative_check.h"

#include <memory>

#include <gtest/gtest.h>

#include "mass_rail/mass_rail.h"

namespace coopt {
namespace {

// The mass rail's plant, with one Jacobian entry off by 1 %: d(v')/d(force), the kind of
// slip a hand-written Jacobian makes.
class OneWrongEntry final : public Plant {
 public:
  explicit OneWrongEntry(std::shared_ptr<const Plant> base) : base_(std::move(base)) {}
  int numStates() const override { return base_->numStates(); }
  int numInputs() const override { return base_->numInputs(); }
  int numParams() const override { return base_->numParams(); }
  std::vector<std::string> stateNames() const override { return base_->stateNames(); }
  std::vector<std::string> inputNames() const override { return base_->inputNames(); }
  std::vector<std::string> paramNames() const override { return base_->paramNames(); }
  void dynamics(const double* x, const double* u, const double* p, double* xdot) const override {
    base_->dynamics(x, u, p, xdot);
  }
  void dynamicsJacobian(const double* x, const double* u, const double* p, double* xdot,
                        Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    base_->dynamicsJacobian(x, u, p, xdot, jacobian);
    jacobian(1, numStates()) *= 1.01;  // row v', column force
  }
  void dynamicsHessian(const double* x, const double* u, const double* p, const double* weights,
                       Eigen::Ref<Eigen::MatrixXd> hessian) const override {
    base_->dynamicsHessian(x, u, p, weights, hessian);
  }

 private:
  std::shared_ptr<const Plant> base_;
};

DerivativeCheck checkAtTheGuess(const TrajectoryProblem& p) {
  CollocationOptions options = p.defaults;
  options.knots = 6;
  PhaseCollocation nlp(p, options);
  return checkDerivatives(nlp, nlp.initialPoint(), 1.0, Eigen::VectorXd::LinSpaced(nlp.numConstraints(), -1.0, 1.0));
}

TEST(DerivativeCheck, PassesTheRightDerivatives) {
  const DerivativeCheck c = checkAtTheGuess(mass_rail::makeProblem());
  EXPECT_TRUE(c.passed()) << c.jacobian_error;
  EXPECT_LT(c.jacobian_error, 1e-6);
  EXPECT_LT(c.hessian_error, 1e-6);
}

TEST(DerivativeCheck, CatchesAndNamesAWrongJacobianEntry) {
  TrajectoryProblem p = mass_rail::makeProblem();
  p.plant = std::make_shared<OneWrongEntry>(p.plant);
  const DerivativeCheck c = checkAtTheGuess(p);
  EXPECT_FALSE(c.passed());
  EXPECT_GT(c.jacobian_error, 1e-3);
  EXPECT_LT(c.gradient_error, 1e-6);  // the objective is right
  ASSERT_FALSE(c.worst_jacobian.empty());
  for (const DerivativeError& e : c.worst_jacobian) {  // every one of the worst is that entry's
    EXPECT_NE(e.what.find("d(defect of v, interval"), std::string::npos) << e.what;
    EXPECT_NE(e.what.find(")/d(force at node"), std::string::npos) << e.what;
  }
  // The Hessian, differenced from the wrong Jacobian, disagrees with the exact one where
  // force meets mass (v' = force / mass): the check says that too.
  EXPECT_GT(c.hessian_error, 1e-3);
  ASSERT_FALSE(c.worst_hessian.empty());
  EXPECT_NE(c.worst_hessian.front().what.find("d(mass)"), std::string::npos) << c.worst_hessian.front().what;
}

}  // namespace
}  // namespace coopt
