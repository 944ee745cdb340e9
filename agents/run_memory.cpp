#include "agents/run_memory.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "core/memory.h"

namespace ivrl::agents {

namespace {

std::uint64_t obs_elements(const envs::EnvSpec& spec) {
  std::uint64_t n = 1;
  for (const std::int64_t d : spec.obs_shape) n *= static_cast<std::uint64_t>(std::max<std::int64_t>(d, 1));
  return n;
}

// One env's own buffers: the render (and its depth and label planes), the frame pipeline and its stack, the
// batch slice and the final observation.
std::uint64_t bytes_per_env(const TrainConfig& config, const envs::EnvSpec& spec) {
  const std::uint64_t obs_bytes = obs_elements(spec) * (spec.obs_type == envs::ObsType::kPixels ? 1 : 4);
  if (!envs::is_scenario(config.env)) return 4 * obs_bytes + 4096;
  const auto& game = config.env.game;
  const std::uint64_t pixels = static_cast<std::uint64_t>(game.width) * static_cast<std::uint64_t>(game.height);
  const std::uint64_t render = pixels * (game.format == "rgb" ? 3 : 1);
  const std::uint64_t planes = pixels * ((game.depth ? 4 : 0) + (game.labels ? 1 : 0));
  return 3 * render + planes + 4 * obs_bytes + (256 << 10);
}

}  // namespace

std::string MemoryEstimate::describe(const std::string& buffer_name) const {
  return fmt::format("envs {} + {} {} + updates {} = {}", format_bytes(envs), buffer_name, format_bytes(buffer),
                     format_bytes(update), format_bytes(total()));
}

MemoryEstimate estimate_run_memory(const TrainConfig& config, const envs::EnvSpec& spec) {
  MemoryEstimate estimate;
  const auto n = static_cast<std::uint64_t>(config.num_envs);
  estimate.envs = (n + 1) * bytes_per_env(config, spec);  // + the evaluation env
  const std::uint64_t elements = obs_elements(spec);
  const bool pixels = spec.obs_type == envs::ObsType::kPixels;
  const auto k = static_cast<std::uint64_t>(spec.num_utilities());
  const std::uint64_t float_sample = elements * 4 * 3;  // the input as floats, its activations and gradients
  if (is_dqn_family(config.algo)) {
    const auto stack = static_cast<std::uint64_t>(config.env.frames.enabled ? config.env.frames.stack : 1);
    const std::uint64_t frame = elements / std::max<std::uint64_t>(stack, 1) * (pixels ? 1 : 4);
    const auto capacity =
        static_cast<std::uint64_t>(std::max<std::int64_t>(config.dqn.buffer_size, 4 * config.num_envs));
    estimate.buffer = capacity * (frame + 9 + 8 * k);
    estimate.update = static_cast<std::uint64_t>(config.dqn.batch_size) * 2 * float_sample;
  } else {
    const std::uint64_t samples = static_cast<std::uint64_t>(config.ac.n_steps) * n;
    estimate.buffer = samples * (elements * (pixels ? 1 : 4) + 4 * (3 * k + 8));
    const std::uint64_t minibatch =
        config.ac.method == "ppo" ? samples / static_cast<std::uint64_t>(std::max(config.ac.minibatches, 1)) : samples;
    estimate.update = std::max<std::uint64_t>(minibatch, 1) * float_sample;
  }
  return estimate;
}

void check_run_memory(const TrainConfig& config, const envs::EnvSpec& spec, std::uint64_t available) {
  const MemoryEstimate estimate = estimate_run_memory(config, spec);
  if (estimate.total() <= available) return;
  const bool dqn = is_dqn_family(config.algo);
  throw UsageError(fmt::format(
      "this run would allocate about {} ({}), more than the {} of memory available; lower {}--num-envs (now {}){}",
      format_bytes(estimate.total()), estimate.describe(dqn ? "replay buffer" : "rollout buffer"),
      format_bytes(available), dqn ? fmt::format("dqn.buffer_size (now {}) or ", config.dqn.buffer_size) : "",
      config.num_envs, dqn ? "" : fmt::format(" or ac.n_steps (now {})", config.ac.n_steps)));
}

}  // namespace ivrl::agents
