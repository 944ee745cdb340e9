#include "core/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace ivrl {
namespace {

TEST(ThreadPool, RunsEveryWorkerExactlyOncePerRun) {
  for (int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    std::vector<std::atomic<int>> calls(static_cast<std::size_t>(threads));
    for (int run = 0; run < 2000; ++run) {
      auto task = [&](int worker) { calls[static_cast<std::size_t>(worker)].fetch_add(1); };
      pool.run_each(task);
    }
    for (auto& count : calls) EXPECT_EQ(count.load(), 2000);
  }
}

TEST(ThreadPool, WorkersSeeTheCallersWritesAndViceVersa) {
  ThreadPool pool(4);
  std::vector<long> data(4000, 0);
  for (int run = 1; run <= 200; ++run) {
    auto task = [&](int worker) {
      const WorkRange range = work_range(4000, 4, worker);
      for (int i = range.begin; i < range.end; ++i) data[static_cast<std::size_t>(i)] += run;
    };
    pool.run_each(task);
  }
  for (long value : data) EXPECT_EQ(value, 200 * 201 / 2);
}

TEST(ThreadPool, SleepingWorkersWakeUp) {
  ThreadPool pool(2);
  std::atomic<int> total{0};
  for (int run = 0; run < 3; ++run) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // past the spin phase
    auto task = [&](int) { total.fetch_add(1); };
    pool.run_each(task);
  }
  EXPECT_EQ(total.load(), 6);
}

TEST(ThreadPool, RethrowsTheTasksException) {
  ThreadPool pool(3);
  auto failing = [](int worker) {
    if (worker == 2) throw std::runtime_error("worker 2 failed");
  };
  EXPECT_THROW(pool.run_each(failing), std::runtime_error);
  std::atomic<int> total{0};
  auto counting = [&](int) { total.fetch_add(1); };
  pool.run_each(counting);  // the pool is still usable
  EXPECT_EQ(total.load(), 3);
}

TEST(ThreadPool, RejectsZeroThreads) {
  EXPECT_THROW(ThreadPool(0), std::invalid_argument);
}

TEST(WorkRange, CoversEveryItemOnceInBalancedSlices) {
  for (int count : {0, 1, 7, 64, 100}) {
    for (int workers : {1, 2, 3, 8}) {
      int next = 0;
      for (int w = 0; w < workers; ++w) {
        const WorkRange range = work_range(count, workers, w);
        EXPECT_EQ(range.begin, next);
        EXPECT_LE(range.end - range.begin, count / workers + 1);
        next = range.end;
      }
      EXPECT_EQ(next, count);
    }
  }
}

}  // namespace
}  // namespace ivrl
