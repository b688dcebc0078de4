#include "coopt/worker_pool.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

namespace coopt {

struct WorkerPool::Threads {
  explicit Threads(int count) : pool(static_cast<std::size_t>(count)) {}
  boost::asio::thread_pool pool;
  // The chunks of the current run() still going, and the first exception among them.
  std::mutex mutex;
  std::condition_variable finished;
  int pending = 0;
  std::exception_ptr error;
};

int WorkerPool::hardwareThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

WorkerPool::WorkerPool(int threads) : size_(threads == 0 ? hardwareThreads() : threads) {
  if (threads < 0) throw std::invalid_argument("threads must be 0 (the hardware's) or more (got " + std::to_string(threads) + ")");
  if (size_ > 1) threads_ = std::make_unique<Threads>(size_ - 1);
}

WorkerPool::~WorkerPool() {
  if (threads_) threads_->pool.join();
}

void WorkerPool::run(int count, const std::function<void(int, int, int)>& job) {
  const auto chunk = [&](int k) { return static_cast<int>(static_cast<long long>(count) * k / size_); };
  if (!threads_) {
    job(0, count, 0);
    return;
  }
  Threads& t = *threads_;
  {
    const std::lock_guard<std::mutex> lock(t.mutex);
    t.pending = size_ - 1;
    t.error = nullptr;
  }
  for (int k = 1; k < size_; ++k) {
    boost::asio::post(t.pool, [&, k] {
      std::exception_ptr error;
      try {
        job(chunk(k), chunk(k + 1), k);
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(t.mutex);
      if (error && !t.error) t.error = error;
      if (--t.pending == 0) t.finished.notify_one();
    });
  }
  std::exception_ptr own;
  try {
    job(chunk(0), chunk(1), 0);
  } catch (...) {
    own = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(t.mutex);
  t.finished.wait(lock, [&] { return t.pending == 0; });
  if (own) std::rethrow_exception(own);
  if (t.error) std::rethrow_exception(t.error);
}

}  // namespace coopt
