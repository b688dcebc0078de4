#include "coopt/worker_pool.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace coopt {
namespace {

// Every index of [0, count) is visited once, by the worker whose fixed, contiguous chunk
// holds it, for counts below, at and above the pool's size.
TEST(WorkerPool, VisitsEveryIndexOnceInFixedContiguousChunks) {
  for (int threads : {1, 2, 3, 5}) {
    WorkerPool pool(threads);
    ASSERT_EQ(pool.size(), threads);
    for (int count : {0, 1, 2, 4, 7, 100}) {
      for (int round = 0; round < 3; ++round) {
        std::vector<int> visits(count, 0), worker_of(count, -1);
        std::vector<int> begins(threads, -1), ends(threads, -1);
        pool.run(count, [&](int begin, int end, int worker) {
          begins[worker] = begin;
          ends[worker] = end;
          for (int i = begin; i < end; ++i) {
            ++visits[i];
            worker_of[i] = worker;
          }
        });
        for (int i = 0; i < count; ++i) EXPECT_EQ(visits[i], 1) << threads << " threads, index " << i << " of " << count;
        // Chunk k is [k count / size, (k + 1) count / size): every worker ran, in order.
        for (int k = 0; k < threads; ++k) {
          EXPECT_EQ(begins[k], static_cast<int>(static_cast<long>(count) * k / threads));
          EXPECT_EQ(ends[k], static_cast<int>(static_cast<long>(count) * (k + 1) / threads));
        }
        for (int i = 1; i < count; ++i) EXPECT_LE(worker_of[i - 1], worker_of[i]);
      }
    }
  }
}

// runBalanced: every index once, in pieces of `grain` consecutive items starting at
// multiples of it (the last shorter), each piece on one worker in range; one thread runs
// all of [0, count) in one call. After long pauses too (a thread asleep takes fewer).
TEST(WorkerPool, BalancedRunsVisitEveryIndexOnceInPieces) {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    for (int count : {0, 1, 5, 81}) {
      for (int grain : {1, 4, 100}) {
        for (int round = 0; round < 3; ++round) {
          if (round == 2) std::this_thread::sleep_for(std::chrono::microseconds(3 * WorkerPool::kSpinMicroseconds));
          std::vector<std::atomic<int>> visits(count);
          std::atomic<int> calls{0}, bad{0};
          pool.runBalanced(count, grain, [&](int begin, int end, int worker) {
            ++calls;
            if (worker < 0 || worker >= threads || (threads > 1 && begin >= end)) ++bad;
            if (threads > 1 && (begin % grain != 0 || end - begin > grain)) ++bad;
            for (int i = begin; i < end; ++i) ++visits[i];
          });
          EXPECT_EQ(bad.load(), 0) << threads << " threads, count " << count << ", grain " << grain;
          for (int i = 0; i < count; ++i) EXPECT_EQ(visits[i].load(), 1) << "index " << i << " of " << count;
          const int pieces = (count + grain - 1) / grain;
          EXPECT_EQ(calls.load(), threads == 1 ? 1 : pieces) << threads << " threads, count " << count;
        }
      }
    }
  }
  // A piece that throws: the rest finish, run rethrows, and the pool serves the next call.
  WorkerPool pool(2);
  EXPECT_THROW(pool.runBalanced(40, 4,
                                [&](int begin, int, int) {
                                  if (begin == 8) throw std::runtime_error("piece failed");
                                }),
               std::runtime_error);
  std::atomic<int> sum{0};
  pool.runBalanced(10, 3, [&](int begin, int end, int) { sum += end - begin; });
  EXPECT_EQ(sum.load(), 10);
}

TEST(WorkerPool, ZeroThreadsMeansTheHardwaresAndNegativeIsRefused) {
  EXPECT_EQ(WorkerPool(0).size(), WorkerPool::hardwareThreads());
  EXPECT_GE(WorkerPool::hardwareThreads(), 1);
  EXPECT_THROW(WorkerPool(-1), std::invalid_argument);
}

// A chunk that throws does not leave the others running: run() waits, then rethrows, and
// the pool serves the next call.
TEST(WorkerPool, RethrowsAChunksExceptionAfterEveryChunkHasFinished) {
  WorkerPool pool(3);
  for (int thrower : {0, 1, 2}) {
    std::atomic<int> finished{0};
    EXPECT_THROW(pool.run(30,
                          [&](int, int, int worker) {
                            if (worker == thrower) throw std::runtime_error("chunk failed");
                            ++finished;
                          }),
                 std::runtime_error);
    EXPECT_EQ(finished.load(), 2) << "thrower " << thrower;
  }
  int sum = 0;
  pool.run(1, [&](int begin, int end, int) {
    if (end > begin) sum += end - begin;  // the empty chunks write nothing
  });
  EXPECT_EQ(sum, 1);
}

// Jobs a few microseconds apart (the threads still watching) and after pauses longer than
// kSpinMicroseconds (the threads asleep), some throwing: every index is visited once a run,
// whichever way the threads were found. .ci/thread-sanitize runs this file under TSan.
TEST(WorkerPool, WakesForEveryJobAfterShortAndLongPauses) {
  for (int threads : {2, 3}) {
    WorkerPool pool(threads);
    std::vector<int> visits(97, 0);
    int thrown = 0;
    for (int round = 0; round < 120; ++round) {
      if (round % 3 == 0)
        std::this_thread::sleep_for(std::chrono::microseconds(round % 2 ? 2 * WorkerPool::kSpinMicroseconds : 10));
      try {
        pool.run(97, [&](int begin, int end, int worker) {
          for (int i = begin; i < end; ++i) ++visits[i];
          if (round % 40 == 7 && worker == threads - 1) throw std::runtime_error("chunk failed");
        });
      } catch (const std::runtime_error&) {
        ++thrown;
      }
    }
    for (int i = 0; i < 97; ++i) EXPECT_EQ(visits[i], 120) << threads << " threads, index " << i;
    EXPECT_EQ(thrown, 3) << threads << " threads";
  }
}

}  // namespace
}  // namespace coopt
