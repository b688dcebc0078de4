// coopt/stop_token.h: a request to stop a solve, made by whoever runs it (a signal handler,
// another thread, a Python front end's KeyboardInterrupt) and seen by the solver at its next
// iteration. The library never installs signal handlers itself.
//
//   coopt::StopToken stop = coopt::StopToken::create();
//   options.stop = stop;                 // coopt::study::SolveOptions, or IpoptSolver::solve
//   std::thread([stop] { ...; stop.requestStop(); }).detach();
//   report = coopt::study::solve(problem, options);  // kInterrupted, with the last iterate
//
// Pitfalls:
//  1. Copies share one flag: a token copied into every point of a study stops them all.
//  2. requestStop() is one lock-free atomic store, safe in a signal handler only through
//     flag(), which a handler reaches without touching the shared pointer (see apps/coopt).
//  3. A default-constructed token has no flag and never stops.
#pragma once

#include <atomic>
#include <memory>

namespace coopt {

class StopToken {
 public:
  static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler must be able to set the flag");

  /// Never stops.
  StopToken() = default;
  /// A token with its own flag, not yet requested.
  static StopToken create() { return StopToken(std::make_shared<std::atomic<bool>>(false)); }

  /// Asks every solve holding a copy to stop at its next iteration; any thread.
  void requestStop() const {
    if (flag_) flag_->store(true);
  }
  bool stopRequested() const { return flag_ && flag_->load(); }
  /// The flag itself, for a signal handler (null for a token that never stops). It lives as
  /// long as any copy of the token.
  std::atomic<bool>* flag() const { return flag_.get(); }

 private:
  explicit StopToken(std::shared_ptr<std::atomic<bool>> flag) : flag_(std::move(flag)) {}
  std::shared_ptr<std::atomic<bool>> flag_;
};

}  // namespace coopt
