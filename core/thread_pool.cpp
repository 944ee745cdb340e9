#include "core/thread_pool.h"

#include <fmt/format.h>

#include <stdexcept>
#include <string>
#include <system_error>

#include "core/error.h"
#include "core/usable_cores.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define IVRL_CPU_RELAX() _mm_pause()
#else
#define IVRL_CPU_RELAX() std::this_thread::yield()
#endif

namespace ivrl {

namespace {
// About 50 µs of spinning before a worker sleeps: longer than the gap between two VectorEnv steps, far
// shorter than a training update, so workers never burn a core while torch runs.
constexpr int kSpinIterations = 20000;

// Tells the workers waiting on `wake` to stop (under `mutex`) and joins every one of `threads`.
void stop_and_join(std::mutex& mutex, bool& stop, std::condition_variable& wake, std::vector<std::thread>& threads) {
  {
    std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  wake.notify_all();
  for (std::thread& thread : threads) thread.join();
}
}  // namespace

ThreadPool::ThreadPool(int num_threads) : num_threads_(num_threads) {
  if (num_threads < 1) {
    throw std::invalid_argument("ThreadPool needs at least one thread, got " + std::to_string(num_threads));
  }
  // Spinning only pays while every thread has a core; oversubscribed, a spinner steals the core that the
  // thread it waits for needs.
  spin_iterations_ = num_threads <= usable_cores() ? kSpinIterations : 0;
  threads_.reserve(static_cast<std::size_t>(num_threads - 1));
  try {
    for (int worker = 1; worker < num_threads; ++worker) threads_.emplace_back([this, worker] { worker_loop(worker); });
  } catch (const std::system_error& e) {
    // The workers already started wait on wake_: stop and join them, or unwinding would destroy it under
    // them (a hang) and then joinable threads (std::terminate).
    stop_and_join(mutex_, stop_, wake_, threads_);
    throw IoError(fmt::format("cannot start {} threads ({} started): {}; lower the thread count, or raise the "
                              "process or memory limits",
                              num_threads - 1, threads_.size(), e.what()),
                  kExitFailure);
  }
}

ThreadPool::~ThreadPool() {
  stop_and_join(mutex_, stop_, wake_, threads_);
}

void ThreadPool::run_task(int worker) {
  try {
    task_(context_, worker);
  } catch (...) {
    std::lock_guard<std::mutex> lock(error_mutex_);
    if (!error_) error_ = std::current_exception();
  }
}

void ThreadPool::run(void (*task)(void*, int), void* context) {
  task_ = task;
  context_ = context;
  if (num_threads_ > 1) {
    pending_.store(num_threads_ - 1, std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> lock(mutex_);  // pairs with the sleepers' predicate check
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
  }
  run_task(0);
  for (int spins = 0; pending_.load(std::memory_order_acquire) != 0; ++spins) {
    if (spins < spin_iterations_) {
      IVRL_CPU_RELAX();
    } else {
      std::this_thread::yield();
    }
  }
  if (error_) {
    std::exception_ptr error;
    std::swap(error, error_);
    std::rethrow_exception(error);
  }
}

void ThreadPool::worker_loop(int worker) {
  std::uint64_t seen = 0;
  while (true) {
    bool ready = false;
    for (int spins = 0; spins < spin_iterations_; ++spins) {
      if (generation_.load(std::memory_order_acquire) != seen) {
        ready = true;
        break;
      }
      IVRL_CPU_RELAX();
    }
    if (!ready) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_.load(std::memory_order_acquire) != seen; });
      if (stop_) return;
    }
    seen = generation_.load(std::memory_order_acquire);
    run_task(worker);
    pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace ivrl
