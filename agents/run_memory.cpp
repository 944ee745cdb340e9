#include "agents/run_memory.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "core/error.h"
#include "core/memory.h"

namespace ivrl::agents {

namespace {

// One env's own buffers: the render (and its depth and label planes), the frame pipeline and its stack, the
// batch slice and the final observation.
std::uint64_t bytes_per_env(const TrainConfig& config, const envs::EnvSpec& spec) {
  const std::uint64_t obs_bytes = spec.obs_bytes();
  if (!envs::is_scenario(config.env)) return 4 * obs_bytes + 4096;
  const auto& game = config.env.game;
  const std::uint64_t pixels = static_cast<std::uint64_t>(game.width) * static_cast<std::uint64_t>(game.height);
  const std::uint64_t render = pixels * (game.format == "rgb" ? 3 : 1);
  const std::uint64_t planes = pixels * ((game.depth ? 4 : 0) + (game.labels ? 2 : 0));  // float depth, uint16 labels
  return 3 * render + planes + 4 * obs_bytes + (256 << 10);
}

// a * b, or the largest value when that overflows (a size estimate saturates instead of wrapping).
std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b) {
  std::uint64_t product = 0;
  return __builtin_mul_overflow(a, b, &product) ? std::numeric_limits<std::uint64_t>::max() : product;
}

// Parameters of a GRU of `units` over `features` inputs: three gates, input and recurrent weights, two biases.
std::uint64_t gru_parameters(std::uint64_t features, std::uint64_t units) {
  return 3 * (features * units + units * units + 2 * units);
}

// Parameters of the exploration bonus's two networks (agents/novelty_bonus.cpp): a small CNN on the newest plane
// (its last conv 16 channels at about 1/16 of the frame's side) or an MLP to 64, then a Linear to 256 each, the
// target's Linear to 128 features and the predictor's to 256 and 128.
std::uint64_t novelty_parameters(const envs::EnvSpec& spec) {
  std::uint64_t body = 0;
  if (spec.obs_type == envs::ObsType::kPixels && spec.obs_shape.size() == 3) {
    const auto h = static_cast<std::uint64_t>(spec.obs_shape[1]);
    const auto w = static_cast<std::uint64_t>(spec.obs_shape[2]);
    body = 16 * (h / 16 + 1) * (w / 16 + 1) * 256 + 4000;
  } else {
    body = spec.obs_elements() * 64 + 64 * 256;
  }
  return 2 * body + 256 * 128 + 256 * 256 + 256 * 128;
}

// Parameters of the network: the vector encoder's layers, or a CNN whose output grows with the frame, then
// one hidden layer per head (`heads` of them, each of `hidden` units, outputs ignored); `gru_out`, when not
// null, receives the GRU's share (the heads then read its `gru` units).
std::uint64_t parameters(const envs::EnvSpec& spec, const std::vector<std::int64_t>& mlp_hidden, std::int64_t hidden,
                         std::int64_t trunk_fc, std::uint64_t heads, std::int64_t gru = 0,
                         std::uint64_t* gru_out = nullptr) {
  std::uint64_t count = 0;
  std::uint64_t features = 0;
  if (spec.obs_type == envs::ObsType::kPixels && spec.obs_shape.size() == 3) {
    const auto h = static_cast<std::uint64_t>(spec.obs_shape[1]);
    const auto w = static_cast<std::uint64_t>(spec.obs_shape[2]);
    features = std::max<std::uint64_t>(64, 64 * (h / 8) * (w / 8) / 4);  // Nature CNN: 3136 at 84x84
    count += 2000000;                                                    // its convolutions, with margin
  } else {
    features = spec.obs_elements();
    for (const std::int64_t layer : mlp_hidden) {
      count += features * static_cast<std::uint64_t>(layer);
      features = static_cast<std::uint64_t>(layer);
    }
  }
  if (trunk_fc > 0) {
    count += features * static_cast<std::uint64_t>(trunk_fc);
    features = static_cast<std::uint64_t>(trunk_fc);
  }
  if (gru > 0) {
    *gru_out = gru_parameters(features, static_cast<std::uint64_t>(gru));
    features = static_cast<std::uint64_t>(gru);
  }
  return count + heads * features * static_cast<std::uint64_t>(std::max<std::int64_t>(hidden, 1));
}

}  // namespace

std::string MemoryEstimate::describe(const std::string& buffer_name) const {
  const std::string copies = checkpoint > 0 ? " + checkpoint copies " + format_bytes(checkpoint) : "";
  const std::string ranks = gathered > 0 ? " + other ranks' states " + format_bytes(gathered) : "";
  return fmt::format("libraries {} + envs {} + {} {} + updates {} + network {}{}{} = {}", format_bytes(process),
                     format_bytes(envs), buffer_name, format_bytes(buffer), format_bytes(update), format_bytes(network),
                     copies, ranks, format_bytes(total()));
}

