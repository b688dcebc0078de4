#include "coopt/collocation_options.h"

#include <cmath>
#include <cstdio>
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

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

void validateMesh(const std::vector<double>& mesh) {
  if (mesh.size() < 2)
    throw std::invalid_argument("a mesh needs at least 2 knots, 0 and 1 (got " + std::to_string(mesh.size()) + ")");
  for (size_t k = 0; k < mesh.size(); ++k)
    if (!std::isfinite(mesh[k])) throw std::invalid_argument("mesh knot " + std::to_string(k) + " is not finite");
  if (mesh.front() != 0.0)
    throw std::invalid_argument("a mesh starts at 0 (its first knot is " + number(mesh.front()) + ")");
  if (mesh.back() != 1.0)
    throw std::invalid_argument("a mesh ends at 1 (its last knot is " + number(mesh.back()) + ")");
  for (size_t k = 1; k < mesh.size(); ++k)
    if (!(mesh[k] > mesh[k - 1]))
      throw std::invalid_argument("a mesh increases: knot " + std::to_string(k) + " (" + number(mesh[k]) +
                                  ") is not above knot " + std::to_string(k - 1) + " (" +
                                  number(mesh[k - 1]) + ")");
}

int meshKnots(const CollocationOptions& options, int default_knots) {
  if (options.mesh.empty()) return options.knots > 0 ? options.knots : default_knots;
  validateMesh(options.mesh);
  const int knots = static_cast<int>(options.mesh.size());
  if (options.knots > 0 && options.knots != knots)
    throw std::invalid_argument("the mesh has " + std::to_string(knots) + " knots but knots = " +
                                std::to_string(options.knots));
  return knots;
}

}  // namespace coopt
