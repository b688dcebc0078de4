// coopt/design_collocation.h: the co-design program (thesis ch. 3): one NLP whose variables
// are the design p and the trajectories of every phase or task of a CoDesignProblem
// (coopt/co_design_problem.h). A single problem is the one-phase program, the same NLP as
// its phase's transcription (coopt/phase_collocation.h) to the bit: the same variables,
// rows and entries in the same order.
//
//   coopt::DesignCollocation nlp(problem);                       // or (a TrajectoryProblem, options)
//   coopt::SolverResult r = coopt::IpoptSolver(options).solve(nlp);
//   Eigen::VectorXd z_steep = nlp.taskPoint(r.z.data(), 1);     // phase/task 1's own z
//   coopt::Trajectory steep = nlp.task(1).trajectory(z_steep.data());
//   Eigen::VectorXd lambda = nlp.binding("reach").multipliers(r.constraint_multipliers);
//
// Variables z = [phase 0's z, p in its place | phase 1's z without p | ... | eta], eta only
// for the worst case. Constraints: each phase's rows in phase order, then the program terms
// (each link psi(x_k at its last knot, x_{k+1} at its first, p), then each
// ProgramConstraint), then (worst case) one row per task, w_k J_k(z_k) - eta <= 0, then one
// row J_k <= its bound per task with a finite Task::objective_upper. Every phase's p columns
// are the one shared p, so the phases are coupled only through p and the program terms: the
// Jacobian is block diagonal plus p's columns and the terms' rows, and set-up grows linearly
// with the phases. The program terms are bound to their columns through one mechanism (the
// phases' own term rows', core/src/term_rows.h), with their traced sparsity.
//
// Pitfalls:
//  1. With more than one phase, the shared formulation only (CollocationOptions::formulation):
//     the augmented one puts a copy of p on every node of every phase.
//  2. The p x p block of the Hessian sums the phases' blocks, in phase order, so the bits do
//     not depend on anything but the point.
//  3. A worst-case row's Jacobian is dense over its task's columns (an Nlp does not say
//     which entries of its objective's gradient are structurally zero).
//  4. A one-phase program's messages and labels are its phase's own (no "task NAME:").
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "coopt/co_design_problem.h"
#include "coopt/nlp.h"
#include "coopt/phase_collocation.h"
#include "coopt/program_constraint.h"

namespace coopt {
namespace detail {
class TermRows;
}

/// Each task's own defaults (TrajectoryProblem::defaults), in task order.
std::vector<CollocationOptions> tasksDefaults(const CoDesignProblem& problem);

class DesignCollocation final : public Nlp {
 public:
  /// One CollocationOptions per task. Validates; throws std::invalid_argument naming the task
  /// (unless there is one) and what is wrong.
  DesignCollocation(const CoDesignProblem& problem, const std::vector<CollocationOptions>& options);
  explicit DesignCollocation(const CoDesignProblem& problem) : DesignCollocation(problem, tasksDefaults(problem)) {}
  /// A single problem: its one-phase program (onePhase).
  DesignCollocation(const TrajectoryProblem& problem, const CollocationOptions& options)
      : DesignCollocation(onePhase(problem), {options}) {}
  explicit DesignCollocation(const TrajectoryProblem& problem) : DesignCollocation(problem, problem.defaults) {}
  ~DesignCollocation() override;
  DesignCollocation(const DesignCollocation&) = delete;
  DesignCollocation& operator=(const DesignCollocation&) = delete;

  int numTasks() const { return static_cast<int>(tasks_.size()); }
  PhaseCollocation& task(int k) { return *tasks_[k].nlp; }
  const PhaseCollocation& task(int k) const { return *tasks_[k].nlp; }
  const std::string& taskName(int k) const { return names_[k]; }
  TaskCombination combination() const { return combination_; }
  /// Task k's z, gathered from the program's z.
  Eigen::VectorXd taskPoint(const double* z, int k) const;
  /// The program's column of each of task k's columns, and the first of its rows.
  const std::vector<int>& taskColumns(int k) const { return tasks_[k].columns; }
  int firstTaskRow(int k) const { return tasks_[k].first_row; }
  /// Task k's row J_k <= Task::objective_upper, or -1 if it has none.
  int objectiveBoundRow(int k) const { return tasks_[k].bound_row; }
  /// The worst case's row of task k (-1 for the weighted sum) and eta's column.
  int worstCaseRow(int k) const { return worst_case_ ? worst_row0_ + k : -1; }
  int etaColumn() const { return worst_case_ ? num_vars_ - 1 : -1; }
  /// The shared design parameters: their number and their values at z (none in the augmented
  /// formulation, where every node carries its copy).
  int numParams() const { return static_cast<int>(param_columns_.size()); }
  Eigen::VectorXd design(const double* z) const;
  /// Phases: link l's rows (its outputs' rows follow the first).
  int numLinks() const { return num_links_; }
  int firstLinkRow(int l) const { return bindings_[l].first_row; }
  /// A program term's rows by name: a link's (PhaseLink::name) or a ProgramConstraint's.
  /// Throws std::out_of_range naming it if there is none.
  const ConstraintBinding& binding(const std::string& name) const;
  const std::vector<ConstraintBinding>& bindings() const { return bindings_; }
  /// Task k's objective J_k (unweighted) at the program's z; NaN if not finite.
  double taskObjective(const double* z, int k);

