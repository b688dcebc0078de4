// Trajectories of the mass on a rail known in closed form, sampled at a transcription's
// nodes, for the verification and residual tests.
#pragma once

#include <memory>

#include "coopt/collocated_trajectory.h"
#include "core/test_plants.h"

namespace coopt::testing {

inline std::shared_ptr<const Plant> railPlant() { return std::make_shared<AutoDiffPlant<MassOnRail>>(); }

/// q = t^2 - t^3 / 3 under the force u = m (2 - 2 t) over [0, 1.5], on `intervals` equal
/// intervals with the transcription's nodes.
inline Trajectory exactCubic(Transcription transcription, int intervals, double mass) {
  const Eigen::VectorXd tau = makeIntervalDefect(transcription, *railPlant())->nodes();
  const int per = static_cast<int>(tau.size()) - 1, rows = intervals * per + 1;
  const double h = 1.5 / intervals;
  Trajectory tr;
  tr.t.resize(rows);
  tr.x.resize(rows, 2);
  tr.u.resize(rows, 1);
  for (int n = 0; n < rows; ++n) {
    const double t = n == rows - 1 ? 1.5 : h * (n / per + tau(n % per));
    tr.t(n) = t;
    tr.x(n, 0) = t * t - t * t * t / 3;
    tr.x(n, 1) = 2 * t - t * t;
    tr.u(n, 0) = mass * (2 - 2 * t);
  }
  tr.p = Eigen::VectorXd::Constant(1, mass);
  return tr;
}

}  // namespace coopt::testing
