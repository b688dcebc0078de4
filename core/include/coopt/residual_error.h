// coopt/residual_error.h: the error estimate written after every solve, per interval (the
// integrated residual OptimTraj reports). The defects vanish only at the collocation
// points; between them the transcription's polynomial x(t), with its input u(t), misses
// the dynamics by r(t) = x'(t) - f(x(t), u(t), alpha). For interval i,
//   e_i = max_j (1 / s_j) int_{t_i}^{t_{i+1}} |r_j(t)| dt,
// by 10-point Gauss-Legendre quadrature, with s_j the range of state j over the nodes (1
// where it does not move), so e_i is dimensionless: the drift of the worst state over the
// interval as a fraction of how far that state travels. Unlike the re-simulation it needs
// no integrator and says where (which intervals) the mesh is too coarse.
#pragma once

#include <vector>

#include "coopt/collocated_trajectory.h"

namespace coopt {

struct ResidualErrors {
  std::vector<double> per_interval;  ///< e_i
  double max = 0.0;                  ///< max_i e_i (NaN if any e_i is)
  double sum = 0.0;                  ///< sum_i e_i
};

ResidualErrors integratedResidual(const CollocatedTrajectory& trajectory);

}  // namespace coopt
