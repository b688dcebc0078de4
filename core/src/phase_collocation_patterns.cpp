// PhaseCollocation's sparsity patterns: which entries of each interval's Jacobian and
// Hessian blocks can be non-zero. Dense blocks are always right, but most plants leave many
// entries structurally zero (the bat's trunk position enters no second derivative: 42 % of
// the Hessian's entries, and 21 % of the Jacobian's), and every stored zero costs the linear
// solver time at each factorisation.
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <unordered_map>

#include "coopt/phase_collocation.h"
#include "generic_stand_ins.h"
#include "term_rows.h"

namespace coopt {

void PhaseCollocation::buildHessianPattern(const std::vector<Eigen::MatrixXd>& keep) {
  // Interval i's block has the columns [its nodes | p | its step], ascending in z, so its
  // lower triangle (r >= c) is also the lower triangle of the NLP's Hessian. Neighbours
  // share a knot, p and (with equal steps) the step: each shared pair is one entry.
  const int cols = defect_->jacobianCols(), w = s_ * stride();
  std::unordered_map<long long, int> index;
  index.reserve(static_cast<size_t>(numIntervals()) * cols * (cols + 1) / 2);
  hess_rows_.clear();
  hess_cols_.clear();
  hess_index_.assign(numIntervals(), {});
  for (int i = 0; i < numIntervals(); ++i) {
    const auto global = [&](int c) {
      return c < w ? nodeOffset(firstNode(i)) + c : c < w + np_ ? paramOffset() + c - w : stepColumn(i);
    };
    hess_index_[i].reserve(cols * (cols + 1) / 2);
    for (int r = 0; r < cols; ++r)
      for (int c = 0; c <= r; ++c) {
        if (!keep.empty() && keep[i](r, c) == 0.0) {
          hess_index_[i].push_back(-1);
          continue;
        }
        const long long key = static_cast<long long>(global(r)) * num_vars_ + global(c);
        const auto [it, added] = index.emplace(key, static_cast<int>(hess_rows_.size()));
        if (added) {
          hess_rows_.push_back(global(r));
          hess_cols_.push_back(global(c));
        }
        hess_index_[i].push_back(it->second);
      }
  }
  // The problem language's terms couple what the intervals do not (x_0 with x_N, p with
  // t_f): their entries join the same list, shared where an interval has one already.
  terms_->hessianPattern([&](int r, int c) {
    const long long key = static_cast<long long>(r) * num_vars_ + c;
    const auto [it, added] = index.emplace(key, static_cast<int>(hess_rows_.size()));
    if (added) {
      hess_rows_.push_back(r);
      hess_cols_.push_back(c);
    }
    return it->second;
  });
  // Each entry's sources, counted then placed (a counting sort keeps the interval order).
  hess_source_start_.assign(hess_rows_.size() + 1, 0);
  for (const std::vector<int>& entries : hess_index_)
    for (const int e : entries)
      if (e >= 0) ++hess_source_start_[e + 1];
  for (std::size_t e = 0; e + 1 < hess_source_start_.size(); ++e) hess_source_start_[e + 1] += hess_source_start_[e];
  hess_sources_.resize(hess_source_start_.back());
  std::vector<int> next(hess_source_start_.begin(), hess_source_start_.end() - 1);
  for (int i = 0; i < numIntervals(); ++i) {
    const int* e = hess_index_[i].data();
    for (int r = 0; r < cols; ++r)
      for (int c = 0; c <= r; ++c, ++e)
        if (*e >= 0) hess_sources_[next[*e]++] = {i, c * cols + r};
  }
}

// The structural non-zeros, from patterns proven for every point (Plant::dynamicsPattern
// and the costs' pattern(), traced from their templated code: dependency_tracer.h), never
// from values at a sample point, where a branch switched off would hide an entry. The
// transcription's chain rule is composed by running it on stand-ins with those patterns and
// generic values (generic_stand_ins.h says why that is exact): a PhaseCollocation over the
// same problem with GenericPlant and generic costs, at two independent generic points with
// generic multipliers, the union of the blocks' non-zeros kept. The stand-ins ignore the
// bounds, so nothing here depends on where in them the solve will go.
// What the stand-in's analysis found: the union of each interval block's non-zeros over the
// two generic points, or dense (a transcription the stand-ins could not evaluate).
struct PhaseCollocation::StandInPatterns {
  bool dense = false;
  std::vector<Eigen::MatrixXd> hessian;  // per interval, jacobianCols() square
  Eigen::MatrixXd jacobian;              // the stand-in's rows() x jacobianCols()
};

namespace {

void appendMask(std::string& key, const DerivativePattern::Mask& mask) {
  key += std::to_string(mask.rows()) + "x" + std::to_string(mask.cols()) + ":";
  for (Eigen::Index k = 0; k < mask.size(); ++k) key += mask(k) ? '1' : '0';
  key += ';';
}

// Everything the analysis depends on: the sizes and proven patterns of the plant and the
// costs (the stand-ins are built from nothing else) and the transcription's options.
// The sizes of the NLP enter too: they set how many generic numbers each point draws.
std::string standInKey(const TrajectoryProblem& original, const CollocationOptions& o, int variables, int constraints) {
  const Plant& plant = *original.plant;
  std::string key = std::to_string(plant.numStates()) + "," + std::to_string(plant.numInputs()) + "," +
                    std::to_string(plant.numParams()) + "," + std::to_string(variables) + "," +
                    std::to_string(constraints) + ";";
  const auto appendPattern = [&key](const DerivativePattern& pattern) {
    appendMask(key, pattern.jacobian);
    appendMask(key, pattern.hessian);
  };
  appendPattern(plant.dynamicsPattern());
  if (original.running_cost) appendPattern(original.running_cost->pattern());
  else key += "no running cost;";
  if (original.final_cost) appendPattern(original.final_cost->pattern());
  else key += "no final cost;";
  key += std::to_string(o.knots) + "," + std::to_string(static_cast<int>(o.formulation)) + "," +
         std::to_string(static_cast<int>(o.time_steps)) + "," + std::to_string(static_cast<int>(o.transcription)) + "," +
         std::to_string(static_cast<int>(o.quadrature)) + "," + std::to_string(o.bound_midpoints) + ";";
  char number[32];
  for (double t : o.mesh) {
    std::snprintf(number, sizeof number, "%a,", t);
    key += number;
  }
  return key;
}

// The analyses done so far in this process, by key: a study builds the same NLP for every
// point, and the analysis is most of its set-up (the bat: two Hessians of a stand-in NLP).
// A few are kept; the cache is emptied when full rather than tracking use.
template <typename Patterns>
class KeyedCache {
 public:
  std::shared_ptr<const Patterns> find(const std::string& key) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    return it == entries_.end() ? nullptr : it->second;
  }
  void add(const std::string& key, std::shared_ptr<const Patterns> patterns) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() >= kEntries) entries_.clear();
    entries_.emplace(key, std::move(patterns));
  }

 private:
  static constexpr size_t kEntries = 16;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const Patterns>> entries_;
};

}  // namespace

