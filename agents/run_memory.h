#pragma once
// What a training run will allocate, estimated from its config before anything is built, so a run that
// cannot fit is refused with the numbers instead of dying in the allocator half-way. Torch-free.

#include <cstdint>
#include <limits>
#include <string>

#include "agents/train_config.h"
#include "envs/env_spec.h"

namespace ivrl::agents {

/// The main allocations of a run, in bytes: an estimate of its peak resident memory (measured on Defend the
/// Center, 3000 steps: DQN paper preset 1.01 GB estimated, before its checkpoint copies, / 1.01 GB peak RSS,
/// PPO tuned 358 / 351 MB, A2C tuned 275 / 240 MB, PPO paper 317 / 386 MB).
struct MemoryEstimate {
  std::uint64_t process = 200000000;  ///< LibTorch, OpenCV and the process itself (measured: about 200 MB)
  std::uint64_t envs = 0;             ///< the training and evaluation envs: render buffers, frame stacks, batch slices
  std::uint64_t buffer = 0;           ///< the replay buffer (DQN family) or the rollout buffer (actor-critics)
  std::uint64_t update = 0;           ///< one update's batch as floats with its activations and gradients
  std::uint64_t network = 0;          ///< parameters with their gradients, optimizer moments and target copy
  /// DQN family with checkpoint_replay: while a checkpoint is written (or read on resume) the replay buffer
  /// exists twice more, as the archive's tensors and as state.pt's bytes (measured: tuned DQN on Defend the
  /// Center, a full 20,000-slot buffer of 141 MB, checkpointed: peak RSS 632 MB, 358 MB with
  /// checkpoint_replay false; estimated 698 and 415 MB)
  std::uint64_t checkpoint = 0;
  /// Rank 0 of a world of W: the other W − 1 ranks' states (each a replay buffer with checkpoint_replay, and
  /// its network with optimizer moments), which it holds at once while it writes or reads a checkpoint.
  std::uint64_t gathered = 0;

  /// The sum, saturating at the largest value (a hostile size must not wrap round to a small one).
  std::uint64_t total() const {
    std::uint64_t sum = 0;
    for (const std::uint64_t part : {process, envs, buffer, update, network, checkpoint, gathered}) {
      if (__builtin_add_overflow(sum, part, &sum)) return std::numeric_limits<std::uint64_t>::max();
    }
    return sum;
  }
  /// "libraries 200 MB + envs 1.2 GB + replay buffer 7.1 GB + updates 30 MB + network 20 MB = 8.5 GB", with
  /// "+ checkpoint copies 14.1 GB" after the network where there are any.
  std::string describe(const std::string& buffer_name) const;
};

/// The estimate for `config` on an env with `spec`, for rank 0 of a world of `world_size` (1: a single run).
MemoryEstimate estimate_run_memory(const TrainConfig& config, const envs::EnvSpec& spec, int world_size = 1);

/// Where this machine's ranks stand in their world: how many share its memory, and whether rank 0 (which
/// gathers every rank's state at a checkpoint) is one of them.
struct MachineShare {
  int world_size = 1;      ///< ranks in the world
  int ranks_here = 1;      ///< ranks on this machine (--nproc, or torchrun's LOCAL_WORLD_SIZE)
  bool rank0_here = true;  ///< rank 0 is one of them
};

/// What the ranks of this machine need together: rank 0's estimate (when here) and the others'.
std::uint64_t machine_memory(const TrainConfig& config, const envs::EnvSpec& spec, const MachineShare& share);

/// Throws UsageError naming the estimate, the memory available and what to lower when the ranks of this
/// machine (one, for a single run) would need more than `available` bytes together.
void check_run_memory(const TrainConfig& config, const envs::EnvSpec& spec, std::uint64_t available,
                      const MachineShare& share = {});

}  // namespace ivrl::agents
