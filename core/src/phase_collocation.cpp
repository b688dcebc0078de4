#include "coopt/phase_collocation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "coopt/augmented_problem.h"
#include "term_rows.h"

namespace coopt {
namespace {

// A step must stay positive (eq. 3.11: h_i > 0), whatever the problem's bounds say.
constexpr double kSmallestStep = 1e-9;

// The path constraints Hermite-Simpson also enforces at its midpoints (PathConstraint::at_midpoints).
std::vector<MidpointConstraint> midpointConstraints(const TrajectoryProblem& problem, const CollocationOptions& options) {
  std::vector<MidpointConstraint> out;
  if (options.transcription != Transcription::kHermiteSimpson) return out;
  const int alpha = options.formulation == ParamFormulation::kAugmented ? problem.plant->numStates() : -1;
  for (const PathConstraint& c : problem.path_constraints) {
    if (!c.at_midpoints) continue;
    const DerivativePattern pattern = c.function->pattern();
    if (pattern.jacobian.col(c.function->numArguments() - 1).any())
      throw std::invalid_argument("problem '" + problem.name + "': path constraint '" + c.name +
                                  "' reads t, so it cannot be enforced at the Hermite-Simpson midpoints; "
                                  "use lgl3, whose midpoint is a node");
    out.push_back(MidpointConstraint{c.function.get(), alpha});
  }
  return out;
}

TrajectoryProblem transcribe(const TrajectoryProblem& problem, const CollocationOptions& options) {
  validate(problem);
  if (options.knots < 0 || options.knots == 1)
    throw std::invalid_argument("knots must be at least 2 (got " + std::to_string(options.knots) + ")");
  meshKnots(options, problem.defaults.knots);  // a malformed mesh, or one at odds with knots
  return options.formulation == ParamFormulation::kAugmented ? augmentProblem(problem) : problem;
}

}  // namespace

std::pair<const PathConstraint*, int> PhaseCollocation::midpointConstraint(int k) const {
  for (const PathConstraint& c : original_.path_constraints) {
    if (!c.at_midpoints) continue;
    if (k < c.function->numOutputs()) return {&c, k};
    k -= c.function->numOutputs();
  }
  throw std::out_of_range("no such midpoint constraint row");
}

PhaseCollocation::PhaseCollocation(const TrajectoryProblem& problem, const CollocationOptions& options)
    : PhaseCollocation(problem, options, PatternsLater()) {
  derivePatterns();  // phase_collocation_patterns.cpp
}

PhaseCollocation::PhaseCollocation(const TrajectoryProblem& problem, const CollocationOptions& options,
                                     WithoutHessian)
    : PhaseCollocation(problem, options, PatternsLater()) {
  with_hessian_ = false;
  derivePatterns();
}

PhaseCollocation::PhaseCollocation(const TrajectoryProblem& problem, const CollocationOptions& options,
                                     PatternsLater)
    : problem_(transcribe(problem, options)),
      original_(problem),
      options_(options),
      plant_(problem_.plant),
      defect_(makeIntervalDefect(options.transcription, *plant_, options.bound_midpoints,
                                 midpointConstraints(problem, options))),
      knots_(meshKnots(options, problem.defaults.knots)),
      s_(defect_->numNodes()),
      nodes_((knots_ - 1) * (s_ - 1) + 1),
      nx_(plant_->numStates()),
      nu_(plant_->numInputs()),
      np_(plant_->numParams()),
      base_nx_(problem.plant->numStates()),
      num_steps_(options.time_steps == TimeSteps::kFree ? knots_ - 1 : 1),
      num_vars_(nodes_ * (nx_ + nu_) + np_ + num_steps_),
      defect_rows_((knots_ - 1) * defect_->rows()),
      initial_rows_(problem_.initial.rows()),
      final_rows_(problem_.final.rows()) {
  options_.knots = knots_;
  // Interval i lasts step_scale_[i] h with equal steps: N (tau_{i+1} - tau_i), 1 when uniform.
  step_scale_.assign(numIntervals(), 1.0);
  for (int i = 0; i < numIntervals() && !options_.mesh.empty(); ++i)
    step_scale_[i] = numIntervals() * (options_.mesh[i + 1] - options_.mesh[i]);
  num_cons_ = defect_rows_ + initial_rows_ + final_rows_ + (num_steps_ > 1 ? 1 : 0);
  addTerms();  // phase_collocation_terms.cpp: their rows follow all others
  node_.resize(nodes_);
  for (NodeDynamics& n : node_) n.resize(*plant_);
  node_cost_.assign(nodes_, 0.0);
  node_cost_grad_.assign(nodes_, Eigen::VectorXd::Zero(stride()));
  interval_jacobian_.setZero(defect_->rows(), defect_->jacobianCols());
  interval_defect_.setZero(defect_->rows());
  interval_cost_row_.setZero(defect_->jacobianCols());
  final_grad_.setZero(nx_);
  for (int r = 0; r < defect_->rows(); ++r)  // dense until the structural zeros are known
    for (int c = 0; c < defect_->jacobianCols(); ++c) interval_jacobian_entries_.emplace_back(r, c);
  hess_block_.assign(numIntervals(), Eigen::MatrixXd::Zero(defect_->jacobianCols(), defect_->jacobianCols()));
  node_weight_.assign(nodes_, Eigen::VectorXd::Zero(nx_));
  node_cost_weight_.assign(nodes_, 0.0);
  slot_weight_.assign(numIntervals() * s_, Eigen::VectorXd::Zero(nx_));
  slot_cost_weight_.assign(numIntervals() * s_, 0.0);
  final_hessian_.setZero(nx_, nx_);
  if (problem_.running_cost) {
    const DerivativePattern cost = problem_.running_cost->pattern();
    cost_curved_ = cost.hessian.any();
    cost_constant_ = !cost_curved_ && !cost.jacobian.any();
  }
  setThreads(1);
}

PhaseCollocation::Worker PhaseCollocation::makeWorker() const {
  Worker w;
  w.defect = makeIntervalDefect(options_.transcription, *plant_, options_.bound_midpoints,
                                midpointConstraints(original_, options_));
  w.interval_jacobian.setZero(defect_->rows(), defect_->jacobianCols());
  w.interval_defect.setZero(defect_->rows());
  w.node_hessian.setZero(plant_->jacobianCols(), plant_->jacobianCols());
  w.cost_hessian.setZero(stride(), stride());
  return w;
}

void PhaseCollocation::setThreads(int threads) {
  pool_ = std::make_unique<WorkerPool>(threads);
  workers_.clear();
  for (int k = 0; k < pool_->size(); ++k) workers_.push_back(makeWorker());
  chunk_ok_.assign(pool_->size(), 1);
}

double PhaseCollocation::stepFactor(int interval) const { return num_steps_ > 1 ? 1.0 : step_scale_[interval]; }

double PhaseCollocation::step(const double* z, int interval) const {
  return stepFactor(interval) * z[stepColumn(interval)];
}

void PhaseCollocation::variableBounds(Eigen::Ref<Eigen::VectorXd> lower,
                                       Eigen::Ref<Eigen::VectorXd> upper) const {
  for (int n = 0; n < nodes_; ++n) {
    lower.segment(nodeOffset(n), nx_) = problem_.state_bounds.lower;
    upper.segment(nodeOffset(n), nx_) = problem_.state_bounds.upper;
    lower.segment(nodeOffset(n) + nx_, nu_) = problem_.input_bounds.lower;
    upper.segment(nodeOffset(n) + nx_, nu_) = problem_.input_bounds.upper;
  }
  lower.segment(paramOffset(), np_) = problem_.param_bounds.lower;
  upper.segment(paramOffset(), np_) = problem_.param_bounds.upper;
  const double n = numIntervals();
  const double lo = num_steps_ > 1 ? problem_.min_step : problem_.min_duration / n;
  const double hi = num_steps_ > 1 ? problem_.max_step : problem_.max_duration / n;
  lower.tail(num_steps_).setConstant(std::max(lo, kSmallestStep));
  upper.tail(num_steps_).setConstant(std::max(hi, kSmallestStep));
}

void PhaseCollocation::constraintBounds(Eigen::Ref<Eigen::VectorXd> lower,
                                         Eigen::Ref<Eigen::VectorXd> upper) const {
  lower.head(defect_rows_).setZero();
  upper.head(defect_rows_).setZero();
  const int rows = defect_->rows(), terms = defect_->midpointConstraintRows();
  const int bounded = defect_->boundRows() - terms;
  for (int i = 0; bounded > 0 && i < numIntervals(); ++i) {  // midpoint states, like the knots'
    lower.segment((i + 1) * rows - terms - bounded, bounded) = problem_.state_bounds.lower;
    upper.segment((i + 1) * rows - terms - bounded, bounded) = problem_.state_bounds.upper;
  }
  for (int i = 0; terms > 0 && i < numIntervals(); ++i)  // path constraints at the midpoints
    for (int k = 0; k < terms; ++k) {
      const auto [c, output] = midpointConstraint(k);
      lower((i + 1) * rows - terms + k) = c->lower(output);
      upper((i + 1) * rows - terms + k) = c->upper(output);
    }
  lower.segment(defect_rows_, initial_rows_) = problem_.initial.b;
  upper.segment(defect_rows_, initial_rows_) = problem_.initial.b;
  lower.segment(defect_rows_ + initial_rows_, final_rows_) = problem_.final.b;
  upper.segment(defect_rows_ + initial_rows_, final_rows_) = problem_.final.b;
  if (num_steps_ > 1) {
    lower(term_row0_ - 1) = problem_.min_duration;
    upper(term_row0_ - 1) = problem_.max_duration;
  }
  for (int r = term_row0_; r < num_cons_; ++r) {
    const TermRow& t = term_rows_[r - term_row0_];
    lower(r) = t.constraint->lower(t.output);
    upper(r) = t.constraint->upper(t.output);
  }
}

void PhaseCollocation::buildJacobianPattern() {
  jac_rows_.clear();
  jac_cols_.clear();
  const auto add = [this](int r, int c) {
    jac_rows_.push_back(r);
    jac_cols_.push_back(c);
  };
  // Interval i's defects couple its s nodes (adjacent in z), p and its step: a block over
  // the columns of IntervalDefect, the same entries in every interval, stored row by row.
  const int rows = defect_->rows(), w = s_ * stride();
  for (int i = 0; i < numIntervals(); ++i)
    for (const auto& [r, c] : interval_jacobian_entries_)
      add(i * rows + r, c < w ? nodeOffset(firstNode(i)) + c : c < w + np_ ? paramOffset() + c - w : stepColumn(i));
  const auto addBoundary = [&](const LinearKnotConstraint& bc, int row0, int knot) {
    for (int r = 0; r < bc.rows(); ++r)
      for (int c = 0; c < nx_; ++c)
        if (bc.A(r, c) != 0.0) add(row0 + r, knotOffset(knot) + c);
  };
  addBoundary(problem_.initial, defect_rows_, 0);
  addBoundary(problem_.final, defect_rows_ + initial_rows_, knots_ - 1);
  if (num_steps_ > 1)
    for (int i = 0; i < num_steps_; ++i) add(term_row0_ - 1, stepOffset() + i);
  terms_->jacobianPattern(jac_rows_, jac_cols_);
}

bool PhaseCollocation::allChunksOk() const {
  return std::all_of(chunk_ok_.begin(), chunk_ok_.end(), [](char ok) { return ok != 0; });
}

bool PhaseCollocation::updateNodes(const double* z, bool with_jacobian) {
  const bool same = cached_z_.size() == static_cast<size_t>(num_vars_) &&
                    std::equal(cached_z_.begin(), cached_z_.end(), z);
  if (same && (cached_jacobians_ || (cached_values_ && !with_jacobian))) return nodes_finite_;
  cached_z_.assign(z, z + num_vars_);
  const double* p = params(z);
  const auto evaluate = [&](int n) {
    const double* x = z + nodeOffset(n);
    const double* u = x + nx_;
    bool finite = true;
    if (with_jacobian) {
      plant_->dynamicsJacobian(x, u, p, node_[n].f.data(), node_[n].jacobian);
      finite = node_[n].jacobian.allFinite();
    } else {
      plant_->dynamics(x, u, p, node_[n].f.data());
    }
    if (problem_.running_cost)
      node_cost_[n] = with_jacobian ? problem_.running_cost->gradient(x, u, node_cost_grad_[n])
                                    : problem_.running_cost->value(x, u);
    return finite && node_[n].f.allFinite();
  };
  bool finite = true;
  if (with_jacobian) {  // the Jacobians are worth sharing out; the values alone are not
    // The first job after Ipopt's own work: a pool thread may be asleep and start late, so
    // the knots go out a few at a time to whichever thread is free.
    std::fill(chunk_ok_.begin(), chunk_ok_.end(), 1);
    pool_->runBalanced(nodes_, 4, [&](int begin, int end, int k) {
      bool piece_finite = true;
      for (int n = begin; n < end; ++n) piece_finite = evaluate(n) && piece_finite;
      if (!piece_finite) chunk_ok_[k] = 0;
    });
    finite = allChunksOk();
    node_jacobian_evals_ += nodes_;
  } else {
    for (int n = 0; n < nodes_; ++n) finite = evaluate(n) && finite;
  }
  cached_values_ = true;
  cached_jacobians_ = with_jacobian;
  nodes_finite_ = finite;
  return finite;
}

// The running cost of one interval; with gradient, also its row d/d[w p h].
double PhaseCollocation::intervalCost(const double* z, int i, Eigen::RowVectorXd* gradient) {
  const int first = firstNode(i), last = first + s_ - 1;
  const double h = step(z, i);
  if (options_.quadrature == CostQuadrature::kCollocation)
    return defect_->runningCost(*problem_.running_cost, z + nodeOffset(first), h, &node_[first],
                                &node_cost_[first], &node_cost_grad_[first], gradient);
  // The trapezoid on the knots (3.10), whatever lies between them.
  if (gradient) {
    gradient->setZero();
    gradient->head(stride()) = (0.5 * h) * node_cost_grad_[first].transpose();
    gradient->segment((s_ - 1) * stride(), stride()) = (0.5 * h) * node_cost_grad_[last].transpose();
    (*gradient)(gradient->size() - 1) = 0.5 * (node_cost_[first] + node_cost_[last]);
  }
  return 0.5 * h * (node_cost_[first] + node_cost_[last]);
}

bool PhaseCollocation::objective(const double* z, double& value) {
  if (!updateNodes(z, false)) return false;
  value = 0.0;
  if (problem_.running_cost)
    for (int i = 0; i < numIntervals(); ++i) value += intervalCost(z, i, nullptr);
  if (problem_.final_cost) value += problem_.final_cost->value(z + knotOffset(knots_ - 1));
  double mayer = 0.0;
  if (!terms_->objective(z, mayer)) return false;
  value += mayer;
  return std::isfinite(value);
}

bool PhaseCollocation::objectiveGradient(const double* z, double* gradient) {
  Eigen::Map<Eigen::VectorXd> grad(gradient, num_vars_);
  if (problem_.running_cost && !cost_gradient_.size()) {
    // The Hermite midpoint depends on the knot Jacobians; the others need only l's gradient.
    if (!updateNodes(z, true)) return false;
    grad.setZero();
    const int w = s_ * stride();
    for (int i = 0; i < numIntervals(); ++i) {
      intervalCost(z, i, &interval_cost_row_);
      grad.segment(nodeOffset(firstNode(i)), w) += interval_cost_row_.head(w).transpose();
      grad.segment(paramOffset(), np_) += interval_cost_row_.segment(w, np_).transpose();
      grad(stepColumn(i)) += stepFactor(i) * interval_cost_row_(w + np_);  // h_i = c_i h
    }
    // A constant l (minimum time) integrates to a cost linear in the steps: its gradient,
    // the same everywhere, is kept.
    if (cost_constant_ && grad.allFinite()) cost_gradient_ = grad;
  } else if (problem_.running_cost) {
    grad = cost_gradient_;
  } else {
    grad.setZero();
  }
  if (problem_.final_cost) {
    problem_.final_cost->gradient(z + knotOffset(knots_ - 1), final_grad_);
    grad.segment(knotOffset(knots_ - 1), nx_) += final_grad_;
  }
  return terms_->addGradient(z, gradient) && grad.allFinite();
}

bool PhaseCollocation::constraints(const double* z, double* values) {
  if (!updateNodes(z, false)) return false;
  Eigen::Map<Eigen::VectorXd> g(values, num_cons_);
  const double* p = params(z);
  const int rows = defect_->rows();
  for (int i = 0; i < numIntervals(); ++i) {
    const int first = firstNode(i);
    if (!defect_->evaluate(z + nodeOffset(first), p, step(z, i), &node_[first],
                           g.segment(i * rows, rows), nullptr))
      return false;
  }
  const Eigen::Map<const Eigen::VectorXd> x0(z + knotOffset(0), nx_);
  const Eigen::Map<const Eigen::VectorXd> xN(z + knotOffset(knots_ - 1), nx_);
  // A condition of no rows may be 0 x 0 (validate allows it), which no product takes.
  if (initial_rows_) g.segment(defect_rows_, initial_rows_) = problem_.initial.A * x0;
  if (final_rows_) g.segment(defect_rows_ + initial_rows_, final_rows_) = problem_.final.A * xN;
  if (num_steps_ > 1) g(term_row0_ - 1) = Eigen::Map<const Eigen::VectorXd>(z + stepOffset(), num_steps_).sum();
  return terms_->constraints(z, values);
}

bool PhaseCollocation::jacobianValues(const double* z, double* values) {
  if (!updateNodes(z, true)) return false;
  const double* p = params(z);
  const int per_interval = static_cast<int>(interval_jacobian_entries_.size());
  pool_->run(numIntervals(), [&](int begin, int end, int k) {
    Worker& worker = workers_[k];
    chunk_ok_[k] = false;
    for (int i = begin; i < end; ++i) {
      const int first = firstNode(i);
      if (!worker.defect->evaluate(z + nodeOffset(first), p, step(z, i), &node_[first], worker.interval_defect,
                                   &worker.interval_jacobian))
        return;
      worker.interval_jacobian.rightCols<1>() *= stepFactor(i);  // d/dh of h_i = c_i h
      double* out = values + static_cast<long>(i) * per_interval;
      for (const auto& [r, c] : interval_jacobian_entries_) *out++ = worker.interval_jacobian(r, c);
    }
    chunk_ok_[k] = true;
  });
  if (!allChunksOk()) return false;
  double* out = values + static_cast<long>(numIntervals()) * per_interval;
  for (const LinearKnotConstraint* bc : {&problem_.initial, &problem_.final})
    for (int r = 0; r < bc->rows(); ++r)
      for (int c = 0; c < nx_; ++c)
        if (bc->A(r, c) != 0.0) *out++ = bc->A(r, c);
  if (num_steps_ > 1)
    for (int i = 0; i < num_steps_; ++i) *out++ = 1.0;
  return terms_->jacobian(z, out);
}

void PhaseCollocation::addTrapezoidCostHessian(int i, double sigma, double h, Eigen::Ref<Eigen::MatrixXd> block,
                                                double* cost_weights) {
  // sigma h/2 (l_first + l_last) (3.10): l's Hessian at both knots, h times their gradients.
  const int first = firstNode(i), last = first + s_ - 1, ch = defect_->jacobianCols() - 1;
  for (const auto& [node, slot] : {std::pair{first, 0}, std::pair{last, s_ - 1}}) {
    const int col = slot * stride();
    cost_weights[slot] += 0.5 * sigma * h;
    block.row(ch).segment(col, stride()) += (0.5 * sigma) * node_cost_grad_[node].transpose();
    block.col(ch).segment(col, stride()) += (0.5 * sigma) * node_cost_grad_[node];
  }
}

bool PhaseCollocation::addIntervalHessian(const double* z, int i, double sigma, const double* lambda,
                                            Worker& worker) {
  const int first = firstNode(i);
  const double h = step(z, i);
  Eigen::MatrixXd& block = hess_block_[i];
  block.setZero();
  Eigen::VectorXd* weights = &slot_weight_[i * s_];
  double* cost_weights = &slot_cost_weight_[i * s_];
  for (int j = 0; j < s_; ++j) {
    weights[j].setZero();
    cost_weights[j] = 0.0;
  }
  const int rows = defect_->rows();
  if (!worker.defect->addDefectHessian(z + nodeOffset(first), params(z), h, &node_[first], lambda + i * rows,
                                       block, weights))
    return false;
  // A constant l (minimum time) integrates to h times a constant: no second derivatives.
  if (!problem_.running_cost || sigma == 0.0 || cost_constant_) return true;
  if (options_.quadrature == CostQuadrature::kCollocation)
    worker.defect->addRunningCostHessian(*problem_.running_cost, z + nodeOffset(first), h, &node_[first],
                                         &node_cost_grad_[first], sigma, block, weights, cost_weights);
  else
    addTrapezoidCostHessian(i, sigma, h, block, cost_weights);
  return true;
}

void PhaseCollocation::gatherNodeWeights(int n) {
  // A knot is the last node of the interval before it and the first of its own: slots summed
  // in that order, whichever threads filled them.
  node_weight_[n].setZero();
  node_cost_weight_[n] = 0.0;
  const int i = n / (s_ - 1), j = n % (s_ - 1);
  if (j == 0 && i > 0) {
    node_weight_[n] += slot_weight_[(i - 1) * s_ + s_ - 1];
    node_cost_weight_[n] += slot_cost_weight_[(i - 1) * s_ + s_ - 1];
  }
  if (i < numIntervals()) {
    node_weight_[n] += slot_weight_[i * s_ + j];
    node_cost_weight_[n] += slot_cost_weight_[i * s_ + j];
  }
}

void PhaseCollocation::addNodeHessian(const double* z, int n, Worker& worker) {
  // Node n joins the block of the interval it starts (the last knot: the last interval's).
  const int i = std::min(n / (s_ - 1), numIntervals() - 1);
  const int at = (n - firstNode(i)) * stride(), w = s_ * stride(), sx = stride();
  Eigen::MatrixXd& block = hess_block_[i];
  const double* x = z + nodeOffset(n);
  if (!node_weight_[n].isZero(0.0)) {
    Eigen::MatrixXd& node_hessian = worker.node_hessian;
    plant_->dynamicsHessian(x, x + nx_, params(z), node_weight_[n].data(), node_hessian);
    block.block(at, at, sx, sx) += node_hessian.topLeftCorner(sx, sx);
    block.block(w, at, np_, sx) += node_hessian.bottomLeftCorner(np_, sx);
    block.block(at, w, sx, np_) += node_hessian.topRightCorner(sx, np_);
    block.block(w, w, np_, np_) += node_hessian.bottomRightCorner(np_, np_);
  }
  if (node_cost_weight_[n] != 0.0 && cost_curved_) {
    problem_.running_cost->hessian(x, x + nx_, worker.cost_hessian);
    block.block(at, at, sx, sx) += node_cost_weight_[n] * worker.cost_hessian;
  }
}

bool PhaseCollocation::hessianValues(const double* z, double sigma, const double* lambda, double* values) {
  if (!with_hessian_) return false;
  if (!updateNodes(z, true)) return false;
  // Each interval's own terms, the weights of its nodes' terms in its own slots ...
  pool_->run(numIntervals(), [&](int begin, int end, int k) {
    chunk_ok_[k] = false;
    for (int i = begin; i < end; ++i)
      if (!addIntervalHessian(z, i, sigma, lambda, workers_[k])) return;
    chunk_ok_[k] = true;
  });
  if (!allChunksOk()) return false;
  // ... then each node's, into the block of the interval it starts (each block written by
  // one thread, its nodes in time order). With a mesh, h_i = c_i h: then the step's row and
  // column by c_i (its diagonal by c_i^2); the final cost's states are neither.
  pool_->run(numIntervals(), [&](int begin, int end, int k) {
    for (int i = begin; i < end; ++i) {
      const int last = i + 1 == numIntervals() ? firstNode(i) + s_ : firstNode(i) + s_ - 1;
      for (int n = firstNode(i); n < last; ++n) {
        gatherNodeWeights(n);
        addNodeHessian(z, n, workers_[k]);
      }
      if (stepFactor(i) == 1.0) continue;
      hess_block_[i].bottomRows<1>() *= stepFactor(i);
      hess_block_[i].rightCols<1>() *= stepFactor(i);
    }
  });
  if (problem_.final_cost && sigma != 0.0) {
    problem_.final_cost->hessian(z + knotOffset(knots_ - 1), final_hessian_);
    const int at = (s_ - 1) * stride();
    hess_block_.back().block(at, at, nx_, nx_) += sigma * final_hessian_;
  }
  // The lower triangles, each entry summed over the intervals that share it in their order;
  // the terms' own entries start at 0.
  pool_->run(static_cast<int>(hess_rows_.size()), [&](int begin, int end, int) {
    for (int e = begin; e < end; ++e) {
      double sum = 0.0;
      for (int s = hess_source_start_[e]; s < hess_source_start_[e + 1]; ++s)
        sum += hess_block_[hess_sources_[s].first].data()[hess_sources_[s].second];
      values[e] = sum;
    }
  });
  if (!terms_->addHessian(z, sigma, lambda, values)) return false;
  return std::all_of(values, values + hess_rows_.size(), [](double v) { return std::isfinite(v); });
}

double PhaseCollocation::maxDefect(const double* z) {
  Eigen::VectorXd g(num_cons_);
  if (!constraints(z, g.data())) return std::numeric_limits<double>::infinity();
  double largest = 0.0;
  for (int r = 0; r < defect_rows_; ++r)
    if (isDefectRow(r)) largest = std::max(largest, std::abs(g(r)));
  return largest;
}

Eigen::VectorXd PhaseCollocation::pack(const Trajectory& traj) const {
  const int nx = base_nx_, np = original_.plant->numParams();
  if (traj.numKnots() != nodes_ || traj.x.rows() != nodes_ || traj.x.cols() != nx ||
      traj.u.rows() != nodes_ || traj.u.cols() != nu_ || traj.p.size() != np)
    throw std::invalid_argument("problem '" + original_.name + "': trajectory has the wrong shape for " +
                                std::to_string(knots_) + " knots (" + std::to_string(nodes_) + " nodes)");
  Eigen::VectorXd z(num_vars_);
  const bool augmented = options_.formulation == ParamFormulation::kAugmented;
  for (int n = 0; n < nodes_; ++n) {
    z.segment(nodeOffset(n), nx) = traj.x.row(n).transpose();
    if (augmented) z.segment(nodeOffset(n) + nx, np) = traj.p;
    z.segment(nodeOffset(n) + nx_, nu_) = traj.u.row(n).transpose();
  }
  if (!augmented) z.segment(paramOffset(), np_) = traj.p;
  if (num_steps_ > 1)
    for (int i = 0; i < num_steps_; ++i) z(stepOffset() + i) = traj.t(firstNode(i + 1)) - traj.t(firstNode(i));
  else
    z(stepOffset()) = traj.duration() / std::accumulate(step_scale_.begin(), step_scale_.end(), 0.0);
  return z;
}

Eigen::VectorXd PhaseCollocation::packResampled(const Trajectory& traj) const {
  if (traj.numKnots() < 2 || traj.x.rows() != traj.numKnots() || traj.u.rows() != traj.numKnots())
    throw std::invalid_argument("problem '" + original_.name + "': a trajectory to resample needs at least 2 rows");
  // Node times on this mesh (CollocationOptions::mesh, or equal steps) over its duration.
  const double t0 = traj.t(0), T = traj.duration();
  Eigen::VectorXd times(nodes_);
  for (int i = 0; i < numIntervals(); ++i)
    for (int j = 0; j < s_; ++j)
      times(firstNode(i) + j) = options_.mesh.empty()
                                    ? t0 + T * (i + defect_->nodes()(j)) / numIntervals()
                                    : t0 + T * (options_.mesh[i] + defect_->nodes()(j) * (options_.mesh[i + 1] -
                                                                                         options_.mesh[i]));
  return pack(resample(traj, times));
}

Eigen::VectorXd PhaseCollocation::initialPoint() const {
  if (warm_start_.size() == num_vars_) return warm_start_;
  const Trajectory guess = original_.initial_guess(knots_);
  return guess.numKnots() == nodes_ ? pack(guess) : packResampled(guess);
}

Trajectory PhaseCollocation::trajectory(const double* z) const {
  const int np = original_.plant->numParams();
  Trajectory traj;
  traj.t.setZero(nodes_);
  traj.x.resize(nodes_, base_nx_);
  traj.u.resize(nodes_, nu_);
  traj.p.setZero(np);
  double t0 = 0.0;
  for (int i = 0; i < numIntervals(); ++i) {
    for (int j = 1; j < s_; ++j) traj.t(firstNode(i) + j) = t0 + defect_->nodes()(j) * step(z, i);
    t0 += step(z, i);
    traj.t(firstNode(i + 1)) = t0;  // exactly the sum of the steps
  }
  for (int n = 0; n < nodes_; ++n) {
    traj.x.row(n) = Eigen::Map<const Eigen::VectorXd>(z + nodeOffset(n), base_nx_).transpose();
    traj.u.row(n) = Eigen::Map<const Eigen::VectorXd>(z + nodeOffset(n) + nx_, nu_).transpose();
    if (options_.formulation == ParamFormulation::kAugmented)
      traj.p += Eigen::Map<const Eigen::VectorXd>(z + nodeOffset(n) + base_nx_, np) / nodes_;
  }
  if (options_.formulation == ParamFormulation::kShared)
    traj.p = Eigen::Map<const Eigen::VectorXd>(z + paramOffset(), np);
  return traj;
}

std::vector<int> PhaseCollocation::parameterColumns(int j) const {
  if (options_.formulation == ParamFormulation::kShared) return {paramOffset() + j};
  std::vector<int> columns;
  for (int n = 0; n < nodes_; ++n) columns.push_back(nodeOffset(n) + base_nx_ + j);
  return columns;
}

Eigen::VectorXd PhaseCollocation::paramSpread(const double* z) const {
  const int np = original_.plant->numParams();
  Eigen::VectorXd spread = Eigen::VectorXd::Zero(np);
  if (options_.formulation == ParamFormulation::kShared) return spread;
  for (int j = 0; j < np; ++j) {
    double lo = z[nodeOffset(0) + base_nx_ + j], hi = lo;
    for (int n = 1; n < nodes_; ++n) {
      lo = std::min(lo, z[nodeOffset(n) + base_nx_ + j]);
      hi = std::max(hi, z[nodeOffset(n) + base_nx_ + j]);
    }
    spread(j) = hi - lo;
  }
  return spread;
}

namespace {

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g s", t);
  return buf;
}

// "q_y = -3.14159" for a unit row, else "row r of A x = b".
std::string conditionLabel(const LinearKnotConstraint& bc, int r, const std::vector<std::string>& names) {
  int hits = 0, at = 0;
  for (int c = 0; c < bc.A.cols(); ++c)
    if (bc.A(r, c) != 0.0) ++hits, at = c;
  char buf[64];
  if (hits == 1 && bc.A(r, at) == 1.0) {
    std::snprintf(buf, sizeof buf, " = %.6g", bc.b(r));
    return names[at] + buf;
  }
  return "row " + std::to_string(r) + " of A x = b";
}

}  // namespace

