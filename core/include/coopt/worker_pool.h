// coopt/worker_pool.h: the threads an NLP's evaluations share, a fixed split of the work.
//
//   coopt::WorkerPool pool(2);                   // this thread and one more
//   pool.run(intervals, [&](int begin, int end, int worker) {
//     for (int i = begin; i < end; ++i) evaluateInterval(i, workspace[worker]);
//   });                                          // returns when every chunk is done
//
// run() cuts [0, count) into size() contiguous chunks, always the same ones for the same
// count and size, runs chunk 0 on the calling thread and the others on the pool's threads
// (Boost.Asio's thread_pool), and waits for all of them. A job that writes only its own
// indices' outputs, each computed in a fixed order, gives bit-identical results for any
// number of threads: that is how DesignCollocation stays byte-reproducible.
//
// Pitfalls:
//  1. Jobs must not share mutable scratch: give each worker index its own.
//  2. An exception thrown by a chunk is rethrown by run() on the calling thread, after
//     every chunk has finished (the calling thread's own first, if several throw).
//  3. run() is not re-entrant and not for two callers at once: one pool per evaluator.
//  4. The pool's threads block between calls (no spinning), so a pool per process in
//     several processes on few cores costs wake-ups, not cores.
#pragma once

#include <functional>
#include <memory>

namespace coopt {

class WorkerPool {
 public:
  /// threads: how many run a job, the caller's included; 0 = the hardware's threads.
  explicit WorkerPool(int threads = 1);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// The threads that run a job, the caller's included (at least 1).
  int size() const { return size_; }

  /// job(begin, end, worker) on each chunk of [0, count), worker in [0, size()); chunks
  /// may be empty when count < size().
  void run(int count, const std::function<void(int begin, int end, int worker)>& job);

  /// The hardware's threads (1 if it cannot tell).
  static int hardwareThreads();

 private:
  struct Threads;
  int size_;
  std::unique_ptr<Threads> threads_;  // empty when size_ == 1
};

}  // namespace coopt
