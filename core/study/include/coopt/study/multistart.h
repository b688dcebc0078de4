// coopt/study/multistart.h: the same solve from many random guesses, and the distinct local
// optima they reach. Start i starts from the random guess of a seed drawn from (S, i)
// (coopt/random_guess.h); an executor the caller chooses runs the starts:
//
//   coopt::study::SolveSetup setup{problem, {}};
//   coopt::study::InProcessExecutor here(setup);         // one after the other, in this process
//   coopt::study::MultistartResult m = coopt::study::multistart(setup, {20, 1}, here);
//   if (m.best >= 0) use(*m.starts[m.best].report);
//
// coopt/io/start_executors.h has the others: child processes of a program (one solve per
// process, several at a time) and a job list for GNU parallel or Slurm.
//
// Pitfall: MUMPS, Ipopt's linear solver here, is not thread-safe (coin-or/Ipopt issue
// #733): starts run in sequence in one process, or in parallel only as separate processes.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coopt/study/optimum_clusters.h"
#include "coopt/study/solve.h"

namespace coopt::study {

/// The iteration cap of each start unless the user sets one: a start that has not converged
/// by then rarely does, and a hopeless one would otherwise run to 3000.
constexpr int kMultistartMaxIter = 500;

struct MultistartOptions {
  /// Starts N.
  int starts = 0;
  /// The study's seed S; start i's is startSeed(S, i).
  std::uint64_t seed = 1;
  /// How the starts' optima are told apart.
  ClusterTolerance tolerance;
};

/// Start i's seed: the same for the same (seed, i) everywhere (std::seed_seq), and
/// unrelated for neighbouring i; at most 53 bits, so any JSON reader holds it exactly.
std::uint64_t startSeed(std::uint64_t seed, int start);

/// One start to run.
struct StartPlan {
  int index = 0;
  std::uint64_t seed = 0;
};

/// How a start ended.
struct StartResult {
  StartPlan plan;
  std::optional<RunSummary> run;              ///< empty: no outcome (bad input, or not run yet)
  std::shared_ptr<const SolveReport> report;  ///< the whole report, where the executor keeps it
  std::string location;                       ///< where its files are, for executors that write them
  std::string error;                          ///< why there is no run, if known
};

/// Runs a multi-start's starts; `done` is called as each ends (in any order).
class StartExecutor {
 public:
  virtual ~StartExecutor() = default;
  virtual std::vector<StartResult> run(const std::vector<StartPlan>& starts,
                                       const std::function<void(const StartResult&)>& done) = 0;
};

/// Each start solved here, one after the other, from randomGuess(problem, knots, seed).
class InProcessExecutor : public StartExecutor {
 public:
  explicit InProcessExecutor(SolveSetup setup) : setup_(std::move(setup)) {}
  std::vector<StartResult> run(const std::vector<StartPlan>& starts,
                               const std::function<void(const StartResult&)>& done) override;

 private:
  SolveSetup setup_;
};

struct MultistartResult {
  std::vector<StartResult> starts;  ///< in start order
  std::vector<Optimum> optima;      ///< indices into starts; lowest objective first
  int best = -1;                    ///< the best verified start, -1 if none
};

/// The plans of N starts from seed S.
std::vector<StartPlan> startPlans(const MultistartOptions& options);

/// Runs the starts through `executor` and groups their optima (clusterOptima).
/// `done`, if given, is called as each start ends.
MultistartResult multistart(const MultistartOptions& options, StartExecutor& executor,
                            const std::function<void(const StartResult&)>& done = {});

/// The optima of starts already run (a merge of a study's jobs); starts without a run are
/// counted by the caller and skipped here.
MultistartResult gatherStarts(std::vector<StartResult> starts, const ClusterTolerance& tolerance = {});

}  // namespace coopt::study