std::string PhaseCollocation::constraintLabel(int row, const double* z) const {
  const std::vector<std::string> states = plant_->stateNames();
  if (row < defect_rows_) {
    const int rows = defect_->rows(), i = row / rows, block = (row % rows) / nx_, state = row % nx_;
    double t0 = 0.0;
    for (int k = 0; k < i; ++k) t0 += step(z, k);
    const std::string interval =
        ", interval " + std::to_string(i) + " (t = " + seconds(t0) + " to " + seconds(t0 + step(z, i)) + ")";
    const int terms = defect_->midpointConstraintRows(), local = row % rows;
    if (local >= rows - terms) {
      const auto [c, output] = midpointConstraint(local - (rows - terms));
      char buf[96];
      std::snprintf(buf, sizeof buf, " within [%.6g, %.6g]", c->lower(output), c->upper(output));
      return "path constraint " + c->name + (c->function->numOutputs() > 1 ? "[" + std::to_string(output) + "]" : "") +
             " at the midpoint of" + interval.substr(1) + buf;
    }
    if (!isDefectRow(row)) return "midpoint state " + states[state] + interval;
    std::string label = "defect of " + states[state] + interval;
    if (rows - defect_->boundRows() > nx_) label += ", node " + std::to_string(block + 1) + " of " + std::to_string(s_ - 1);
    return label;
  }
  row -= defect_rows_;
  if (row < initial_rows_) return "initial condition " + conditionLabel(problem_.initial, row, states);
  row -= initial_rows_;
  if (row < final_rows_) return "final condition " + conditionLabel(problem_.final, row, states);
  if (row + defect_rows_ + initial_rows_ >= term_row0_) {
    const TermRow t = termRow(row + defect_rows_ + initial_rows_);
    std::string label = std::string(t.kind) + " constraint " + t.constraint->name;
    if (t.constraint->function->numOutputs() > 1) label += "[" + std::to_string(t.output) + "]";
    if (t.node >= 0) {
      const std::string at = variableLabel(nodeOffset(t.node), z);  // "<state> at node n (t = ...)"
      label += at.substr(at.find(" at node"));
    }
    char buf[96];
    std::snprintf(buf, sizeof buf, " within [%.6g, %.6g]", t.constraint->lower(t.output), t.constraint->upper(t.output));
    return label + buf;
  }
  return "duration t_f within [" + seconds(problem_.min_duration) + ", " + seconds(problem_.max_duration) + "]";
}

