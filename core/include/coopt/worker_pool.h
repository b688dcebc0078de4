// coopt/worker_pool.h: the threads an NLP's evaluations share, a fixed split of the work.
//
//   coopt::WorkerPool pool(2);                   // this thread and one more
//   pool.run(intervals, [&](int begin, int end, int worker) {
//     for (int i = begin; i < end; ++i) evaluateInterval(i, workspace[worker]);
//   });                                          // returns when every chunk is done
//
// run() cuts [0, count) into size() contiguous chunks, always the same ones for the same
// count and size, runs chunk 0 on the calling thread and the others on the pool's threads,
// and waits for all of them. A job that writes only its own indices' outputs, each computed
// in a fixed order, gives bit-identical results for any number of threads: that is how
// PhaseCollocation stays byte-reproducible.
//
// WHY NOT A GENERAL THREAD POOL. An evaluation dispatches a few jobs of 0.1 to 1 ms each,
// a few microseconds apart (the Jacobian's two, then the Hessian's two). A pool thread
// that sleeps between jobs (Boost.Asio's thread_pool, which this replaced) wakes 20 to 55
// microseconds late each time, while the caller's own chunk is done; here a thread that
// has just finished a job watches for the next one for kSpinMicroseconds before it sleeps.
// run() takes the job by reference and calls it through a function pointer: no
// std::function, so nothing is allocated while evaluating.
//
// Pitfalls:
//  1. Jobs must not share mutable scratch: give each worker index its own.
//  2. An exception thrown by a chunk is rethrown by run() on the calling thread, after
//     every chunk has finished (the calling thread's own first, if several throw).
//  3. run() is not re-entrant and not for two callers at once: one pool per evaluator.
//  4. The pool's threads sleep (no spinning) once kSpinMicroseconds have passed without a
//     job, so a pool per process in several processes on few cores costs wake-ups, not
//     cores; a pool busy with jobs keeps its threads' cores while it is.
#pragma once

#include <memory>
#include <type_traits>

namespace coopt {

class WorkerPool {
 public:
  /// How long a pool thread watches for the next job before it sleeps.
  static constexpr int kSpinMicroseconds = 200;

  /// threads: how many run a job, the caller's included; 0 = the hardware's threads.
  explicit WorkerPool(int threads = 1);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// The threads that run a job, the caller's included (at least 1).
  int size() const { return size_; }

  /// job(begin, end, worker) on each chunk of [0, count), worker in [0, size()); chunks
  /// may be empty when count < size().
  template <typename Job>
  void run(int count, const Job& job) {
    runChunks(count, 0, &callJob<Job>, &job);
  }

  /// job(begin, end, worker) on consecutive pieces of `grain` items of [0, count) (the
  /// last may be shorter), each taken by whichever thread is free first, so a thread that
  /// starts late (woken from sleep) takes fewer. A worker may run several pieces or none:
  /// the job must give the same result whichever thread runs a piece, and per-worker state
  /// (a flag) must hold across pieces. On one thread: one call on all of [0, count).
  template <typename Job>
  void runBalanced(int count, int grain, const Job& job) {
    runChunks(count, grain < 1 ? 1 : grain, &callJob<Job>, &job);
  }

  /// The hardware's threads (1 if it cannot tell).
  static int hardwareThreads();

  /// Chunk k of [0, count) on `size` threads: [count k / size, count (k + 1) / size).
  static int chunkBegin(int count, int k, int size) {
    return static_cast<int>(static_cast<long long>(count) * k / size);
  }

 private:
  using Chunk = void (*)(const void* job, int begin, int end, int worker);
  template <typename Job>
  static void callJob(const void* job, int begin, int end, int worker) {
    (*static_cast<const Job*>(job))(begin, end, worker);
  }
  void runChunks(int count, int grain, Chunk chunk, const void* job);

  struct Threads;
  int size_;
  std::unique_ptr<Threads> threads_;  // empty when size_ == 1
};

}  // namespace coopt
