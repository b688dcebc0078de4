#include "coopt/study/study_point.h"

namespace coopt::study {

SolveSetup pointSetup(const SolveSetup& study, const StudyPoint& point, const WarmPoint* warm_start) {
  SolveSetup s = study;
  apply(point.edits, s);
  if (warm_start) {  // a neighbouring point's optimum
    s.options.warm_start = warm_start->trajectory;
    s.options.warm_multipliers = warm_start->multipliers;
    s.options.warm_start_kind = WarmStartKind::kNearbyOptimum;
  }
  return s;
}

PointResult pointResult(const StudyPoint& point, const SolveReport& report, int warm_from) {
  PointResult p;
  p.index = point.index;
  p.value = point.value;
  p.warm_from = warm_from;
  p.run = summarize(report);
  return p;
}

}  // namespace coopt::study
