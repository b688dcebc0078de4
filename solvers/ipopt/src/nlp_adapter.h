// Private: presents a coopt::Nlp to Ipopt as a TNLP and counts the evaluations.
//
// With scale factors, Ipopt sees the scaled variables x = d z (d: ScaleFactors::variables,
// one over each variable's typical magnitude) rather than z with Ipopt's own x-scaling.
// The two are the same change of variables but for one thing: Ipopt relaxes every bound
// by bound_relax_factor * max(1, |bound|) in the units the TNLP poses it in. Posed in z
// (SI), a 2e-4 N m torque limit was relaxed by 1e-8 N m, 5e-5 of itself, and the answer
// rode the relaxed bound; posed in x, each bound is relaxed by 1e-8 of its variable's
// typical magnitude (which is at least the bound's size: coopt/typical_magnitude.h).
#pragma once

#include <IpTNLP.hpp>

#include "coopt/nlp.h"
#include "coopt/nlp_multipliers.h"
#include "coopt/stop_token.h"

namespace coopt {

/// Scale factors for Ipopt's "user-scaling" (Nlp::scaleFactors).
struct ScaleFactors {
  double objective = 1.0;
  Eigen::VectorXd variables, constraints;
};

class NlpAdapter final : public Ipopt::TNLP {
 public:
  /// exact_hessian: hand Ipopt the NLP's own Hessian (Nlp::hasHessian() must hold).
  /// scaling: what get_scaling_parameters answers; null: none (Ipopt then asks only with
  /// nlp_scaling_method=user-scaling, which the solver does not set without factors).
  /// stop: asked at every iteration; once requested, Ipopt ends with User_Requested_Stop.
  /// start: multipliers for get_starting_point (sized for nlp: NlpMultipliers::fits), which
  /// Ipopt asks for with warm_start_init_point=yes; null: none, and Ipopt must not ask.
  NlpAdapter(Nlp& nlp, bool exact_hessian, const ScaleFactors* scaling, StopToken stop,
             const NlpMultipliers* start = nullptr);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                              Ipopt::Number* g_scaling) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  const Eigen::VectorXd& finalPoint() const { return final_z_; }
  /// The final point and Ipopt's multipliers there, in the NLP's own (unscaled) terms.
  const Eigen::VectorXd& finalLowerBoundMultipliers() const { return final_z_lower_; }
  const Eigen::VectorXd& finalUpperBoundMultipliers() const { return final_z_upper_; }
  const Eigen::VectorXd& finalConstraintMultipliers() const { return final_lambda_; }
  double finalObjective() const { return final_objective_; }
  /// True once intermediate_callback has ended the solve on the stop token.
  bool stopped() const { return stopped_; }
  long objectiveEvaluations() const { return f_evals_; }
  long gradientEvaluations() const { return grad_evals_; }
  long constraintEvaluations() const { return g_evals_; }
  long jacobianEvaluations() const { return jac_evals_; }
  long hessianEvaluations() const { return hess_evals_; }
  /// Seconds spent inside the NLP's evaluations.
  double evaluationSeconds() const { return evaluation_seconds_; }

 private:
  /// z = x / d for Ipopt's x, in a member buffer (an adapter serves one solve at a time).
  const double* physical(const Ipopt::Number* x);

  Nlp& nlp_;
  bool exact_hessian_;
  const ScaleFactors* scaling_;
  StopToken stop_;
  const NlpMultipliers* start_;
  bool stopped_ = false;
  Eigen::VectorXd variable_scale_, physical_z_;
  // Each Jacobian and Hessian entry's divisor, d of its column and d_r d_c, laid out as the
  // entries are: one contiguous division a call instead of gathering the scales per entry.
  Eigen::VectorXd jacobian_divisor_, hessian_divisor_;
  Eigen::VectorXd final_z_, final_z_lower_, final_z_upper_, final_lambda_;
  double final_objective_ = 0.0;
  double evaluation_seconds_ = 0.0;
  long f_evals_ = 0, grad_evals_ = 0, g_evals_ = 0, jac_evals_ = 0, hess_evals_ = 0;
};

}  // namespace coopt
