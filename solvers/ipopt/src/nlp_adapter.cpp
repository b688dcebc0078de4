#include "nlp_adapter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <utility>

namespace coopt {
namespace {

// Ipopt reads bounds beyond +-1e19 as infinite (nlp_lower/upper_bound_inf).
constexpr double kIpoptNoBound = 1e19, kIpoptInfinity = 2e19;

void clampInfinite(Ipopt::Number* v, Ipopt::Index n) {
  for (Ipopt::Index i = 0; i < n; ++i) v[i] = std::clamp(v[i], -kIpoptInfinity, kIpoptInfinity);
}

// A model that throws must not unwind through Ipopt's C++ frames: report an evaluation
// failure instead, which Ipopt handles by shortening its step.
template <typename Fn>
bool guarded(Fn&& fn) {
  try {
    return fn();
  } catch (const std::exception&) {
    return false;
  }
}

// Adds the time of its scope to a total: what the model's evaluations cost, apart from
// Ipopt's own work.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

NlpAdapter::NlpAdapter(Nlp& nlp, bool exact_hessian, const ScaleFactors* scaling, StopToken stop,
                       const NlpMultipliers* start)
    : nlp_(nlp),
      exact_hessian_(exact_hessian),
      scaling_(scaling),
      stop_(std::move(stop)),
      start_(start),
      variable_scale_(scaling ? scaling->variables : Eigen::VectorXd::Ones(nlp.numVariables())),
      physical_z_(nlp.numVariables()) {
  const std::vector<int>& jac_cols = nlp.jacobianCols();
  jacobian_divisor_.resize(static_cast<Eigen::Index>(jac_cols.size()));
  for (size_t k = 0; k < jac_cols.size(); ++k) jacobian_divisor_(k) = variable_scale_(jac_cols[k]);
  if (!exact_hessian) return;
  const std::vector<int>&rows = nlp.hessianRows(), &cols = nlp.hessianCols();
  hessian_divisor_.resize(static_cast<Eigen::Index>(rows.size()));
  for (size_t k = 0; k < rows.size(); ++k) hessian_divisor_(k) = variable_scale_(rows[k]) * variable_scale_(cols[k]);
}

const double* NlpAdapter::physical(const Ipopt::Number* x) {
  physical_z_ = Eigen::Map<const Eigen::VectorXd>(x, physical_z_.size()).cwiseQuotient(variable_scale_);
  return physical_z_.data();
}

bool NlpAdapter::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                              Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = nlp_.numVariables();
  m = nlp_.numConstraints();
  nnz_jac_g = static_cast<Ipopt::Index>(nlp_.jacobianRows().size());
  nnz_h_lag = exact_hessian_ ? static_cast<Ipopt::Index>(nlp_.hessianRows().size()) : 0;
  index_style = C_STYLE;
  return true;
}

bool NlpAdapter::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                 Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  using Map = Eigen::Map<Eigen::VectorXd>;
  nlp_.variableBounds(Map(x_l, n), Map(x_u, n));
  nlp_.constraintBounds(Map(g_l, m), Map(g_u, m));
  for (Ipopt::Index i = 0; i < n; ++i) {  // a bound Ipopt reads as none stays none
    if (std::abs(x_l[i]) < kIpoptNoBound) x_l[i] *= variable_scale_(i);
    if (std::abs(x_u[i]) < kIpoptNoBound) x_u[i] *= variable_scale_(i);
  }
  clampInfinite(x_l, n);
  clampInfinite(x_u, n);
  clampInfinite(g_l, m);
  clampInfinite(g_u, m);
  return true;
}

