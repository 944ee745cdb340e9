#pragma once
// What a training run will allocate, estimated from its config before anything is built, so a run that
// cannot fit is refused with the numbers instead of dying in the allocator half-way. Torch-free.

#include <cstdint>
#include <string>

#include "agents/train_config.h"
#include "envs/env_spec.h"

namespace ivrl::agents {

/// The main allocations of a run, in bytes (an estimate: within about a factor of 1.5 of what is allocated).
struct MemoryEstimate {
  std::uint64_t envs = 0;    ///< the training and evaluation envs: render buffers, frame stacks, batch slices
  std::uint64_t buffer = 0;  ///< the replay buffer (DQN family) or the rollout buffer (actor-critics)
  std::uint64_t update = 0;  ///< one update's batch as floats with its activations and gradients

  std::uint64_t total() const { return envs + buffer + update; }
  /// "envs 1.2 GB + replay buffer 7.1 GB + updates 30 MB = 8.3 GB".
  std::string describe(const std::string& buffer_name) const;
};

/// The estimate for `config` on an env with `spec`.
MemoryEstimate estimate_run_memory(const TrainConfig& config, const envs::EnvSpec& spec);

/// Throws UsageError naming the estimate, the memory available and what to lower when the run would need
/// more than `available` bytes.
void check_run_memory(const TrainConfig& config, const envs::EnvSpec& spec, std::uint64_t available);

}  // namespace ivrl::agents
