// coopt/collocated_trajectory.h: the continuous trajectory a solved transcription stands
// for, between and at its nodes: each interval's state polynomial and input interpolant
// (IntervalDefect::interpolate). The verification replays its inputs and compares with its
// states; the residual error integrates how far it is from satisfying x' = f.
//
//   PhaseCollocation nlp(problem, options);
//   ... solve ...
//   CollocatedTrajectory c(problem.plant, options.transcription, nlp.trajectory(z));
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "coopt/collocation_options.h"
#include "coopt/interval_defect.h"
#include "coopt/plant.h"
#include "coopt/trajectory.h"

namespace coopt {

class CollocatedTrajectory {
 public:
  /// nodes: a row per node, as PhaseCollocation::trajectory() returns for this
  /// transcription. Throws std::invalid_argument if its shape does not fit the plant or
  /// the transcription's nodes per interval.
  CollocatedTrajectory(std::shared_ptr<const Plant> plant, Transcription transcription, Trajectory nodes);

  const Plant& plant() const { return *plant_; }
  Transcription transcription() const { return transcription_; }
  const Trajectory& nodes() const { return nodes_; }
  int numIntervals() const { return intervals_; }
  int nodesPerInterval() const { return defect_->numNodes(); }
  /// Start of interval i (i = numIntervals() gives t_f).
  double knotTime(int i) const { return nodes_.t(i * (nodesPerInterval() - 1)); }

  /// The interval that holds time t (the first or last for t outside [0, t_f]).
  int intervalAt(double t) const;

  /// The polynomial's state x, its time derivative xdot and the input u at time t, read
  /// on interval i (t is not clamped to it).
  void evaluate(int interval, double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xdot,
                Eigen::Ref<Eigen::VectorXd> u) const;

 private:
  std::shared_ptr<const Plant> plant_;
  Transcription transcription_;
  std::unique_ptr<IntervalDefect> defect_;  // only its interpolate() is used
  Trajectory nodes_;
  int intervals_;
  Eigen::VectorXd w_;              // [x u] of every node, the layout interpolate() reads
  std::vector<NodeDynamics> f_;    // f at every node
};

}  // namespace coopt
