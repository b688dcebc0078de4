#include "coopt/collocated_trajectory.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace coopt {

CollocatedTrajectory::CollocatedTrajectory(std::shared_ptr<const Plant> plant, Transcription transcription,
                                           Trajectory nodes)
    : plant_(std::move(plant)), transcription_(transcription), nodes_(std::move(nodes)) {
  if (!plant_) throw std::invalid_argument("CollocatedTrajectory: no plant");
  defect_ = makeIntervalDefect(transcription, *plant_);
  const int nx = plant_->numStates(), nu = plant_->numInputs(), M = nodes_.numKnots();
  const int per = defect_->numNodes() - 1;
  if (M < 2 || (M - 1) % per != 0 || nodes_.x.rows() != M || nodes_.x.cols() != nx ||
      nodes_.u.rows() != M || nodes_.u.cols() != nu || nodes_.p.size() != plant_->numParams())
    throw std::invalid_argument("CollocatedTrajectory: a " + toString(transcription) + " trajectory of " +
                                std::to_string(M) + " nodes does not match the plant or the transcription");
  intervals_ = (M - 1) / per;
  w_.resize(M * (nx + nu));
  f_.resize(M);
  for (int n = 0; n < M; ++n) {
    w_.segment(n * (nx + nu), nx) = nodes_.x.row(n).transpose();
    w_.segment(n * (nx + nu) + nx, nu) = nodes_.u.row(n).transpose();
    f_[n].resize(*plant_);
    plant_->dynamics(w_.data() + n * (nx + nu), w_.data() + n * (nx + nu) + nx, nodes_.p.data(),
                     f_[n].f.data());
  }
}

int CollocatedTrajectory::intervalAt(double t) const {
  int i = 0;
  while (i + 1 < intervals_ && t >= knotTime(i + 1)) ++i;
  return i;
}

void CollocatedTrajectory::evaluate(int interval, double t, Eigen::Ref<Eigen::VectorXd> x,
                                    Eigen::Ref<Eigen::VectorXd> xdot, Eigen::Ref<Eigen::VectorXd> u) const {
  const int first = interval * (nodesPerInterval() - 1);
  const double t0 = knotTime(interval), h = knotTime(interval + 1) - t0;
  const int stride = plant_->numStates() + plant_->numInputs();
  defect_->interpolate(w_.data() + first * stride, h, &f_[first], (t - t0) / h, x, xdot, u);
}

}  // namespace coopt
