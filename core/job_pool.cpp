#include "core/job_pool.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include "core/error.h"

namespace ivrl {

JobPool::JobPool(std::vector<JobSpec> jobs, int max_running)
    : jobs_(std::move(jobs)), max_running_(static_cast<std::size_t>(max_running)) {
  if (max_running < 1) throw std::invalid_argument("JobPool: max_running must be at least 1");
}

std::vector<JobEnd> JobPool::step(double seconds) {
  std::vector<JobEnd> ended;
  while (!stopped_ && next_ < jobs_.size() && running_.size() < max_running_) {
    const std::size_t index = next_++;
    try {
      if (jobs_[index].before_start) {
        if (std::string why = jobs_[index].before_start(); !why.empty()) throw Error(std::move(why));
      }
      ChildOptions options;
      options.log_path = jobs_[index].log_path;
      options.env = jobs_[index].env;
      running_.push_back(Running{index, ChildProcess::start(jobs_[index].argv, options)});
    } catch (const std::exception& e) {  // any: a job that cannot start is reported, never lost
      JobEnd end;
      end.index = index;
      end.start_error = e.what();
      ended.push_back(std::move(end));
    }
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    for (auto it = running_.begin(); it != running_.end();) {
      if (const std::optional<ExitStatus> exit = it->child.poll()) {
        ended.push_back(JobEnd{it->index, *exit, ""});
        it = running_.erase(it);
      } else {
        ++it;
      }
    }
    if (!ended.empty() || running_.empty() || std::chrono::steady_clock::now() >= deadline) return ended;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void JobPool::stop(int sig) {
  stopped_ = true;
  for (const Running& r : running_) r.child.signal(sig);
}

bool JobPool::finished() const {
  return running_.empty() && (stopped_ || next_ == jobs_.size());
}

std::vector<std::size_t> JobPool::running() const {
  std::vector<std::size_t> indices;
  for (const Running& r : running_) indices.push_back(r.index);
  return indices;
}

}  // namespace ivrl
