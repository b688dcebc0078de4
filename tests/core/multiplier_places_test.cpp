// Multipliers carried to another mesh (coopt/multiplier_places.h): each kind of place as
// its closed form says (values linear in time come out linear, node densities scaled by the
// new widths), the same mesh to the bit, and what does not fit refused.
#include "coopt/multiplier_places.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bat_perch/bat_perch.h"
#include "brachistochrone_floor/brachistochrone_floor.h"
#include "coopt/phase_collocation.h"

namespace coopt {
namespace {

using Kind = MultiplierPlace::Kind;

CollocationOptions withKnots(const TrajectoryProblem& p, int knots, Transcription t = Transcription::kHermiteSimpson) {
  CollocationOptions c = p.defaults;
  c.knots = knots;
  c.transcription = t;
  return c;
}

// A value per place from a closed form: an interval's a + b tau, a node's width times
// (a + b tau) (a density), a fixed place's its own number; `entry` shifts each.
double closedForm(const MultiplierPlace& p, double a, double b) {
  switch (p.kind) {
    case Kind::kInterval: return a + b * p.tau + 0.1 * p.entry;
    case Kind::kNode: return p.width * (a + b * p.tau + 0.1 * p.entry);
    case Kind::kFixed: return 7.0 + p.entry;
  }
  return 0.0;
}

Eigen::VectorXd valuesAt(const std::vector<MultiplierPlace>& places, double a, double b) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(places.size()));
  for (std::size_t i = 0; i < places.size(); ++i) v(static_cast<Eigen::Index>(i)) = closedForm(places[i], a, b);
  return v;
}

// The tau range the source's places of one kind span (beyond it a value is carried flat).
std::pair<double, double> spanOf(const std::vector<MultiplierPlace>& places, Kind kind) {
  double lo = 1.0, hi = 0.0;
  for (const MultiplierPlace& p : places)
    if (p.kind == kind) lo = std::min(lo, p.tau), hi = std::max(hi, p.tau);
  return {lo, hi};
}

void expectClosedForm(const std::vector<MultiplierPlace>& from, const std::vector<MultiplierPlace>& to,
                      const Eigen::VectorXd& mapped, double a, double b, const char* what) {
  ASSERT_EQ(mapped.size(), static_cast<Eigen::Index>(to.size())) << what;
  int nodes = 0, intervals = 0, fixed = 0;
  for (std::size_t i = 0; i < to.size(); ++i) {
    MultiplierPlace p = to[i];
    const auto [lo, hi] = spanOf(from, p.kind);
    if (p.kind != Kind::kFixed) p.tau = std::clamp(p.tau, lo, hi);
    const double expected = closedForm(p, a, b);
    EXPECT_NEAR(mapped(static_cast<Eigen::Index>(i)), expected, 1e-12 * (1.0 + std::abs(expected)))
        << what << " " << i << " (tau " << to[i].tau << ")";
    (p.kind == Kind::kNode ? nodes : p.kind == Kind::kInterval ? intervals : fixed) += 1;
  }
  EXPECT_GT(nodes, 0) << what;  // every kind there is was checked
  EXPECT_GT(fixed, 0) << what;
  if (what == std::string("constraints")) {
    EXPECT_GT(intervals, 0);
  }
}

