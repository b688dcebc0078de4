#include "coopt/trajectory.h"

#include <algorithm>
#include <stdexcept>

namespace coopt {

Trajectory linearGuess(int knots, double duration, const Eigen::VectorXd& x_start,
                       const Eigen::VectorXd& x_end, int num_inputs, const Eigen::VectorXd& params) {
  if (knots < 2 || x_start.size() != x_end.size() || num_inputs < 0)
    throw std::invalid_argument("linearGuess: needs 2 or more knots and boundary states of one size");
  Trajectory g;
  g.t = Eigen::VectorXd::LinSpaced(knots, 0.0, duration);
  g.x.resize(knots, x_start.size());
  for (Eigen::Index i = 0; i < x_start.size(); ++i)
    g.x.col(i) = Eigen::VectorXd::LinSpaced(knots, x_start(i), x_end(i));
  g.u.setZero(knots, num_inputs);
  g.p = params;
  return g;
}

Trajectory resample(const Trajectory& tr, const Eigen::VectorXd& times) {
  const Eigen::Index K = tr.numKnots();
  if (K < 2 || tr.x.rows() != K || tr.u.rows() != K)
    throw std::invalid_argument("resample: the trajectory needs at least 2 rows of t, x and u");
  for (Eigen::Index k = 1; k < K; ++k)
    if (!(tr.t(k) >= tr.t(k - 1))) throw std::invalid_argument("resample: the trajectory's times decrease");
  Trajectory out;
  out.t = times;
  out.x.resize(times.size(), tr.x.cols());
  out.u.resize(times.size(), tr.u.cols());
  out.p = tr.p;
  Eigen::Index k = 0;  // times are usually sorted, so the search resumes where it stopped
  for (Eigen::Index i = 0; i < times.size(); ++i) {
    const double t = std::min(std::max(times(i), tr.t(0)), tr.t(K - 1));
    if (k > 0 && t < tr.t(k)) k = 0;
    while (k + 2 < K && t > tr.t(k + 1)) ++k;
    const double span = tr.t(k + 1) - tr.t(k);
    const double a = span > 0.0 ? (t - tr.t(k)) / span : 0.0;
    out.x.row(i) = (1.0 - a) * tr.x.row(k) + a * tr.x.row(k + 1);
    out.u.row(i) = (1.0 - a) * tr.u.row(k) + a * tr.u.row(k + 1);
  }
  return out;
}

}  // namespace coopt