std::string PhaseCollocation::variableLabel(int index, const double* z) const {
  if (index >= stepOffset()) return num_steps_ > 1 ? "step " + std::to_string(index - stepOffset()) : "step h";
  if (index >= paramOffset()) return plant_->paramNames()[index - paramOffset()];
  const int n = index / stride(), c = index % stride();
  double t = 0.0;
  for (int i = 0; i < n / (s_ - 1); ++i) t += step(z, i);
  if (n % (s_ - 1)) t += defect_->nodes()(n % (s_ - 1)) * step(z, n / (s_ - 1));
  const std::string name = c < nx_ ? plant_->stateNames()[c] : plant_->inputNames()[c - nx_];
  return name + " at node " + std::to_string(n) + " (t = " + seconds(t) + ")";
}

std::string PhaseCollocation::firstNonFinite(const double* z) const {
  for (int i = paramOffset(); i < num_vars_; ++i)
    if (!std::isfinite(z[i])) return variableLabel(i, z);
  Eigen::VectorXd f(nx_);
  const std::vector<std::string> states = plant_->stateNames();
  for (int n = 0; n < nodes_; ++n) {
    for (int c = 0; c < stride(); ++c)
      if (!std::isfinite(z[nodeOffset(n) + c])) return variableLabel(nodeOffset(n) + c, z);
    plant_->dynamics(z + nodeOffset(n), z + nodeOffset(n) + nx_, params(z), f.data());
    for (int j = 0; j < nx_; ++j)
      if (!std::isfinite(f(j))) {
        const std::string at = variableLabel(nodeOffset(n), z);  // "<state> at node n (t = ...)"
        return "f(" + states[j] + ")" + at.substr(at.find(" at node"));
      }
  }
  return "";
}

}  // namespace coopt