// 11 uniform knots to 15 on a graded mesh, with a path constraint at the nodes and the
// midpoints: constraint rows and both bounds' multipliers follow their closed forms.
TEST(MultiplierPlaces, CarriesEachKindOfPlaceAsItsClosedFormSays) {
  const TrajectoryProblem p = brachistochrone_floor::makeProblem();
  const PhaseCollocation coarse(p, withKnots(p, 11));
  CollocationOptions graded = withKnots(p, 0);
  for (int k = 0; k < 15; ++k) graded.mesh.push_back(std::pow(k / 14.0, 1.5));
  const PhaseCollocation fine(p, graded);
  const MultiplierPlaces from = coarse.multiplierPlaces(), to = fine.multiplierPlaces();
  ASSERT_EQ(from.variables.size(), static_cast<std::size_t>(coarse.numVariables()));
  ASSERT_EQ(from.constraints.size(), static_cast<std::size_t>(coarse.numConstraints()));
  ASSERT_EQ(to.constraints.size(), static_cast<std::size_t>(fine.numConstraints()));
  // The path constraint's rows at the nodes are node places (after the defects and boundary rows).
  EXPECT_EQ(to.constraints.back().kind, Kind::kNode);
  EXPECT_NEAR(to.constraints.back().tau, 1.0, 1e-15);

  const NlpMultipliers values{valuesAt(from.constraints, -2.0, 3.0), valuesAt(from.variables, 1.0, 2.0),
                              valuesAt(from.variables, 4.0, -1.0)};
  const std::optional<NlpMultipliers> mapped = mapMultipliers(from, values, to);
  ASSERT_TRUE(mapped);
  expectClosedForm(from.constraints, to.constraints, mapped->constraints, -2.0, 3.0, "constraints");
  expectClosedForm(from.variables, to.variables, mapped->lower, 1.0, 2.0, "lower bounds");
  expectClosedForm(from.variables, to.variables, mapped->upper, 4.0, -1.0, "upper bounds");
  // Twice the knots on a uniform mesh: each node stands for half the time, its multiplier halves.
  const PhaseCollocation twice(p, withKnots(p, 21));
  const std::optional<NlpMultipliers> halved = mapMultipliers(from, values, twice.multiplierPlaces());
  ASSERT_TRUE(halved);
  const std::vector<MultiplierPlace>& fine_vars = twice.multiplierPlaces().variables;
  int checked = 0;
  for (std::size_t i = 0; i < fine_vars.size(); ++i)
    for (std::size_t j = 0; j < from.variables.size(); ++j)
      if (fine_vars[i].kind == Kind::kNode && from.variables[j].kind == Kind::kNode &&
          fine_vars[i].entry == from.variables[j].entry && fine_vars[i].tau == from.variables[j].tau) {
        const double v = values.lower(static_cast<Eigen::Index>(j));
        EXPECT_NEAR(halved->lower(static_cast<Eigen::Index>(i)), 0.5 * v,
                    1e-14 * std::abs(v))
            << "tau " << fine_vars[i].tau;
        ++checked;
      }
  EXPECT_GT(checked, 10);
}

// The same mesh: every multiplier carried to itself, to the bit, in every transcription.
TEST(MultiplierPlaces, TheSameMeshGivesTheSameBits) {
  for (const TrajectoryProblem& p : {bat_perch::makeProblem(), brachistochrone_floor::makeProblem()})
    for (Transcription t : {Transcription::kTrapezoid, Transcription::kHermiteSimpson, Transcription::kLobatto3,
                            Transcription::kLobatto5}) {
      const PhaseCollocation nlp(p, withKnots(p, 9, t));
      const MultiplierPlaces places = nlp.multiplierPlaces();
      const NlpMultipliers values{Eigen::VectorXd::Random(nlp.numConstraints()),
                                  Eigen::VectorXd::Random(nlp.numVariables()).cwiseAbs(),
                                  Eigen::VectorXd::Random(nlp.numVariables()).cwiseAbs()};
      const std::optional<NlpMultipliers> same = mapMultipliers(places, values, places);
      ASSERT_TRUE(same) << p.name;
      EXPECT_TRUE(same->constraints == values.constraints && same->lower == values.lower &&
                  same->upper == values.upper)
          << p.name << " " << static_cast<int>(t);
    }
}

TEST(MultiplierPlaces, RefusesWhatDoesNotFit) {
  const TrajectoryProblem p = brachistochrone_floor::makeProblem();
  const PhaseCollocation nlp(p, withKnots(p, 6));
  const MultiplierPlaces places = nlp.multiplierPlaces();
  const NlpMultipliers values{Eigen::VectorXd::Ones(nlp.numConstraints()), Eigen::VectorXd::Ones(nlp.numVariables()),
                              Eigen::VectorXd::Ones(nlp.numVariables())};
  NlpMultipliers short_values = values;
  short_values.constraints.conservativeResize(nlp.numConstraints() - 1);
  EXPECT_FALSE(mapMultipliers(places, short_values, places));  // not the source's sizes
  MultiplierPlaces more_fixed = places;
  more_fixed.variables.push_back({Kind::kFixed, 99, 0.0, 0.0});
  EXPECT_FALSE(mapMultipliers(places, values, more_fixed));  // a fixed place the source lacks
  MultiplierPlaces other_entry = places;
  other_entry.constraints.front().entry = 1000;
  EXPECT_FALSE(mapMultipliers(places, values, other_entry));  // an interval row the source lacks
}

}  // namespace
}  // namespace coopt
