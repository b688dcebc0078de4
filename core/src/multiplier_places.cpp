#include "coopt/multiplier_places.h"

#include <algorithm>
#include <map>
#include <utility>

namespace coopt {
namespace {

using Kind = MultiplierPlace::Kind;

// One (kind, entry)'s places of the source, in time order: tau, value, width.
struct Series {
  std::vector<double> tau, value, width;
};

// What the series carries to `to`: an interval's value, or a node's density (value / width)
// times to's width; linear in tau between the places around it, constant beyond the ends.
// At a place's own tau and width, its own value to the bit.
double interpolate(const Series& s, const MultiplierPlace& to) {
  const bool node = to.kind == MultiplierPlace::Kind::kNode;
  const auto carried = [&](std::size_t k) {
    if (!node || s.width[k] == to.width) return s.value[k];
    return s.value[k] / s.width[k] * to.width;
  };
  const auto it = std::lower_bound(s.tau.begin(), s.tau.end(), to.tau);
  if (it == s.tau.begin()) return carried(0);
  if (it == s.tau.end()) return carried(s.tau.size() - 1);
  const std::size_t k = static_cast<std::size_t>(it - s.tau.begin());
  if (*it == to.tau) return carried(k);
  const double t = (to.tau - s.tau[k - 1]) / (s.tau[k] - s.tau[k - 1]);
  if (!node) return (1.0 - t) * s.value[k - 1] + t * s.value[k];
  return ((1.0 - t) * s.value[k - 1] / s.width[k - 1] + t * s.value[k] / s.width[k]) * to.width;
}

// values (one per place of `from`) carried to the places of `to`; false if one cannot be.
bool carry(const std::vector<MultiplierPlace>& from, const Eigen::VectorXd& values,
           const std::vector<MultiplierPlace>& to, Eigen::VectorXd& out) {
  std::map<std::pair<Kind, int>, Series> series;
  std::vector<double> fixed;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const MultiplierPlace& p = from[i];
    if (p.kind == Kind::kFixed) {
      fixed.push_back(values(static_cast<Eigen::Index>(i)));
      continue;
    }
    Series& s = series[{p.kind, p.entry}];
    if (!s.tau.empty() && !(p.tau > s.tau.back())) return false;  // places must advance in time
    if (p.kind == Kind::kNode && !(p.width > 0.0)) return false;
    s.tau.push_back(p.tau);
    s.value.push_back(values(static_cast<Eigen::Index>(i)));
    s.width.push_back(p.width);
  }
  out.resize(static_cast<Eigen::Index>(to.size()));
  std::size_t next_fixed = 0;
  for (std::size_t i = 0; i < to.size(); ++i) {
    const MultiplierPlace& p = to[i];
    double& v = out(static_cast<Eigen::Index>(i));
    if (p.kind == Kind::kFixed) {
      if (next_fixed == fixed.size()) return false;
      v = fixed[next_fixed++];
      continue;
    }
    const auto s = series.find({p.kind, p.entry});
    if (s == series.end()) return false;
    v = interpolate(s->second, p);
  }
  return next_fixed == fixed.size();
}

}  // namespace

std::optional<NlpMultipliers> mapMultipliers(const MultiplierPlaces& from, const NlpMultipliers& values,
                                             const MultiplierPlaces& to) {
  if (!values.fits(static_cast<int>(from.variables.size()), static_cast<int>(from.constraints.size())))
    return std::nullopt;
  NlpMultipliers mapped;
  if (!carry(from.constraints, values.constraints, to.constraints, mapped.constraints) ||
      !carry(from.variables, values.lower, to.variables, mapped.lower) ||
      !carry(from.variables, values.upper, to.variables, mapped.upper))
    return std::nullopt;
  return mapped;
}

}  // namespace coopt
