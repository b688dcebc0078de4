// PhaseCollocation's rows and columns placed on its mesh (coopt/multiplier_places.h): what
// carries a solution's multipliers to another mesh.
#include "coopt/phase_collocation.h"
#include "coopt/multiplier_places.h"

namespace coopt {

MultiplierPlaces PhaseCollocation::multiplierPlaces() const {
  using Kind = MultiplierPlace::Kind;
  const int intervals = numIntervals();
  // Knot k at fraction m_k of the duration (the nominal mesh, also with free steps).
  const auto knot = [&](int k) { return options_.mesh.empty() ? static_cast<double>(k) / intervals : options_.mesh[k]; };
  const auto length = [&](int i) { return knot(i + 1) - knot(i); };
  MultiplierPlaces places;
  places.variables.reserve(num_vars_);
  int fixed_variables = 0;
  for (int n = 0; n < nodes_; ++n) {
    const int i = std::min(n / (s_ - 1), intervals - 1), j = n - firstNode(i);
    const double tau = knot(i) + defect_->nodes()(j) * length(i);
    double width = length(i);
    if (j == 0 && i > 0) width = 0.5 * (length(i - 1) + length(i));  // a knot between two intervals
    for (int e = 0; e < stride(); ++e) places.variables.push_back({Kind::kNode, e, tau, width});
  }
  for (int k = 0; k < np_; ++k) places.variables.push_back({Kind::kFixed, fixed_variables++, 0.0, 0.0});
  if (num_steps_ > 1)
    for (int i = 0; i < num_steps_; ++i) places.variables.push_back({Kind::kInterval, 0, knot(i) + 0.5 * length(i), 0.0});
  else
    places.variables.push_back({Kind::kFixed, fixed_variables++, 0.0, 0.0});

  places.constraints.reserve(num_cons_);
  const int rows = defect_->rows();
  for (int i = 0; i < intervals; ++i)
    for (int r = 0; r < rows; ++r) places.constraints.push_back({Kind::kInterval, r, knot(i) + 0.5 * length(i), 0.0});
  int fixed_rows = 0, last_node = -1, at_node = 0;
  for (int row = defect_rows_; row < num_cons_; ++row) {
    const bool term = row >= term_row0_;
    const int node = term ? term_rows_[row - term_row0_].node : -1;
    if (node < 0) {
      places.constraints.push_back({Kind::kFixed, fixed_rows++, 0.0, 0.0});
      continue;
    }
    at_node = node == last_node ? at_node + 1 : 0;  // the node's k-th path row
    last_node = node;
    const MultiplierPlace& where = places.variables[nodeOffset(node)];
    places.constraints.push_back({Kind::kNode, at_node, where.tau, where.width});
  }
  return places;
}

}  // namespace coopt
