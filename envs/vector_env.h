#pragma once
// N environments stepped together on a fixed-size thread pool. Observations go straight into a
// caller-owned contiguous batch buffer [N, obs...]; rewards, utilities and done flags into arrays the
// VectorEnv owns. A finished env is reset at once (auto-reset): the batch then holds the new episode's
// first observation, while final_observation(i) and episode(i) keep the finished one. Each env's episode
// seeds come from one seed and the env's index, so results do not depend on the thread count. With more
// than one thread, each step fans out to the pool or runs inline, whichever is faster now
// (core/fan_out_choice.h): beside a busy process a fork-join step can cost far more than the work. A step
// allocates nothing.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/fan_out_choice.h"
#include "core/span.h"
#include "core/thread_pool.h"
#include "envs/env.h"

namespace ivrl::envs {

/// Builds env number `index` of a VectorEnv.
using EnvFactory = std::function<std::unique_ptr<Env>(int index)>;

struct VectorEnvOptions {
  int num_envs = 1;              ///< N, the number of envs
  int num_threads = 1;           ///< threads stepping them, the caller's included
  std::uint64_t seed = 0;        ///< the one seed every episode seed derives from
  bool record_actions = false;   ///< keep each env's actions since its episode began, so restore() works
  bool adaptive_fan_out = true;  ///< step inline while that is faster than the pool (false: always the pool)
};

/// What restore() needs to rebuild one env exactly: which episode it is in and the actions taken in it.
struct EnvEpisodeState {
  std::int64_t episodes_started = 0;  ///< episodes started so far, the current one included
  std::vector<int> actions;           ///< the current episode's actions so far
};

class VectorEnv {
 public:
  VectorEnv(const EnvFactory& factory, const VectorEnvOptions& options);

  const EnvSpec& spec() const { return spec_; }
  int num_envs() const { return num_envs_; }
  int num_threads() const { return pool_.size(); }
  /// How steps were divided between the pool and the calling thread so far.
  const FanOutChoice& fan_out_choice() const { return fan_out_; }
  /// Bytes of the batch buffer reset() and step() write: N × spec().obs_bytes().
  std::size_t batch_bytes() const { return obs_bytes_ * static_cast<std::size_t>(num_envs_); }

  /// Starts a fresh episode in every env; writes the first observations into `batch`.
  void reset(Span<std::uint8_t> batch);
  /// Steps env i with actions[i] (N actions, each in [0, num_actions)); writes next observations.
  void step(Span<const int> actions, Span<std::uint8_t> batch);

  /// Native rewards of the last step, [N].
  Span<const float> rewards() const { return {rewards_.data(), rewards_.size()}; }
  /// Utilities of the last step, [N, K] row-major.
  Span<const float> utilities() const { return {utilities_.data(), utilities_.size()}; }
  /// 1 where the last step ended the episode by termination, [N].
  Span<const std::uint8_t> terminated() const { return {terminated_.data(), terminated_.size()}; }
  /// 1 where the last step ended the episode by the time limit, [N].
  Span<const std::uint8_t> truncated() const { return {truncated_.data(), truncated_.size()}; }
  bool done(int env) const { return terminated_[idx(env)] != 0 || truncated_[idx(env)] != 0; }
  /// The episode env `env` finished in the last step; valid when done(env).
  const EpisodeStats& episode(int env) const { return episodes_[idx(env)]; }
  /// The last observation of the episode env `env` finished in the last step; valid when done(env).
  Span<const std::uint8_t> final_observation(int env) const {
    return {final_obs_.data() + idx(env) * obs_bytes_, obs_bytes_};
  }
  /// Env `env` itself, read-only (e.g. for a scripted policy that reads a game's state between steps).
  const Env& env(int env) const { return *envs_[idx(env)]; }
  /// Episodes env `env` has started since construction (the first reset counts as one).
  std::int64_t episodes_started(int env) const { return episode_counts_[idx(env)]; }

  /// Every env's episode state (needs record_actions).
  std::vector<EnvEpisodeState> episode_states() const;
  /// Rebuilds every env's current episode from its seed by replaying its recorded actions, writing the
  /// observations into `batch`: the envs are deterministic, so this restores them bit for bit (a
  /// checkpoint need not know an env's internals). Throws EnvError if a replay ends its episode early.
  void restore(const std::vector<EnvEpisodeState>& states, Span<std::uint8_t> batch);

 private:
  static std::size_t idx(int env) { return static_cast<std::size_t>(env); }
  void check_batch(Span<std::uint8_t> batch) const;
  void reset_env(int env, Span<std::uint8_t> batch);
  void step_env(int env, int action, Span<std::uint8_t> batch);
  ObsSlot slot(Span<std::uint8_t> batch, int env) const { return batch.subspan(idx(env) * obs_bytes_, obs_bytes_); }

  std::vector<std::unique_ptr<Env>> envs_;
  EnvSpec spec_;
  int num_envs_;
  std::size_t obs_bytes_;
  std::size_t num_utilities_;
  std::uint64_t seed_;
  ThreadPool pool_;
  std::vector<float> rewards_;
  std::vector<float> utilities_;
  std::vector<std::uint8_t> terminated_;
  std::vector<std::uint8_t> truncated_;
  std::vector<EpisodeStats> episodes_;
  std::vector<std::uint8_t> final_obs_;
  std::vector<std::int64_t> episode_counts_;
  bool record_actions_;
  bool adaptive_fan_out_;
  FanOutChoice fan_out_;
  std::vector<std::vector<int>> actions_;  ///< per env, the current episode's actions (record_actions)
};

/// Seed of episode number `episode` (0-based) of env `env` under the VectorEnv seed `seed`.
std::uint64_t episode_seed(std::uint64_t seed, int env, std::int64_t episode);

}  // namespace ivrl::envs
