#include "envs/throughput.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/rng.h"
#include "core/statistics.h"

namespace ivrl::envs {

namespace {
// Random actions are drawn before timing, so the measurement is the env's cost alone.
constexpr std::size_t kActionRows = 1024;

std::int64_t run_steps(VectorEnv& env, std::int64_t batches, const std::vector<int>& actions,
                       std::vector<std::uint8_t>& batch) {
  const auto n = static_cast<std::size_t>(env.num_envs());
  std::int64_t episodes = 0;
  for (std::int64_t t = 0; t < batches; ++t) {
    const std::size_t row = static_cast<std::size_t>(t) % kActionRows;
    env.step(Span<const int>(actions.data() + row * n, n), batch);
    for (int i = 0; i < env.num_envs(); ++i) episodes += env.done(i) ? 1 : 0;
  }
  return episodes;
}
}  // namespace

ThroughputResult measure_throughput(VectorEnv& env, const ThroughputOptions& options) {
  if (options.steps < 1 || options.repeats < 1) {
    throw std::invalid_argument("measure_throughput: steps and repeats must be positive");
  }
  const auto n = static_cast<std::size_t>(env.num_envs());
  Rng rng(options.seed);
  std::vector<int> actions(kActionRows * n);
  for (int& action : actions) action = static_cast<int>(rng.below(static_cast<std::uint32_t>(env.spec().num_actions)));
  std::vector<std::uint8_t> batch(env.batch_bytes());
  env.reset(batch);

  const std::int64_t batches = std::max<std::int64_t>(1, options.steps / env.num_envs());
  run_steps(env, std::max<std::int64_t>(1, batches / 10), actions, batch);

  ThroughputResult result;
  result.steps_per_repeat = batches * env.num_envs();
  for (int r = 0; r < options.repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    result.episodes += run_steps(env, batches, actions, batch);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.samples.push_back(static_cast<double>(batches) * static_cast<double>(n) / seconds);
  }
  result.agent_steps_per_s = median(result.samples);
  const auto [slowest, fastest] = std::minmax_element(result.samples.begin(), result.samples.end());
  result.frames_per_s = result.agent_steps_per_s * env.spec().frame_skip;
  result.min_agent_steps_per_s = *slowest;
  result.max_agent_steps_per_s = *fastest;
  return result;
}

}  // namespace ivrl::envs
