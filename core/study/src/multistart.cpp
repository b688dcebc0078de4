#include "coopt/study/multistart.h"

#include <random>
#include <stdexcept>

#include "coopt/random_guess.h"

namespace coopt::study {

std::uint64_t startSeed(std::uint64_t seed, int start) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(start)};
  std::uint32_t words[2];
  sequence.generate(words, words + 2);
  return ((static_cast<std::uint64_t>(words[0]) << 32) | words[1]) >> 11;
}

std::vector<StartPlan> startPlans(const MultistartOptions& options) {
  if (options.starts < 1) throw std::invalid_argument("a multi-start needs at least one start");
  std::vector<StartPlan> plans;
  for (int i = 0; i < options.starts; ++i) plans.push_back({i, startSeed(options.seed, i)});
  return plans;
}

std::vector<StartResult> InProcessExecutor::run(const std::vector<StartPlan>& starts,
                                                const std::function<void(const StartResult&)>& done) {
  std::vector<StartResult> results;
  const int knots = collocationOf(setup_.problem, setup_.options).knots;
  for (const StartPlan& plan : starts) {
    StartResult r{plan, std::nullopt, nullptr, "", ""};
    SolveSetup s = setup_;
    try {
      s.options.warm_multipliers.reset();  // a random start is a guess: no optimum's duals
      s.options.warm_start = randomGuess(s.problem, knots > 0 ? knots : s.problem.defaults.knots, plan.seed);
      auto report = std::make_shared<const SolveReport>(solve(s));
      r.run = summarize(*report);
      r.report = report;
    } catch (const std::invalid_argument& e) {  // a guess the dynamics cannot evaluate
      r.error = e.what();
    }
    if (done) done(r);
    results.push_back(std::move(r));
  }
  return results;
}

MultistartResult gatherStarts(std::vector<StartResult> starts, const ClusterTolerance& tolerance) {
  MultistartResult m;
  std::vector<RunSummary> runs;
  std::vector<int> index_of;  // runs[k] is starts[index_of[k]]
  for (size_t i = 0; i < starts.size(); ++i)
    if (starts[i].run) {
      runs.push_back(*starts[i].run);
      index_of.push_back(static_cast<int>(i));
    }
  m.optima = clusterOptima(runs, tolerance);
  for (Optimum& o : m.optima) {
    for (int& member : o.members) member = index_of[member];
    if (o.best_verified >= 0) o.best_verified = index_of[o.best_verified];
  }
  for (const Optimum& o : m.optima)
    if (o.best_verified >= 0) {
      m.best = o.best_verified;
      break;
    }
  m.starts = std::move(starts);
  return m;
}

MultistartResult multistart(const MultistartOptions& options, StartExecutor& executor,
                            const std::function<void(const StartResult&)>& done) {
  return gatherStarts(executor.run(startPlans(options), done), options.tolerance);
}

}  // namespace coopt::study
