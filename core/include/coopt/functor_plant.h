// coopt/functor_plant.h: what every functor-backed Plant adapter shares: the functor, and
// the sizes and names it declares. AutoDiffPlant and ManipulatorPlant derive from it and add
// only their derivatives.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "coopt/model_constants.h"
#include "coopt/plant.h"

namespace coopt {

template <typename Functor, int kStateCount>
class FunctorPlant : public Plant {
 public:
  explicit FunctorPlant(Functor functor) : functor_(std::move(functor)) {}

  const Functor& functor() const { return functor_; }

  int numStates() const final { return kStateCount; }
  int numInputs() const final { return Functor::kInputs; }
  int numParams() const final { return Functor::kParams; }
  std::vector<std::string> stateNames() const final { return functor_.stateNames(); }
  std::vector<std::string> inputNames() const final { return functor_.inputNames(); }
  std::vector<std::string> paramNames() const final { return functor_.paramNames(); }
  std::vector<std::string> constantNames() const final {
    if constexpr (HasModelConstants<Functor>::value) return functor_.constantNames();
    return {};
  }
  std::vector<std::string> constantUnits() const final {
    if constexpr (HasModelConstants<Functor>::value) return functor_.constantUnits();
    return {};
  }
  Eigen::VectorXd constantValues() const final {
    Eigen::VectorXd c;
    if constexpr (HasModelConstants<Functor>::value) {
      const auto values = functor_.constantValues();
      c = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    }
    return c;
  }

 protected:
  Functor functor_;
};

}  // namespace coopt
