// DesignCollocation's program terms: the links between phases and the ProgramConstraints,
// each a TermFunction of some of the program's columns, bound through TermRows (term_rows.h)
// as a phase binds its own terms. This file only knows which columns hold which variable.
#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "coopt/design_collocation.h"
#include "term_rows.h"

namespace coopt {
namespace {

detail::LinearArgument one(int column) { return {{column, 1.0}}; }

// A knot from the front (k >= 0) or the back (k < 0: -1 is the last).
int knotIndex(int knot, int knots) { return knot >= 0 ? knot : knots + knot; }

int indexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

int DesignCollocation::taskIndex(const std::string& phase, const std::string& constraint) const {
  if (phase.empty()) return 0;
  const int k = indexOf(names_, phase);
  if (k < 0) throw std::invalid_argument("constraint '" + constraint + "': no phase or task is named '" + phase + "'");
  return k;
}

std::vector<std::pair<int, double>> DesignCollocation::columnsOf(const CoDesignProblem& problem,
                                                                 const ProgramVariable& v,
                                                                 const std::string& constraint) const {
  const std::string where = "constraint '" + constraint + "': ";
  if (v.kind == ProgramVariable::Kind::kDesign) {
    const int j = indexOf(problem.tasks.front().problem.plant->paramNames(), v.name);
    if (j < 0) throw std::invalid_argument(where + "the design has no parameter '" + v.name + "'");
    return one(tasks_.front().nlp->parameterColumns(j).front());  // augmented: the first node's copy
  }
  const int k = taskIndex(v.phase, constraint);
  const PhaseCollocation& phase = *tasks_[k].nlp;
  const std::vector<int>& columns = tasks_[k].columns;
  if (v.kind == ProgramVariable::Kind::kDuration) {
    std::vector<std::pair<int, double>> t = phase.durationTerms();
    for (auto& [column, coefficient] : t) column = columns[column];
    return t;
  }
  const int knot = knotIndex(v.knot, phase.numKnots());
  if (knot < 0 || knot >= phase.numKnots())
    throw std::invalid_argument(where + "knot " + std::to_string(v.knot) + " of '" + names_[k] + "', which has " +
                                std::to_string(phase.numKnots()) + " knots");
  const Plant& plant = *problem.tasks[k].problem.plant;
  const bool state = v.kind == ProgramVariable::Kind::kState;
  const int i = indexOf(state ? plant.stateNames() : plant.inputNames(), v.name);
  if (i < 0)
    throw std::invalid_argument(where + "'" + names_[k] + "' has no " + (state ? "state" : "input") + " '" + v.name + "'");
  return one(columns[state ? phase.knotStateColumn(knot, i) : phase.knotInputColumn(knot, i)]);
}

void DesignCollocation::addProgramTerms(const CoDesignProblem& problem) {
  terms_ = std::make_unique<detail::TermRows>();
  terms_row0_ = num_cons_;
  int row = num_cons_;
  std::vector<double> lower, upper;
  const auto bind = [&](const std::string& name, const std::string& label,
                        const std::shared_ptr<const TermFunction>& f, std::vector<detail::LinearArgument> args,
                        const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
    term_functions_.push_back(f);
    terms_->add(*f, std::move(args), row);
    bindings_.push_back({name, row, f->numOutputs()});
    binding_label_.push_back(label);
    lower.insert(lower.end(), lo.data(), lo.data() + lo.size());
    upper.insert(upper.end(), hi.data(), hi.data() + hi.size());
    row += f->numOutputs();
  };
  // A link reads [x_k(T_k) | x_{k+1}(0) | p | t_f], t_f never (validate): no columns.
  for (size_t l = 0; l < problem.links.size(); ++l) {
    const PhaseLink& link = problem.links[l];
    const TermFunction& f = *link.function;
    const PhaseCollocation& before = *tasks_[l].nlp;
    const PhaseCollocation& after = *tasks_[l + 1].nlp;
    const int ns = f.numStates();
    std::vector<detail::LinearArgument> args;
    for (int i = 0; i < ns; ++i) args.push_back(one(tasks_[l].columns[before.knotStateColumn(before.numKnots() - 1, i)]));
    for (int i = 0; i < ns; ++i) args.push_back(one(tasks_[l + 1].columns[after.knotStateColumn(0, i)]));
    for (int j = 0; j < f.numParams(); ++j) args.push_back(one(param_columns_[j]));
    args.push_back({});
    // Row r is scaled like the later phase's state r (a reset map's x+_r - Delta_r), else by 1.
    for (int r = 0; r < f.numOutputs(); ++r) terms_scale_column_.push_back(r < ns ? args[ns + r].front().first : -1);
    bind(link.name, "link " + link.name + " (" + names_[l] + " to " + names_[l + 1] + ")", link.function,
         std::move(args), link.lower, link.upper);
    ++num_links_;
  }
  for (const ProgramConstraint& c : problem.constraints) {
    std::vector<detail::LinearArgument> args;
    for (const ProgramVariable& v : c.variables) args.push_back(columnsOf(problem, v, c.name));
    for (int r = 0; r < c.function->numOutputs(); ++r) terms_scale_column_.push_back(-1);
    bind(c.name, "constraint " + c.name, c.function, std::move(args), c.lower, c.upper);
  }
  num_cons_ = row;
  terms_lower_ = Eigen::Map<const Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  terms_upper_ = Eigen::Map<const Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));
  terms_jacobian_start_ = static_cast<int>(jac_rows_.size());
  if (terms_->empty()) return;
  terms_->jacobianPattern(jac_rows_, jac_cols_);
  // The terms' Hessian entries merge with the phases' where they meet.
  std::unordered_map<long long, int> entry;
  const auto key = [&](int r, int c) { return static_cast<long long>(r) * num_vars_ + c; };
  for (size_t e = 0; e < hess_rows_.size(); ++e) entry[key(hess_rows_[e], hess_cols_[e])] = static_cast<int>(e);
  terms_->hessianPattern([&](int r, int c) {
    const auto [it, added] = entry.emplace(key(r, c), static_cast<int>(hess_rows_.size()));
    if (added) {
      hess_rows_.push_back(r);
      hess_cols_.push_back(c);
    }
    return it->second;
  });
}

const ConstraintBinding& DesignCollocation::binding(const std::string& name) const {
  for (const ConstraintBinding& b : bindings_)
    if (b.name == name) return b;
  throw std::out_of_range("the program has no link or constraint named '" + name + "'");
}

}  // namespace coopt
