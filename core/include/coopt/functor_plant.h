// coopt/functor_plant.h: what every functor-backed Plant adapter shares: the functor, and
// the sizes and names it declares. AutoDiffPlant and ManipulatorPlant derive from it and add
// only their derivatives.
#pragma once

#include <string>
#include <utility>
#include <vector>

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

 protected:
  Functor functor_;
};

}  // namespace coopt
