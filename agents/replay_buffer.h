#pragma once
// Experience replay for the DQN family. Each of N envs writes into its own ring of capacity / N slots in
// time order; a slot holds the newest frame of the observation at that time plus the transition taken from
// it (action, the scalar reward learned from: native, fixed-weight or innate, terminated, truncated).
// Stacked observations and next observations are rebuilt from consecutive slots at sample time, so a frame
// is stored once (1 M transitions of 4×84×84 cost ≤ 7.1 GB). An episode end spends one extra slot on the
// final observation, which truncation bootstraps from. n-step returns are summed at sample time.

#include <torch/types.h>

#include <cstdint>
#include <vector>

#include "core/rng.h"

namespace ivrl::agents {

class Archive;

struct ReplayBufferOptions {
  std::int64_t capacity = 100000;         ///< slots over all envs
  int num_envs = 1;                       ///< parallel writers, one ring each
  int num_actions = 1;                    ///< actions are in [0, num_actions) (a checkpoint's are checked)
  std::vector<std::int64_t> frame_shape;  ///< one frame: [C, H, W] for pixels, [D] for vectors
  int stack = 1;                          ///< frames per observation, oldest first along dim 0
  bool pixels = false;                    ///< uint8 frames (true) or float vectors (false)
  torch::Device device = torch::kCPU;     ///< where the storage lives and batches are returned
};

/// A sampled batch; tensors on the buffer's device.
struct ReplayBatch {
  torch::Tensor obs;       ///< [B, stack·C, H, W] uint8 or [B, D] float
  torch::Tensor actions;   ///< [B] int64
  torch::Tensor returns;   ///< [B] float: Σ_{i<n} γ^i r_{t+i}
  torch::Tensor next_obs;  ///< [B, ...] observation n steps later (or the episode's final one)
  torch::Tensor discount;  ///< [B] float: γ^m where m ≤ n steps were summed; 0 after termination

  /// The batch on `device` (no copy for tensors already there).
  ReplayBatch to(torch::Device device) const;
};

class ReplayBuffer {
 public:
  explicit ReplayBuffer(ReplayBufferOptions options);

  /// Records the first observation of an episode of env `env` (obs: one observation, stack frames).
  void start_episode(int env, const torch::Tensor& obs);
  /// Records `obs` as env `env`'s observation in the middle of an episode whose earlier frames are not
  /// stored (a resume without the stored buffer): all its stack frames are written, oldest first, so the
  /// next transitions' stacks hold them rather than the newest one repeated.
  void resume_episode(int env, const torch::Tensor& obs);
  /// Records the transition taken from env `env`'s last recorded observation and the observation it led
  /// to: `next_obs` when the episode goes on, else `final_obs` (the episode's last observation), after
  /// which call start_episode with the next episode's first observation.
  void add(int env, std::int64_t action, float reward, bool terminated, bool truncated,
           const torch::Tensor& next_or_final_obs);

  /// Uniformly samples `batch` transitions with `n_step`-step returns discounted by `gamma`. Throws Error
  /// (exit 1) when too few transitions can be sampled.
  ReplayBatch sample(std::int64_t batch, int n_step, double gamma, Rng& rng) const;

  /// Transitions that can be sampled with 1-step returns.
  std::int64_t size() const;
  /// Bytes of storage per slot (frames and transition fields).
  std::int64_t bytes_per_slot() const;
  const ReplayBufferOptions& options() const { return options_; }

  /// Writes the slots written so far (not the whole preallocated rings) and the rings' positions (a
  /// checkpoint's optional part).
  void save(Archive& archive) const;
  /// Restores what save() wrote into a buffer of the same options. Throws CheckpointError on a mismatch or on
  /// values no run writes (an env that never started an episode, positions past 2^62, actions outside [0, num_actions),
  /// unknown flags, rewards that are not finite).
  void load(const Archive& archive);

 private:
  enum Flags : std::uint8_t { kTransition = 1, kTerminated = 2, kTruncated = 4, kEpisodeStart = 8 };
  std::int64_t slot(int env, std::int64_t t) const { return env * ring_ + t % ring_; }
  /// Slots of env `env`'s ring written so far (its first ones: a ring fills from slot 0).
  std::int64_t filled(int env) const;
  void write_frame(int env, std::int64_t t, const torch::Tensor& obs, int frame = -1);
  /// True when transition (env, t) and everything its n-step return and stacks need are still stored.
  bool sampleable(int env, std::int64_t t, int n_step) const;
  /// Flat slot indices [stack] of the observation at (env, t), clamped at its episode's first frame.
  void stack_indices(int env, std::int64_t t, std::int64_t* out) const;
  /// Throws CheckpointError when env `env`'s stored actions, rewards or flags hold values no run writes.
  void check_fields(int env, const torch::Tensor& actions, const torch::Tensor& rewards,
                    const torch::Tensor& flags) const;

  ReplayBufferOptions options_;
  std::int64_t ring_;  ///< slots per env
  std::int64_t frame_elements_;
  torch::Tensor frames_;               ///< [N·ring, frame...]
  torch::Tensor actions_;              ///< [N·ring] int32
  torch::Tensor rewards_;              ///< [N·ring] float
  std::vector<std::uint8_t> flags_;    ///< [N·ring] Flags, kept on the host for sampling decisions
  std::vector<std::int64_t> head_;     ///< per env: time index of the last written frame (−1: none)
  std::vector<std::int64_t> written_;  ///< per env: frames written so far
};

}  // namespace ivrl::agents
