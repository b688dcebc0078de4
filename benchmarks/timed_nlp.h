// timed_nlp.h (benchmarks only): an Nlp that forwards every call to another and times each
// kind of evaluation (wall clock), so a benchmark can split a solve into the solver's own
// time and ours, call by call, without the solver adapter knowing.
#pragma once

#include <array>
#include <chrono>

#include "coopt/nlp.h"

namespace coopt::benchmarks {

struct CallTime {
  const char* name = "";
  long count = 0;
  double seconds = 0.0;
};

struct EvaluationTimes {
  std::array<CallTime, 5> calls{{{"objective"}, {"objective gradient"}, {"constraints"},
                                 {"constraint Jacobian"}, {"Lagrangian Hessian"}}};
  double total() const {
    double s = 0.0;
    for (const CallTime& c : calls) s += c.seconds;
    return s;
  }
};

class TimedNlp final : public Nlp {
 public:
  explicit TimedNlp(Nlp& nlp) : nlp_(nlp) {}
  const EvaluationTimes& times() const { return times_; }

  int numVariables() const override { return nlp_.numVariables(); }
  int numConstraints() const override { return nlp_.numConstraints(); }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    nlp_.variableBounds(lower, upper);
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    nlp_.constraintBounds(lower, upper);
  }
  Eigen::VectorXd initialPoint() const override { return nlp_.initialPoint(); }
  const std::vector<int>& jacobianRows() const override { return nlp_.jacobianRows(); }
  const std::vector<int>& jacobianCols() const override { return nlp_.jacobianCols(); }
  bool hasHessian() const override { return nlp_.hasHessian(); }
  const std::vector<int>& hessianRows() const override { return nlp_.hessianRows(); }
  const std::vector<int>& hessianCols() const override { return nlp_.hessianCols(); }
  bool scaleFactors(double& objective, Eigen::Ref<Eigen::VectorXd> variables,
                    Eigen::Ref<Eigen::VectorXd> constraints) const override {
    return nlp_.scaleFactors(objective, variables, constraints);
  }

  bool objective(const double* z, double& value) override {
    return timed(0, [&] { return nlp_.objective(z, value); });
  }
  bool objectiveGradient(const double* z, double* gradient) override {
    return timed(1, [&] { return nlp_.objectiveGradient(z, gradient); });
  }
  bool constraints(const double* z, double* values) override {
    return timed(2, [&] { return nlp_.constraints(z, values); });
  }
  bool jacobianValues(const double* z, double* values) override {
    return timed(3, [&] { return nlp_.jacobianValues(z, values); });
  }
  bool hessianValues(const double* z, double sigma, const double* lambda, double* values) override {
    return timed(4, [&] { return nlp_.hessianValues(z, sigma, lambda, values); });
  }

 private:
  template <typename Call>
  bool timed(int kind, const Call& call) {
    const auto start = std::chrono::steady_clock::now();
    const bool ok = call();
    CallTime& c = times_.calls[kind];
    ++c.count;
    c.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ok;
  }

  Nlp& nlp_;
  EvaluationTimes times_;
};

}  // namespace coopt::benchmarks