bool NlpAdapter::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                    Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                                    Ipopt::Number* lambda) {
  if (!init_x || ((init_z || init_lambda) && !start_)) return false;
  Eigen::Map<Eigen::VectorXd>(x, n) = nlp_.initialPoint().cwiseProduct(variable_scale_);
  // The inverse of finalize_solution's: a bound multiplier of x = d z is one of z over d;
  // lambda is the constraints' own (Ipopt scales the constraints and objective itself).
  if (init_z) {
    Eigen::Map<Eigen::VectorXd>(z_L, n) = start_->lower.cwiseQuotient(variable_scale_);
    Eigen::Map<Eigen::VectorXd>(z_U, n) = start_->upper.cwiseQuotient(variable_scale_);
  }
  if (init_lambda) Eigen::Map<Eigen::VectorXd>(lambda, m) = start_->constraints;
  return true;
}

bool NlpAdapter::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj) {
  ++f_evals_;
  const ScopedTimer timer(evaluation_seconds_);
  return guarded([&] { return nlp_.objective(physical(x), obj); });
}

bool NlpAdapter::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad) {
  ++grad_evals_;
  const ScopedTimer timer(evaluation_seconds_);
  return guarded([&] {
    if (!nlp_.objectiveGradient(physical(x), grad)) return false;
    Eigen::Map<Eigen::VectorXd>(grad, variable_scale_.size()).array() /= variable_scale_.array();
    return true;
  });
}

bool NlpAdapter::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                        Ipopt::Number* g) {
  ++g_evals_;
  const ScopedTimer timer(evaluation_seconds_);
  return guarded([&] { return nlp_.constraints(physical(x), g); });
}

bool NlpAdapter::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                            Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                            Ipopt::Number* values) {
  if (!values) {
    std::copy_n(nlp_.jacobianRows().begin(), nele_jac, iRow);
    std::copy_n(nlp_.jacobianCols().begin(), nele_jac, jCol);
    return true;
  }
  ++jac_evals_;
  const ScopedTimer timer(evaluation_seconds_);
  return guarded([&] {
    if (!nlp_.jacobianValues(physical(x), values)) return false;
    Eigen::Map<Eigen::VectorXd>(values, nele_jac).array() /= jacobian_divisor_.array();
    return true;
  });
}

bool NlpAdapter::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                        Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess,
                        Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (!exact_hessian_) return false;
  if (!values) {
    std::copy_n(nlp_.hessianRows().begin(), nele_hess, iRow);
    std::copy_n(nlp_.hessianCols().begin(), nele_hess, jCol);
    return true;
  }
  ++hess_evals_;
  const ScopedTimer timer(evaluation_seconds_);
  return guarded([&] {
    if (!nlp_.hessianValues(physical(x), obj_factor, lambda, values)) return false;
    Eigen::Map<Eigen::VectorXd>(values, nele_hess).array() /= hessian_divisor_.array();
    return true;
  });
}

bool NlpAdapter::get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index /*n*/,
                                        Ipopt::Number*, bool& use_g_scaling, Ipopt::Index m,
                                        Ipopt::Number* g_scaling) {
  if (!scaling_) return false;
  obj_scaling = scaling_->objective;
  use_x_scaling = false;  // the variables are already scaled (see the constructor)
  use_g_scaling = true;
  std::copy_n(scaling_->constraints.data(), m, g_scaling);
  return true;
}

bool NlpAdapter::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number,
                                       Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                       Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                                       Ipopt::IpoptCalculatedQuantities*) {
  if (stop_.stopRequested()) stopped_ = true;
  return !stopped_;
}

void NlpAdapter::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                   const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                                   const Ipopt::Number*, const Ipopt::Number* lambda,
                                   Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                   Ipopt::IpoptCalculatedQuantities*) {
  // Back to the NLP's own variables: z = x / d, and a bound multiplier of d z is d times
  // one of z (the gradient with respect to x is the gradient with respect to z over d).
  final_z_ = Eigen::Map<const Eigen::VectorXd>(x, n).cwiseQuotient(variable_scale_);
  final_z_lower_ = Eigen::Map<const Eigen::VectorXd>(z_L, n).cwiseProduct(variable_scale_);
  final_z_upper_ = Eigen::Map<const Eigen::VectorXd>(z_U, n).cwiseProduct(variable_scale_);
  final_lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  final_objective_ = obj_value;
}

}  // namespace coopt
