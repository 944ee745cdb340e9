#pragma once
// A fixed-size pool that runs one task on every worker and waits for all of them: the fork-join step of a
// VectorEnv. The calling thread is worker 0, so a pool of 1 runs inline with no synchronisation. Workers
// spin briefly between tasks (steps arrive every few microseconds) and then sleep, so an idle pool costs
// no CPU. Dispatch allocates nothing.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ivrl {

class ThreadPool {
 public:
  /// `num_threads` ≥ 1 counts the calling thread: the pool starts num_threads − 1 workers.
  explicit ThreadPool(int num_threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return num_threads_; }

  /// Calls task(context, w) once for every worker w in [0, size()) concurrently and returns when all have
  /// returned. The first exception a task throws is rethrown here.
  void run(void (*task)(void* context, int worker), void* context);

  /// Calls fn(w) for every worker w; `fn` must outlive the call (it does: run() blocks).
  template <class Fn>
  void run_each(Fn& fn) {
    run([](void* context, int worker) { (*static_cast<Fn*>(context))(worker); }, &fn);
  }

 private:
  void worker_loop(int worker);
  void run_task(int worker);

  int num_threads_;
  int spin_iterations_;  ///< busy-wait budget before sleeping (0 when threads outnumber cores)
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  bool stop_ = false;  ///< guarded by mutex_
  void (*task_)(void*, int) = nullptr;
  void* context_ = nullptr;
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

/// The [begin, end) slice of `count` items that worker `worker` of `workers` handles (contiguous, balanced).
struct WorkRange {
  int begin;
  int end;
};
inline WorkRange work_range(int count, int workers, int worker) {
  const auto begin = static_cast<int>(static_cast<std::int64_t>(count) * worker / workers);
  const auto end = static_cast<int>(static_cast<std::int64_t>(count) * (worker + 1) / workers);
  return WorkRange{begin, end};
}

}  // namespace ivrl
