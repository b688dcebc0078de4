#include "coopt/augmented_problem.h"

#include "coopt/augmented_plant.h"

namespace coopt {
namespace {

// Costs of x seen as costs of y = [x; alpha]: alpha's gradient and Hessian entries are zero.
class PaddedRunningCost final : public RunningCost {
 public:
  PaddedRunningCost(std::shared_ptr<const RunningCost> base, int extra)
      : base_(std::move(base)), extra_(extra), grad_(base_->numStates() + base_->numInputs()),
        hess_(grad_.size(), grad_.size()) {}
  int numStates() const override { return base_->numStates() + extra_; }
  int numInputs() const override { return base_->numInputs(); }
  double value(const double* y, const double* u) const override { return base_->value(y, u); }
  double gradient(const double* y, const double* u, Eigen::Ref<Eigen::VectorXd> grad) const override {
    const int nx = base_->numStates(), nu = base_->numInputs();
    const double l = base_->gradient(y, u, grad_);
    grad.head(nx) = grad_.head(nx);
    grad.segment(nx, extra_).setZero();
    grad.tail(nu) = grad_.tail(nu);
    return l;
  }
  // The base's [x | u] blocks go to the corners of [x alpha | u].
  void hessian(const double* y, const double* u, Eigen::Ref<Eigen::MatrixXd> hess) const override {
    const int nx = base_->numStates(), nu = base_->numInputs();
    base_->hessian(y, u, hess_);
    hess.setZero();
    hess.topLeftCorner(nx, nx) = hess_.topLeftCorner(nx, nx);
    hess.topRightCorner(nx, nu) = hess_.topRightCorner(nx, nu);
    hess.bottomLeftCorner(nu, nx) = hess_.bottomLeftCorner(nu, nx);
    hess.bottomRightCorner(nu, nu) = hess_.bottomRightCorner(nu, nu);
  }

 private:
  std::shared_ptr<const RunningCost> base_;
  int extra_;
  mutable Eigen::VectorXd grad_;
  mutable Eigen::MatrixXd hess_;
};

class PaddedFinalCost final : public FinalCost {
 public:
  PaddedFinalCost(std::shared_ptr<const FinalCost> base, int extra)
      : base_(std::move(base)), extra_(extra) {}
  int numStates() const override { return base_->numStates() + extra_; }
  double value(const double* y) const override { return base_->value(y); }
  double gradient(const double* y, Eigen::Ref<Eigen::VectorXd> grad) const override {
    grad.tail(extra_).setZero();
    return base_->gradient(y, grad.head(base_->numStates()));
  }
  void hessian(const double* y, Eigen::Ref<Eigen::MatrixXd> hess) const override {
    const int nx = base_->numStates();
    hess.setZero();
    base_->hessian(y, hess.topLeftCorner(nx, nx));
  }

 private:
  std::shared_ptr<const FinalCost> base_;
  int extra_;
};

Box stack(const Box& a, const Box& b) {
  Box out;
  out.lower.resize(a.lower.size() + b.lower.size());
  out.upper.resize(a.upper.size() + b.upper.size());
  out.lower << a.lower, b.lower;
  out.upper << a.upper, b.upper;
  return out;
}

LinearKnotConstraint pad(const LinearKnotConstraint& c, int extra) {
  LinearKnotConstraint out;
  out.A.setZero(c.A.rows(), c.A.cols() + extra);
  out.A.leftCols(c.A.cols()) = c.A;
  out.b = c.b;
  return out;
}

}  // namespace

TrajectoryProblem augmentProblem(const TrajectoryProblem& problem) {
  validate(problem);
  const int np = problem.plant->numParams();
  TrajectoryProblem out = problem;
  out.plant = std::make_shared<AugmentedPlant>(problem.plant);
  out.state_bounds = stack(problem.state_bounds, problem.param_bounds);
  out.param_bounds = Box{Eigen::VectorXd(0), Eigen::VectorXd(0)};
  out.initial = pad(problem.initial, np);
  out.final = pad(problem.final, np);
  if (problem.running_cost)
    out.running_cost = std::make_shared<PaddedRunningCost>(problem.running_cost, np);
  if (problem.final_cost) out.final_cost = std::make_shared<PaddedFinalCost>(problem.final_cost, np);
  // The guess stays in the problem's own terms; DesignCollocation::pack adds the copies.
  return out;
}

}  // namespace coopt