MemoryEstimate estimate_run_memory(const TrainConfig& config, const envs::EnvSpec& spec, int world_size) {
  MemoryEstimate estimate;
  const auto n = static_cast<std::uint64_t>(config.num_envs);
  estimate.envs = (n + 1) * bytes_per_env(config, spec);  // + the evaluation env
  const std::uint64_t elements = spec.obs_elements();
  const bool pixels = spec.obs_type == envs::ObsType::kPixels;
  const auto k = static_cast<std::uint64_t>(spec.num_utilities());
  const std::uint64_t float_sample = elements * 4 * 3;  // the input as floats, its activations and gradients
  if (is_dqn_family(config.algo)) {
    const auto stack = static_cast<std::uint64_t>(std::max(spec.frame_stack, 1));
    const std::uint64_t frame = elements / stack * (pixels ? 1 : 4);
    const auto capacity =
        static_cast<std::uint64_t>(std::max<std::int64_t>(config.dqn.buffer_size, 4 * config.num_envs));
    estimate.buffer = saturating_product(capacity, frame + 9);
    estimate.update = static_cast<std::uint64_t>(config.dqn.batch_size) * 2 * float_sample;
    // Parameters, gradients, Adam's two moments and the target network: 5 copies of 4 bytes.
    estimate.network = 20 * parameters(spec, config.dqn.mlp_hidden, config.dqn.hidden, config.dqn.trunk_fc, 2);
    if (config.checkpoint_replay) estimate.checkpoint = saturating_product(2, estimate.buffer);
  } else {
    const std::uint64_t samples = static_cast<std::uint64_t>(config.ac.n_steps) * n;
    estimate.buffer = samples * (elements * (pixels ? 1 : 4) + 4 * (4 * k + 8));
    const std::uint64_t minibatch =
        config.ac.method == "ppo" ? samples / static_cast<std::uint64_t>(std::max(config.ac.minibatches, 1)) : samples;
    estimate.update = std::max<std::uint64_t>(minibatch, 1) * float_sample;
    const std::uint64_t trunks = config.ac.trunk == "separate" ? 3 : 1;
    std::uint64_t gru = 0;
    estimate.network =
        16 * trunks *
        parameters(spec, config.ac.mlp_hidden, config.ac.hidden, config.ac.trunk_fc, 3, config.ac.gru, &gru);
    // The recurrent core also keeps its weights' transposes and per-sequence gradient products: 40 bytes per
    // GRU parameter in all (measured: peak RSS on CartPole with ac.gru 1024 and 2048).
    estimate.network += 40 * gru;
    if (config.ac.novelty > 0) estimate.network += 16 * novelty_parameters(spec);
  }
  // Another rank's state: its replay (when checkpointed) and its network's parameters and moments.
  const std::uint64_t rank_state =
      (is_dqn_family(config.algo) && config.checkpoint_replay ? estimate.buffer : 0) + estimate.network;
  estimate.gathered = saturating_product(static_cast<std::uint64_t>(std::max(world_size, 1) - 1), rank_state);
  return estimate;
}

std::uint64_t machine_memory(const TrainConfig& config, const envs::EnvSpec& spec, const MachineShare& share) {
  const auto others = static_cast<std::uint64_t>(std::max(share.ranks_here, 1) - (share.rank0_here ? 1 : 0));
  std::uint64_t need = saturating_product(others, estimate_run_memory(config, spec, 1).total());
  if (share.rank0_here) {
    const std::uint64_t rank0 = estimate_run_memory(config, spec, share.world_size).total();
    if (__builtin_add_overflow(need, rank0, &need)) return std::numeric_limits<std::uint64_t>::max();
  }
  return need;
}

void check_run_memory(const TrainConfig& config, const envs::EnvSpec& spec, std::uint64_t available,
                      const MachineShare& share) {
  const std::uint64_t need = machine_memory(config, spec, share);
  if (need <= available) return;
  const MemoryEstimate estimate = estimate_run_memory(config, spec, share.rank0_here ? share.world_size : 1);
  const bool dqn = is_dqn_family(config.algo);
  const std::string section = dqn ? "dqn" : "ac";
  // The advice names what to lower for the largest part.
  std::string advice;
  const std::uint64_t largest = std::max(
      {estimate.envs, estimate.buffer, estimate.update, estimate.network, estimate.checkpoint, estimate.gathered});
  if (largest == estimate.gathered) {
    advice = fmt::format(
        "the world size (now {}) or dqn.buffer_size (now {}), or checkpoint without the replay buffer (--set "
        "checkpoint_replay=false): rank 0 holds every rank's state while it writes a checkpoint",
        share.world_size, config.dqn.buffer_size);
  } else if (largest == estimate.checkpoint) {
    advice = fmt::format(
        "dqn.buffer_size (now {}) or --num-envs (now {}), or checkpoint without the replay "
        "buffer (--set checkpoint_replay=false: a resume then fills it again before learning)",
        config.dqn.buffer_size, config.num_envs);
  } else if (largest == estimate.network) {
    advice = fmt::format("the network ({}.mlp_hidden, {}.hidden, {}.trunk_fc{})", section, section, section,
                         dqn ? "" : ", ac.gru");
  } else if (largest == estimate.buffer) {
    advice =
        dqn ? fmt::format("dqn.buffer_size (now {}) or --num-envs (now {})", config.dqn.buffer_size, config.num_envs)
            : fmt::format("--num-envs (now {}) or ac.n_steps (now {})", config.num_envs, config.ac.n_steps);
  } else if (largest == estimate.update) {
    advice = dqn ? fmt::format("dqn.batch_size (now {})", config.dqn.batch_size)
                 : fmt::format("--num-envs (now {}) or ac.n_steps (now {}), or raise ac.minibatches (now {})",
                               config.num_envs, config.ac.n_steps, config.ac.minibatches);
  } else {
    advice = fmt::format("--num-envs (now {}) or the render size env.game.width x height", config.num_envs);
  }
  const std::string together =
      share.ranks_here > 1 ? fmt::format(", {} for the {} ranks of this machine", format_bytes(need), share.ranks_here)
                           : "";
  throw UsageError(
      fmt::format("this run would allocate about {} ({}){}, more than the {} of memory available; lower {}",
                  format_bytes(estimate.total()), estimate.describe(dqn ? "replay buffer" : "rollout buffer"), together,
                  format_bytes(available), advice));
}

}  // namespace ivrl::agents