std::shared_ptr<const PhaseCollocation::StandInPatterns> PhaseCollocation::analyseStandIn() const {
  TrajectoryProblem generic = original_;
  // The terms' patterns are traced on their own (TermRows): the stand-in goes without them.
  generic.path_constraints.clear();
  generic.boundary_constraints.clear();
  generic.design_constraints.clear();
  generic.mayer_terms.clear();
  generic.plant = std::make_shared<detail::GenericPlant>(*original_.plant);
  if (original_.running_cost) generic.running_cost = std::make_shared<detail::GenericRunningCost>(*original_.running_cost);
  if (original_.final_cost) generic.final_cost = std::make_shared<detail::GenericFinalCost>(*original_.final_cost);
  PhaseCollocation stand_in(generic, options_, PatternsLater());
  stand_in.buildHessianPattern({});  // dense: every block entry is evaluated

  auto out = std::make_shared<StandInPatterns>();
  const int rows = stand_in.defect_->rows(), cols = defect_->jacobianCols();
  out->hessian.assign(numIntervals(), Eigen::MatrixXd::Zero(cols, cols));
  out->jacobian = Eigen::MatrixXd::Zero(rows, cols);
  // As many generic numbers as this NLP has variables and constraints (the stand-in has
  // fewer constraints: no terms), so each point is the same whatever is cached.
  const int n = num_vars_, m = num_cons_;
  std::vector<double> values(stand_in.hess_rows_.size());
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> magnitude(1.0, 2.0);
  const auto generic_number = [&] { return (rng() % 2 == 0 ? 1.0 : -1.0) * magnitude(rng); };
  Eigen::VectorXd z(n), lambda(m);
  for (int point = 0; point < 2; ++point) {
    for (int k = 0; k < n; ++k) z(k) = generic_number();
    for (int k = 0; k < num_steps_; ++k) z(stand_in.stepOffset() + k) = magnitude(rng);  // steps are positive
    for (int r = 0; r < m; ++r) lambda(r) = generic_number();
    // The stand-ins' values are finite by construction; a transcription that still fails
    // gets both patterns dense, which is always right.
    out->dense = !stand_in.hessianValues(z.data(), 1.0, lambda.data(), values.data());
    for (int i = 0; i < numIntervals() && !out->dense; ++i) {
      out->hessian[i] += stand_in.hess_block_[i].cwiseAbs();
      const double* w = z.data() + stand_in.nodeOffset(stand_in.firstNode(i));
      out->dense = !stand_in.defect_->evaluate(w, stand_in.params(z.data()), stand_in.step(z.data(), i),
                                               &stand_in.node_[stand_in.firstNode(i)], stand_in.interval_defect_,
                                               &stand_in.interval_jacobian_) ||
                   !stand_in.interval_jacobian_.allFinite();
      if (!out->dense) out->jacobian.topRows(rows) += stand_in.interval_jacobian_.cwiseAbs();
    }
    if (out->dense) break;
  }
  return out;
}

void PhaseCollocation::derivePatterns() {
  const std::string key = standInKey(original_, options_, num_vars_, num_cons_);
  static KeyedCache<StandInPatterns> cache;  // thread-safe: it locks
  std::shared_ptr<const StandInPatterns> found = cache.find(key);
  if (!found) {
    found = analyseStandIn();
    cache.add(key, found);
  }
  if (found->dense) {  // interval_jacobian_entries_ is dense until replaced
    if (with_hessian_) buildHessianPattern({});
    buildJacobianPattern();
    return;
  }
  const int rows = defect_->rows(), cols = defect_->jacobianCols();
  std::vector<Eigen::MatrixXd> hessian = found->hessian;
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(rows, cols);
  jacobian.topRows(found->jacobian.rows()) = found->jacobian;
  // Path constraints at the Hermite-Simpson midpoints are not in the stand-in: their rows
  // couple the whole interval through c (3.7), so they and the Hessian blocks stay dense.
  if (defect_->midpointConstraintRows() > 0) {
    jacobian.bottomRows(defect_->midpointConstraintRows()).setOnes();
    for (Eigen::MatrixXd& h : hessian) h.setOnes();
  }
  interval_jacobian_entries_.clear();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (jacobian(r, c) != 0.0) interval_jacobian_entries_.emplace_back(r, c);
  if (with_hessian_) buildHessianPattern(hessian);
  buildJacobianPattern();
}

}  // namespace coopt
