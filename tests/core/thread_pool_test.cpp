#include "core/thread_pool.h"

#include <pthread.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/error.h"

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

// Threads that cannot all start (a pids cgroup, an address-space limit) are an error, not a hang: unwinding
// used to destroy the condition variable the started workers waited on (pthread_cond_destroy blocked).
TEST(ThreadPool, ThreadsThatCannotStartAreAnErrorAndTheStartedOnesAreJoined) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan's shadow memory does not live with an address-space limit";
#else
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::alarm(20);  // a hang ends as SIGALRM
    long pages = 0;
    std::ifstream("/proc/self/statm") >> pages;
    const rlim_t now = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
    pthread_attr_t attributes;
    pthread_attr_init(&attributes);
    pthread_attr_setstacksize(&attributes, std::size_t{1} << 30);  // 1 GiB stacks: about three fit below
    pthread_setattr_default_np(&attributes);
    const rlimit limit{now + (rlim_t{7} << 29), now + (rlim_t{7} << 29)};
    ::setrlimit(RLIMIT_AS, &limit);
    try {
      ThreadPool pool(16);
      ::_exit(3);
    } catch (const IoError& e) {
      ::_exit(std::string(e.what()).rfind("cannot start 15 threads (", 0) == 0 && e.exit_code() == 1 ? 0 : 4);
    } catch (...) {
      ::_exit(5);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
#endif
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
