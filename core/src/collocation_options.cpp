#include "coopt/collocation_options.h"

#include <stdexcept>

namespace coopt {

ParamFormulation parseFormulation(const std::string& text) {
  if (text == "shared") return ParamFormulation::kShared;
  if (text == "augmented") return ParamFormulation::kAugmented;
  throw std::invalid_argument("unknown formulation '" + text + "' (expected shared or augmented)");
}

TimeSteps parseTimeSteps(const std::string& text) {
  if (text == "equal") return TimeSteps::kEqual;
  if (text == "free") return TimeSteps::kFree;
  throw std::invalid_argument("unknown time steps '" + text + "' (expected equal or free)");
}

CostQuadrature parseQuadrature(const std::string& text) {
  if (text == "trapezoid") return CostQuadrature::kTrapezoid;
  if (text == "collocation") return CostQuadrature::kCollocation;
  throw std::invalid_argument("unknown quadrature '" + text + "' (expected trapezoid or collocation)");
}

const std::vector<std::string>& transcriptionNames() {
  static const std::vector<std::string> names = {"trapezoid", "hermite-simpson", "lgl3", "lgl4", "lgl5"};
  return names;
}

Transcription parseTranscription(const std::string& text) {
  const std::vector<std::string>& names = transcriptionNames();
  for (size_t i = 0; i < names.size(); ++i)
    if (text == names[i]) return static_cast<Transcription>(i);
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown transcription '" + text + "' (expected one of " + known + ")");
}

std::string toString(Transcription t) { return transcriptionNames().at(static_cast<size_t>(t)); }

int theoreticalOrder(Transcription t) {
  static constexpr int kOrders[] = {2, 4, 4, 6, 8};
  return kOrders[static_cast<size_t>(t)];
}

std::string toString(ParamFormulation f) {
  return f == ParamFormulation::kShared ? "shared" : "augmented";
}
std::string toString(TimeSteps s) { return s == TimeSteps::kEqual ? "equal" : "free"; }
std::string toString(CostQuadrature q) {
  return q == CostQuadrature::kTrapezoid ? "trapezoid" : "collocation";
}

}  // namespace coopt
