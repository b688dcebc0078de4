// DesignCollocation's sparsity patterns: which entries of each interval's Jacobian and
// Hessian blocks can be non-zero. Dense blocks are always right, but most plants leave many
// entries structurally zero (the bat's trunk position enters no second derivative: 42 % of
// the Hessian's entries, and 21 % of the Jacobian's), and every stored zero costs the linear
// solver time at each factorisation.
#include <cmath>
#include <random>
#include <unordered_map>

#include "coopt/design_collocation.h"

namespace coopt {
namespace {

// A point of [lo, hi] away from its ends, or within 1 of a finite end, or in [-1, 1].
double somewhereWithin(double lo, double hi, std::mt19937& rng) {
  const double t = std::uniform_real_distribution<double>(0.1, 0.9)(rng);
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) return lo + t * (hi - lo);
  if (has_lo) return lo + t;
  if (has_hi) return hi - t;
  return 2.0 * t - 1.0;
}

}  // namespace

void DesignCollocation::buildHessianPattern(const std::vector<Eigen::MatrixXd>& keep) {
  // Interval i's block has the columns [its nodes | p | its step], ascending in z, so its
  // lower triangle (r >= c) is also the lower triangle of the NLP's Hessian. Neighbours
  // share a knot, p and (with equal steps) the step: each shared pair is one entry.
  const int cols = defect_->jacobianCols(), w = s_ * stride();
  std::unordered_map<long long, int> index;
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
}

// The structural non-zeros: every entry of an interval Jacobian (in any interval) and of
// each interval's Hessian block that is non-zero at a pseudo-random point within the
// bounds, with random multipliers and sigma = 1. An entry that is not structurally zero
// vanishes at a random point only by exact cancellation; a branch in a plant that switches
// a dependence on elsewhere would be missed (the same caveat as active_arguments.h). One
// point costs one Hessian and one Jacobian evaluation at set-up (4 ms of the bat's 8 ms at
// 81 knots). When no point tried gives finite values, both patterns stay dense.
std::vector<Eigen::MatrixXd> DesignCollocation::findStructuralZeros() {
  Eigen::VectorXd lo(num_vars_), hi(num_vars_), z(num_vars_), lambda(num_cons_);
  variableBounds(lo, hi);
  std::vector<double> values(hess_rows_.size());
  std::mt19937 rng(20261215);
  std::normal_distribution<double> normal;
  for (int attempt = 0; attempt < 6; ++attempt) {
    for (int k = 0; k < num_vars_; ++k) z(k) = somewhereWithin(lo(k), hi(k), rng);
    for (int r = 0; r < num_cons_; ++r) lambda(r) = normal(rng);
    if (!hessianValues(z.data(), 1.0, lambda.data(), values.data())) continue;
    Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(defect_->rows(), defect_->jacobianCols());
    bool finite = true;
    for (int i = 0; i < numIntervals() && finite; ++i) {
      finite = defect_->evaluate(z.data() + nodeOffset(firstNode(i)), params(z.data()), step(z.data(), i),
                                 &node_[firstNode(i)], interval_defect_, &interval_jacobian_) &&
               interval_jacobian_.allFinite();
      jacobian += interval_jacobian_.cwiseAbs();
    }
    if (!finite) continue;
    cached_z_.clear();  // the point is no iterate: evaluate the first one afresh
    interval_jacobian_entries_.clear();
    for (int r = 0; r < jacobian.rows(); ++r)
      for (int c = 0; c < jacobian.cols(); ++c)
        if (jacobian(r, c) != 0.0) interval_jacobian_entries_.emplace_back(r, c);
    return hess_block_;  // each interval's Hessian at z: its non-zeros are the ones to keep
  }
  cached_z_.clear();
  return {};
}

}  // namespace coopt
