#include "coopt/worker_pool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace coopt {
namespace {

// Spin on `changed` (a cheap load) for kSpinMicroseconds, checking the clock every 64
// tries; true if it came true in that time.
template <typename Changed>
bool spinUntil(const Changed& changed) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(WorkerPool::kSpinMicroseconds);
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (changed()) return true;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();  // leave the core's pipeline to others while we wait
#endif
    }
    if (std::chrono::steady_clock::now() >= until) return changed();
  }
}

}  // namespace

// One job at a time: the caller publishes it by bumping `generation` (release), each pool
// thread runs its chunk and counts `pending` down (release); the caller waits for 0
// (acquire). The job's fields are written only while no chunk runs. A thread that stops
// spinning sleeps on a condition variable; the changes are made under `mutex` so that no
// wake-up is lost between a sleeper's last look and its wait.
struct WorkerPool::Threads {
  std::vector<std::thread> threads;
  std::atomic<unsigned> generation{0};
  std::atomic<int> pending{0};
  bool stop = false;
  Chunk chunk = nullptr;
  const void* job = nullptr;
  int count = 0;
  int grain = 0;                // 0: one fixed chunk per thread; else pieces of `grain` items
  std::atomic<int> next{0};     // the first item no thread has taken yet (pieces only)

  // Thread k's share of the job: its fixed chunk, or pieces taken until none is left.
  void work(int k, int size) {
    if (grain == 0) {
      chunk(job, chunkBegin(count, k, size), chunkBegin(count, k + 1, size), k);
      return;
    }
    for (;;) {
      const int begin = next.fetch_add(grain, std::memory_order_relaxed);
      if (begin >= count) return;
      chunk(job, begin, std::min(count, begin + grain), k);
    }
  }
  std::mutex mutex;
  std::condition_variable job_posted, jobs_done;
  std::exception_ptr error;  // the first chunk's exception among the pool threads'

  void post() {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      generation.fetch_add(1, std::memory_order_release);
    }
    job_posted.notify_all();
  }
  void waitForJob(unsigned seen) {
    const auto posted = [&] { return generation.load(std::memory_order_acquire) != seen; };
    if (spinUntil(posted)) return;
    std::unique_lock<std::mutex> lock(mutex);
    job_posted.wait(lock, posted);
  }
  void finishChunk() {
    if (pending.fetch_sub(1, std::memory_order_acq_rel) != 1) return;
    { const std::lock_guard<std::mutex> lock(mutex); }  // a caller between its look and its wait
    jobs_done.notify_one();
  }
  void waitForChunks() {
    const auto done = [&] { return pending.load(std::memory_order_acquire) == 0; };
    if (spinUntil(done)) return;
    std::unique_lock<std::mutex> lock(mutex);
    jobs_done.wait(lock, done);
  }
};

int WorkerPool::hardwareThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

WorkerPool::WorkerPool(int threads) : size_(threads == 0 ? hardwareThreads() : threads) {
  if (threads < 0) throw std::invalid_argument("threads must be 0 (the hardware's) or more (got " + std::to_string(threads) + ")");
  if (size_ == 1) return;
  threads_ = std::make_unique<Threads>();
  Threads& t = *threads_;
  for (int k = 1; k < size_; ++k)
    t.threads.emplace_back([&t, k, size = size_] {
      unsigned seen = 0;
      for (;;) {
        t.waitForJob(seen);
        seen = t.generation.load(std::memory_order_acquire);
        if (t.stop) return;
        try {
          t.work(k, size);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(t.mutex);
          if (!t.error) t.error = std::current_exception();
        }
        t.finishChunk();
      }
    });
}

WorkerPool::~WorkerPool() {
  if (!threads_) return;
  threads_->stop = true;
  threads_->post();
  for (std::thread& thread : threads_->threads) thread.join();
}

void WorkerPool::runChunks(int count, int grain, Chunk chunk, const void* job) {
  if (!threads_) {
    chunk(job, 0, count, 0);
    return;
  }
  Threads& t = *threads_;
  t.chunk = chunk;
  t.job = job;
  t.count = count;
  t.grain = grain;
  t.next.store(0, std::memory_order_relaxed);
  t.error = nullptr;
  t.pending.store(size_ - 1, std::memory_order_relaxed);
  t.post();
  std::exception_ptr own;
  try {
    t.work(0, size_);
  } catch (...) {
    own = std::current_exception();
  }
  t.waitForChunks();
  if (own) std::rethrow_exception(own);
  if (t.error) std::rethrow_exception(t.error);
}

}  // namespace coopt