  int numVariables() const override { return num_vars_; }
  int numConstraints() const override { return num_cons_; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  /// Each task's start, p from the first task's, eta the worst weighted objective there; or
  /// the point given to setInitialPoint.
  Eigen::VectorXd initialPoint() const override;
  /// Start from z itself (numVariables() values, else std::invalid_argument): a nearby
  /// optimum of the same program, say the previous point of a front. Empty: the tasks' own.
  void setInitialPoint(const Eigen::VectorXd& z);
  const std::vector<int>& jacobianRows() const override { return jac_rows_; }
  const std::vector<int>& jacobianCols() const override { return jac_cols_; }
  bool objective(const double* z, double& value) override;
  bool objectiveGradient(const double* z, double* gradient) override;
  bool constraints(const double* z, double* values) override;
  bool jacobianValues(const double* z, double* values) override;
  bool hasHessian() const override { return true; }
  const std::vector<int>& hessianRows() const override { return hess_rows_; }
  const std::vector<int>& hessianCols() const override { return hess_cols_; }
  bool hessianValues(const double* z, double sigma, const double* lambda, double* values) override;
  /// Each task's factors on its columns and rows (p's from the first task); eta and the worst
  /// case's rows like the first task's objective; a link's row r like the later phase's
  /// state r, a program constraint's rows by 1.
  bool scaleFactors(double& objective, Eigen::Ref<Eigen::VectorXd> variables,
                    Eigen::Ref<Eigen::VectorXd> constraints) const override;

  /// "task steep: defect of qd_y, interval 12 (...)", "worst case of task steep",
  /// "constraint reach, output 0"; a one-phase program's rows as its phase labels them.
  std::string constraintLabel(int row, const double* z) const;
  /// "task steep: u_fl at node 40 (...)", "alpha_m" (the shared design), "eta (the worst case)".
  std::string variableLabel(int index, const double* z) const;
  /// The first non-finite quantity at z in phase order (PhaseCollocation::firstNonFinite),
  /// named by its task when there are several; empty if all are finite.
  std::string firstNonFinite(const double* z) const;
  /// Which task a row or column belongs to (-1: the shared p, eta or a program row).
  int taskOfRow(int row) const;
  int taskOfColumn(int column) const;

  /// Threads each task's evaluations use (PhaseCollocation::setThreads).
  void setThreads(int threads);

 private:
  struct TaskBlock {
    std::unique_ptr<PhaseCollocation> nlp;
    double weight = 1.0;
    std::vector<int> columns;        // the program's column of each of the task's columns
    int first_row = 0;
    std::vector<double> z;           // the task's point, gathered (workspace)
    std::vector<double> gradient, values;  // workspace for its gradient, Jacobian and Hessian values
    std::vector<int> hessian_entry;  // the program's Hessian entry of each of the task's entries
    int worst_jacobian_start = 0;    // its worst-case row's first Jacobian entry
    double objective_upper = 1e20;
    int bound_row = -1, bound_jacobian_start = 0;  // its row J_k <= objective_upper, if any
  };
  void addTask(const Task& spec, const CollocationOptions& options, bool single,
               std::map<std::pair<int, int>, int>& design_entries);
  // A row of J_k: its Jacobian entries (task k's columns, then eta if with_eta), and the
  // gradient they hold times `coefficient`.
  void addObjectiveRow(int row, int k, bool with_eta);
  bool fillObjectiveRow(const double* zk, int k, double coefficient, double* entries);
  // Gathers task k's point.
  const double* gather(const double* z, int k);
  // The links and program constraints as rows of terms_ (design_collocation_terms.cpp).
  void addProgramTerms(const CoDesignProblem& problem);
  // The column of a named variable (a linear combination: a duration is a sum of steps).
  std::vector<std::pair<int, double>> columnsOf(const CoDesignProblem& problem, const ProgramVariable& v,
                                                const std::string& constraint) const;
  int taskIndex(const std::string& phase, const std::string& constraint) const;
  bool single() const { return tasks_.size() == 1; }

  std::vector<TaskBlock> tasks_;
  std::vector<std::string> names_;
  TaskCombination combination_;
  bool worst_case_ = false;
  int num_vars_ = 0, num_cons_ = 0, worst_row0_ = 0;
  std::vector<int> param_columns_;  // the program's column of each shared design parameter
  std::vector<int> column_task_;    // per column: its task, -1 for p and eta
  std::vector<int> jac_rows_, jac_cols_, hess_rows_, hess_cols_;
  // The program terms: links first, then ProgramConstraints, their rows after the tasks'.
  std::unique_ptr<detail::TermRows> terms_;
  std::vector<ConstraintBinding> bindings_;
  std::vector<std::shared_ptr<const TermFunction>> term_functions_;  // what terms_ points to
  std::vector<std::string> binding_label_;  // per binding: "link touchdown (flight to stance)"
  Eigen::VectorXd terms_lower_, terms_upper_;  // per program term row
  std::vector<int> terms_scale_column_;  // per program term row: the column it scales like, or -1 (by 1)
  int num_links_ = 0, terms_row0_ = 0, terms_jacobian_start_ = 0;
  Eigen::VectorXd start_;  // setInitialPoint's; empty: the tasks' own starts
};

}  // namespace coopt
