// coopt/study/warm_point.h: a solved point to start another solve from: its trajectory
// and, when known, its multipliers (a saved solution.json written before them has none).
#pragma once

#include <optional>

#include "coopt/study/multipliers.h"
#include "coopt/trajectory.h"

namespace coopt::study {

struct WarmPoint {
  Trajectory trajectory;
  std::optional<SolutionMultipliers> multipliers;
};

}  // namespace coopt::study
