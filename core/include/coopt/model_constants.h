// coopt/model_constants.h: a plant's fixed model constants (lengths, a mass that is not
// design, gravity) made differentiable, so that a solve can report what each is worth:
// dJ*/dc, by the envelope theorem, at the optimum (coopt/design_sensitivity.h).
//
// A functor exposes its constants by declaring, next to the plant contract:
//
//   template <typename C = double> struct PendulumT {   // C: the constants' scalar
//     static constexpr int kConstants = 1;
//     C length = C(1.0);
//     std::vector<std::string> constantNames() const { return {"length"}; }
//     std::vector<std::string> constantUnits() const { return {"m"}; }
//     std::array<double, 1> constantValues() const { return {length}; }  // C = double
//     template <typename T> PendulumT<T> withConstants(const T* c) const {
//       PendulumT<T> copy;
//       copy.length = c[0];
//       return copy;
//     }
//     ... the dynamics, templated on T, reading `length` as a C ...
//   };
//   using Pendulum = PendulumT<>;
//
// The solve itself keeps C = double: a constant is then plain double arithmetic in the
// Jets, and costs nothing. Only the sensitivity report builds ConstantsAsParameters<F>,
// whose parameter vector is [p | c], and differentiates it once at the optimum.
//
// Pitfalls:
//  1. Every constant the dynamics read must be a C-typed member that withConstants()
//     sets; one left double is silently constant to the report (its dJ*/dc is missing,
//     not wrong: the report lists only what constantNames() names).
//  2. constantValues() is read at the solve; a functor whose constants change later is
//     reported at the values the plant was built with.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

namespace coopt {

/// Whether a functor declares kConstants > 0 (the contract above).
template <typename F, typename = void>
struct HasModelConstants : std::false_type {};
template <typename F>
struct HasModelConstants<F, std::void_t<decltype(F::kConstants)>>
    : std::bool_constant<(F::kConstants > 0)> {};

/// The design parameters' names, then the constants': the parameters of the functor with
/// its constants appended.
template <typename Functor>
std::vector<std::string> parameterAndConstantNames(const Functor& functor) {
  std::vector<std::string> names = functor.paramNames();
  for (const std::string& c : functor.constantNames()) names.push_back(c);
  return names;
}

/// Whether a functor is in manipulator form (declares kDof; coopt/manipulator_plant.h).
template <typename F, typename = void>
struct IsManipulatorFunctor : std::false_type {};
template <typename F>
struct IsManipulatorFunctor<F, std::void_t<decltype(F::kDof)>> : std::true_type {};

// Defined in manipulator_plant.h; declared here so a manipulator-form functor's constants
// can be promoted without this header knowing the adapter.
template <typename Functor, typename T>
void manipulatorDynamics(const Functor& functor, const T* x, const T* u, const T* p, T* xdot);

template <typename Functor>
constexpr int stateCountOf() {
  if constexpr (IsManipulatorFunctor<Functor>::value) return 2 * Functor::kDof;
  else return Functor::kStates;
}

/// The functor with its constants appended to its design parameters, p' = [p | c]: the
/// dynamics at p' = [p | c0] are the functor's own (a manipulator-form functor's composed
/// first-order form).
template <typename Functor>
struct ConstantsAsParameters {
  static constexpr int kStates = stateCountOf<Functor>(), kInputs = Functor::kInputs;
  static constexpr int kParams = Functor::kParams + Functor::kConstants;

  Functor functor;

  std::vector<std::string> stateNames() const { return functor.stateNames(); }
  std::vector<std::string> inputNames() const { return functor.inputNames(); }
  std::vector<std::string> paramNames() const { return parameterAndConstantNames(functor); }

  template <typename T>
  void operator()(const T* x, const T* u, const T* p, T* xdot) const {
    const auto rebuilt = functor.withConstants(p + Functor::kParams);
    if constexpr (IsManipulatorFunctor<Functor>::value) manipulatorDynamics(rebuilt, x, u, p, xdot);
    else rebuilt(x, u, p, xdot);
  }
};

}  // namespace coopt
