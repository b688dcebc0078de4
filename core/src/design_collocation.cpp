#include "coopt/design_collocation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "term_rows.h"

namespace coopt {

std::vector<CollocationOptions> tasksDefaults(const CoDesignProblem& problem) {
  std::vector<CollocationOptions> options;
  for (const Task& task : problem.tasks) options.push_back(task.problem.defaults);
  return options;
}

DesignCollocation::~DesignCollocation() = default;

DesignCollocation::DesignCollocation(const CoDesignProblem& problem, const std::vector<CollocationOptions>& options)
    : combination_(problem.combination), worst_case_(problem.combination == TaskCombination::kWorstCase) {
  validate(problem);
  if (options.size() != problem.tasks.size())
    throw std::invalid_argument("multi-task problem '" + problem.name + "': " + std::to_string(options.size()) +
                                " collocation options for " + std::to_string(problem.tasks.size()) + " tasks");
  const bool one = problem.tasks.size() == 1 && problem.links.empty();
  std::map<std::pair<int, int>, int> design_entries;  // the Hessian entry of each (p_i, p_j) column pair
  for (size_t k = 0; k < problem.tasks.size(); ++k) addTask(problem.tasks[k], options[k], one, design_entries);
  addProgramTerms(problem);  // design_collocation_terms.cpp
  if (worst_case_) {
    worst_row0_ = num_cons_;
    num_cons_ += numTasks();
    num_vars_++;  // eta
    column_task_.push_back(-1);
    for (int k = 0; k < numTasks(); ++k) {
      tasks_[k].worst_jacobian_start = static_cast<int>(jac_rows_.size());
      addObjectiveRow(worst_row0_ + k, k, true);
    }
  }
  for (int k = 0; k < numTasks(); ++k) {
    TaskBlock& t = tasks_[k];
    if (t.objective_upper >= kInf) continue;
    t.bound_row = num_cons_++;
    t.bound_jacobian_start = static_cast<int>(jac_rows_.size());
    addObjectiveRow(t.bound_row, k, false);
  }
}

void DesignCollocation::addTask(const Task& spec, const CollocationOptions& options, bool one,
                                std::map<std::pair<int, int>, int>& design_entries) {
  if (!one && options.formulation != ParamFormulation::kShared)
    throw std::invalid_argument("task '" + spec.name + "': only the shared formulation can share a design across "
                                "tasks (the augmented one has a copy of p on every node)");
  TaskBlock t;
  try {
    t.nlp = std::make_unique<PhaseCollocation>(spec.problem, options);
  } catch (const std::invalid_argument& e) {
    if (one) throw;  // a single problem's messages are its own
    throw std::invalid_argument("task '" + spec.name + "': " + e.what());
  }
  t.weight = spec.weight;
  t.objective_upper = spec.objective_upper;
  const int k = numTasks(), n = t.nlp->numVariables();
  const bool shared = options.formulation == ParamFormulation::kShared;
  t.columns.assign(n, -1);
  if (k == 0) {  // the first phase's z is the program's first columns, p in its place
    for (int c = 0; c < n; ++c) t.columns[c] = c;
    num_vars_ = n;
    column_task_.assign(n, 0);
    for (int j = 0; shared && j < spec.problem.plant->numParams(); ++j) {
      param_columns_.push_back(t.nlp->parameterColumns(j).front());
      column_task_[param_columns_.back()] = -1;
    }
  } else {
    for (int j = 0; j < numParams(); ++j) t.columns[t.nlp->parameterColumns(j).front()] = param_columns_[j];
    for (int c = 0; c < n; ++c)
      if (t.columns[c] < 0) {
        t.columns[c] = num_vars_++;
        column_task_.push_back(k);
      }
  }
  t.first_row = num_cons_;
  num_cons_ += t.nlp->numConstraints();
  t.z.resize(n);
  t.gradient.resize(n);
  t.values.resize(std::max(t.nlp->jacobianRows().size(), t.nlp->hessianRows().size()));
  // The Jacobian: the task's entries, moved to its rows and the program's columns.
  for (size_t e = 0; e < t.nlp->jacobianRows().size(); ++e) {
    jac_rows_.push_back(t.first_row + t.nlp->jacobianRows()[e]);
    jac_cols_.push_back(t.columns[t.nlp->jacobianCols()[e]]);
  }
  // The Hessian: only (p, p) entries can be another task's too; they are shared.
  t.hessian_entry.resize(t.nlp->hessianRows().size());
  for (size_t e = 0; e < t.hessian_entry.size(); ++e) {
    int r = t.columns[t.nlp->hessianRows()[e]], c = t.columns[t.nlp->hessianCols()[e]];
    if (r < c) std::swap(r, c);  // the lower triangle of the program's order
    const bool design = column_task_[r] < 0 && column_task_[c] < 0;
    if (design) {
      const auto found = design_entries.find({r, c});
      if (found != design_entries.end()) {
        t.hessian_entry[e] = found->second;
        continue;
      }
    }
    t.hessian_entry[e] = static_cast<int>(hess_rows_.size());
    if (design) design_entries[{r, c}] = t.hessian_entry[e];
    hess_rows_.push_back(r);
    hess_cols_.push_back(c);
  }
  names_.push_back(spec.name);
  tasks_.push_back(std::move(t));
}

void DesignCollocation::addObjectiveRow(int row, int k, bool with_eta) {
  for (int col : tasks_[k].columns) {
    jac_rows_.push_back(row);
    jac_cols_.push_back(col);
  }
  if (!with_eta) return;
  jac_rows_.push_back(row);
  jac_cols_.push_back(etaColumn());
}

bool DesignCollocation::fillObjectiveRow(const double* zk, int k, double coefficient, double* entries) {
  TaskBlock& t = tasks_[k];
  if (!t.nlp->objectiveGradient(zk, t.gradient.data())) return false;
  for (size_t c = 0; c < t.columns.size(); ++c) entries[c] = coefficient * t.gradient[c];
  return true;
}

const double* DesignCollocation::gather(const double* z, int k) {
  TaskBlock& t = tasks_[k];
  for (size_t c = 0; c < t.columns.size(); ++c) t.z[c] = z[t.columns[c]];
  return t.z.data();
}

Eigen::VectorXd DesignCollocation::taskPoint(const double* z, int k) const {
  const TaskBlock& t = tasks_[k];
  Eigen::VectorXd zk(t.columns.size());
  for (size_t c = 0; c < t.columns.size(); ++c) zk(c) = z[t.columns[c]];
  return zk;
}

Eigen::VectorXd DesignCollocation::design(const double* z) const {
  Eigen::VectorXd p(numParams());
  for (int j = 0; j < numParams(); ++j) p(j) = z[param_columns_[j]];
  return p;
}

double DesignCollocation::taskObjective(const double* z, int k) {
  double value = 0.0;
  if (!task(k).objective(gather(z, k), value)) return std::numeric_limits<double>::quiet_NaN();
  return value;
}

void DesignCollocation::variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const {
  for (const TaskBlock& t : tasks_) {  // p's are the same in every task (validate)
    const int n = static_cast<int>(t.columns.size());
    Eigen::VectorXd lo(n), hi(n);
    t.nlp->variableBounds(lo, hi);
    for (int c = 0; c < n; ++c) {
      lower(t.columns[c]) = lo(c);
      upper(t.columns[c]) = hi(c);
    }
  }
  if (worst_case_) {
    lower(etaColumn()) = -kInf;
    upper(etaColumn()) = kInf;
  }
}

void DesignCollocation::constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const {
  for (const TaskBlock& t : tasks_) {
    const int m = t.nlp->numConstraints();
    t.nlp->constraintBounds(lower.segment(t.first_row, m), upper.segment(t.first_row, m));
  }
  lower.segment(terms_row0_, terms_lower_.size()) = terms_lower_;
  upper.segment(terms_row0_, terms_upper_.size()) = terms_upper_;
  if (worst_case_) {  // w_k J_k - eta <= 0
    lower.segment(worst_row0_, numTasks()).setConstant(-kInf);
    upper.segment(worst_row0_, numTasks()).setZero();
  }
  for (const TaskBlock& t : tasks_)
    if (t.bound_row >= 0) {
      lower(t.bound_row) = -kInf;
      upper(t.bound_row) = t.objective_upper;
    }
}

void DesignCollocation::setInitialPoint(const Eigen::VectorXd& z) {
  if (z.size() != 0 && z.size() != num_vars_)
    throw std::invalid_argument("a start of " + std::to_string(z.size()) + " values for a program of " +
                                std::to_string(num_vars_) + " variables");
  start_ = z;
}

Eigen::VectorXd DesignCollocation::initialPoint() const {
  if (start_.size()) return start_;
  Eigen::VectorXd z(num_vars_);
  for (int k = numTasks() - 1; k >= 0; --k) {  // the first task's p last: it is the one kept
    const Eigen::VectorXd zk = tasks_[k].nlp->initialPoint();
    for (int c = 0; c < zk.size(); ++c) z(tasks_[k].columns[c]) = zk(c);
  }
  if (worst_case_) {  // eta where the worst row is active; evaluating changes only the tasks' caches
    double eta = -kInf;
    for (int k = 0; k < numTasks(); ++k) {
      const Eigen::VectorXd zk = taskPoint(z.data(), k);
      double j = 0.0;
      if (tasks_[k].nlp->objective(zk.data(), j) && std::isfinite(j)) eta = std::max(eta, tasks_[k].weight * j);
    }
    z(etaColumn()) = eta > -kInf ? eta : 0.0;
  }
  return z;
}

bool DesignCollocation::objective(const double* z, double& value) {
  if (worst_case_) {
    value = z[etaColumn()];
    return std::isfinite(value);
  }
  value = 0.0;
  for (int k = 0; k < numTasks(); ++k) {
    double j = 0.0;
    if (!task(k).objective(gather(z, k), j)) return false;
    value += tasks_[k].weight * j;
  }
  return std::isfinite(value);
}

bool DesignCollocation::objectiveGradient(const double* z, double* gradient) {
  std::fill(gradient, gradient + num_vars_, 0.0);
  if (worst_case_) {
    gradient[etaColumn()] = 1.0;
    return true;
  }
  for (int k = 0; k < numTasks(); ++k) {  // p's entries summed in task order
    TaskBlock& t = tasks_[k];
    if (!t.nlp->objectiveGradient(gather(z, k), t.gradient.data())) return false;
    for (size_t c = 0; c < t.columns.size(); ++c) gradient[t.columns[c]] += t.weight * t.gradient[c];
  }
  return true;
}

bool DesignCollocation::constraints(const double* z, double* values) {
  for (int k = 0; k < numTasks(); ++k) {
    TaskBlock& t = tasks_[k];
    const double* zk = gather(z, k);
    if (!t.nlp->constraints(zk, values + t.first_row)) return false;
    if (worst_case_ || t.bound_row >= 0) {
      double j = 0.0;
      if (!t.nlp->objective(zk, j)) return false;
      if (worst_case_) values[worst_row0_ + k] = t.weight * j - z[etaColumn()];
      if (t.bound_row >= 0) values[t.bound_row] = j;
    }
  }
  return terms_->constraints(z, values);
}

bool DesignCollocation::jacobianValues(const double* z, double* values) {
  size_t offset = 0;
  for (int k = 0; k < numTasks(); ++k) {
    TaskBlock& t = tasks_[k];
    const double* zk = gather(z, k);
    if (!t.nlp->jacobianValues(zk, values + offset)) return false;
    offset += t.nlp->jacobianRows().size();
    if (worst_case_) {
      if (!fillObjectiveRow(zk, k, t.weight, values + t.worst_jacobian_start)) return false;
      values[t.worst_jacobian_start + t.columns.size()] = -1.0;
    }
    if (t.bound_row >= 0 && !fillObjectiveRow(zk, k, 1.0, values + t.bound_jacobian_start)) return false;
  }
  return terms_->jacobian(z, values + terms_jacobian_start_);
}

bool DesignCollocation::hessianValues(const double* z, double sigma, const double* lambda, double* values) {
  std::fill(values, values + hess_rows_.size(), 0.0);
  for (int k = 0; k < numTasks(); ++k) {
    TaskBlock& t = tasks_[k];
    // J_k enters the Lagrangian as sigma w_k J_k, or through its worst-case row's multiplier,
    // and through its bound's row.
    double weight = t.weight * (worst_case_ ? lambda[worst_row0_ + k] : sigma);
    if (t.bound_row >= 0) weight += lambda[t.bound_row];
    if (!t.nlp->hessianValues(gather(z, k), weight, lambda + t.first_row, t.values.data())) return false;
    for (size_t e = 0; e < t.hessian_entry.size(); ++e) values[t.hessian_entry[e]] += t.values[e];
  }
  return terms_->addHessian(z, sigma, lambda, values);
}

bool DesignCollocation::scaleFactors(double& objective, Eigen::Ref<Eigen::VectorXd> variables,
                                     Eigen::Ref<Eigen::VectorXd> constraints) const {
  double first_objective = 1.0;
  for (int k = numTasks() - 1; k >= 0; --k) {  // the first task's p factors last: kept
    const TaskBlock& t = tasks_[k];
    const int n = static_cast<int>(t.columns.size()), m = t.nlp->numConstraints();
    Eigen::VectorXd vars(n);
    double task_objective = 1.0;
    if (!t.nlp->scaleFactors(task_objective, vars, constraints.segment(t.first_row, m))) return false;
    for (int c = 0; c < n; ++c) variables(t.columns[c]) = vars(c);
    first_objective = task_objective;
  }
  objective = first_objective;
  for (size_t r = 0; r < terms_scale_column_.size(); ++r)
    constraints(terms_row0_ + r) = terms_scale_column_[r] >= 0 ? variables(terms_scale_column_[r]) : 1.0;
  if (worst_case_) {  // eta and its rows are objectives: scaled like one
    variables(etaColumn()) = first_objective;
    constraints.segment(worst_row0_, numTasks()).setConstant(first_objective);
  }
  for (const TaskBlock& t : tasks_)
    if (t.bound_row >= 0) constraints(t.bound_row) = first_objective;
  return true;
}

int DesignCollocation::taskOfRow(int row) const {
  for (int k = numTasks() - 1; k >= 0; --k)
    if (row >= tasks_[k].first_row) return row < tasks_[k].first_row + tasks_[k].nlp->numConstraints() ? k : -1;
  return -1;
}

int DesignCollocation::taskOfColumn(int column) const { return column_task_.at(column); }

std::string DesignCollocation::constraintLabel(int row, const double* z) const {
  for (int k = 0; k < numTasks(); ++k)
    if (row == tasks_[k].bound_row) return "objective bound of task " + names_[k];
  if (worst_case_ && row >= worst_row0_ && row < worst_row0_ + numTasks())
    return "worst case of task " + names_[row - worst_row0_];
  for (size_t b = 0; b < bindings_.size(); ++b)
    if (row >= bindings_[b].first_row && row < bindings_[b].first_row + bindings_[b].rows)
      return binding_label_[b] + ", output " + std::to_string(row - bindings_[b].first_row);
  const int k = taskOfRow(row);
  const Eigen::VectorXd zk = taskPoint(z, k);
  const std::string label = tasks_[k].nlp->constraintLabel(row - tasks_[k].first_row, zk.data());
  return single() ? label : "task " + names_[k] + ": " + label;
}

std::string DesignCollocation::variableLabel(int index, const double* z) const {
  if (index == etaColumn()) return "eta (the worst case)";
  const int k = std::max(0, taskOfColumn(index));  // p: the first task's own column
  const std::vector<int>& columns = tasks_[k].columns;
  const int local = static_cast<int>(std::find(columns.begin(), columns.end(), index) - columns.begin());
  const Eigen::VectorXd zk = taskPoint(z, k);
  const std::string label = tasks_[k].nlp->variableLabel(local, zk.data());
  return single() || taskOfColumn(index) < 0 ? label : "task " + names_[k] + ": " + label;
}

std::string DesignCollocation::firstNonFinite(const double* z) const {
  for (int k = 0; k < numTasks(); ++k) {
    const Eigen::VectorXd zk = taskPoint(z, k);
    const std::string what = tasks_[k].nlp->firstNonFinite(zk.data());
    if (!what.empty()) return single() ? what : "task " + names_[k] + ": " + what;
  }
  return "";
}

void DesignCollocation::setThreads(int threads) {
  for (TaskBlock& t : tasks_) t.nlp->setThreads(threads);
}

}  // namespace coopt
