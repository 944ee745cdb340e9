#include "envs/vector_env.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "core/error.h"
#include "core/rng.h"

namespace ivrl::envs {

std::uint64_t episode_seed(std::uint64_t seed, int env, std::int64_t episode) {
  return derive_seed(derive_seed(seed, static_cast<std::uint64_t>(env)), static_cast<std::uint64_t>(episode));
}

namespace {
bool same_interface(const EnvSpec& a, const EnvSpec& b) {
  return a.obs_type == b.obs_type && a.obs_shape == b.obs_shape && a.num_actions == b.num_actions &&
         a.num_utilities() == b.num_utilities();
}
}  // namespace

VectorEnv::VectorEnv(const EnvFactory& factory, const VectorEnvOptions& options)
    : num_envs_(options.num_envs),
      seed_(options.seed),
      pool_(options.num_threads),
      record_actions_(options.record_actions),
      adaptive_fan_out_(options.adaptive_fan_out) {
  if (options.num_envs < 1) {
    throw EnvError(fmt::format("num_envs = {}: a VectorEnv needs at least one env", options.num_envs));
  }
  if (options.num_threads > options.num_envs) {
    throw EnvError(fmt::format("num_threads = {} exceeds num_envs = {}: use at most one thread per env",
                               options.num_threads, options.num_envs));
  }
  envs_.reserve(idx(num_envs_));
  for (int i = 0; i < num_envs_; ++i) {
    envs_.push_back(factory(i));
    if (i > 0 && !same_interface(envs_[0]->spec(), envs_.back()->spec())) {
      throw std::invalid_argument("VectorEnv: env " + std::to_string(i) + " has a different spec from env 0");
    }
  }
  spec_ = envs_[0]->spec();
  if (spec_.num_utilities() < 1 || spec_.num_utilities() > kMaxUtilities) {
    throw EnvError(fmt::format("env '{}' declares {} utilities; between 1 and {} are supported", spec_.name,
                               spec_.num_utilities(), kMaxUtilities));
  }
  obs_bytes_ = spec_.obs_bytes();
  num_utilities_ = idx(spec_.num_utilities());
  rewards_.assign(idx(num_envs_), 0.F);
  utilities_.assign(idx(num_envs_) * num_utilities_, 0.F);
  terminated_.assign(idx(num_envs_), 0);
  truncated_.assign(idx(num_envs_), 0);
  episodes_.assign(idx(num_envs_), EpisodeStats{});
  final_obs_.assign(batch_bytes(), 0);
  episode_counts_.assign(idx(num_envs_), 0);
  if (record_actions_) {
    // Room for a whole episode where the env's timeout bounds it (at most one action a tic, capped at 2^16 a
    // env), so recording allocates nothing mid-episode; untimed episodes past 4096 actions still grow.
    const auto tics = static_cast<std::size_t>(std::max(spec_.max_episode_tics, 0));
    const std::size_t room = std::clamp<std::size_t>(tics + 1, 4096, 65536);
    actions_.resize(idx(num_envs_));
    for (auto& actions : actions_) actions.reserve(room);
  }
}

void VectorEnv::check_batch(Span<std::uint8_t> batch) const {
  if (batch.size() != batch_bytes()) {
    throw std::invalid_argument(fmt::format("VectorEnv: batch buffer has {} bytes, needs {} ({} envs x {})",
                                            batch.size(), batch_bytes(), num_envs_, obs_bytes_));
  }
}

void VectorEnv::reset_env(int env, Span<std::uint8_t> batch) {
  const std::int64_t episode = episode_counts_[idx(env)]++;
  if (record_actions_) actions_[idx(env)].clear();
  envs_[idx(env)]->reset(episode_seed(seed_, env, episode), slot(batch, env));
}

void VectorEnv::step_env(int env, int action, Span<std::uint8_t> batch) {
  const std::size_t i = idx(env);
  const StepResult result = envs_[i]->step(action, slot(batch, env));
  if (record_actions_) actions_[i].push_back(action);
  rewards_[i] = result.reward;
  std::memcpy(&utilities_[i * num_utilities_], result.utilities.data(), num_utilities_ * sizeof(float));
  terminated_[i] = result.terminated ? 1 : 0;
  truncated_[i] = result.truncated ? 1 : 0;
  if (result.done()) {
    episodes_[i] = result.episode;
    std::memcpy(&final_obs_[i * obs_bytes_], slot(batch, env).data(), obs_bytes_);
    reset_env(env, batch);
  }
}

void VectorEnv::reset(Span<std::uint8_t> batch) {
  check_batch(batch);
  auto task = [&](int worker) {
    const WorkRange range = work_range(num_envs_, pool_.size(), worker);
    for (int env = range.begin; env < range.end; ++env) reset_env(env, batch);
  };
  pool_.run_each(task);
  std::fill(rewards_.begin(), rewards_.end(), 0.F);
  std::fill(utilities_.begin(), utilities_.end(), 0.F);
  std::fill(terminated_.begin(), terminated_.end(), 0);
  std::fill(truncated_.begin(), truncated_.end(), 0);
}

void VectorEnv::step(Span<const int> actions, Span<std::uint8_t> batch) {
  check_batch(batch);
  if (actions.size() != idx(num_envs_)) {
    throw std::invalid_argument(fmt::format("VectorEnv: {} actions given for {} envs", actions.size(), num_envs_));
  }
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (actions[i] < 0 || actions[i] >= spec_.num_actions) {
      throw EnvError(fmt::format("action {} for env {} is out of range: '{}' has actions 0..{}", actions[i], i,
                                 spec_.name, spec_.num_actions - 1));
    }
  }
  auto task = [&](int worker) {
    const WorkRange range = work_range(num_envs_, pool_.size(), worker);
    for (int env = range.begin; env < range.end; ++env) step_env(env, actions[idx(env)], batch);
  };
  if (pool_.size() == 1 || !adaptive_fan_out_) {
    pool_.run_each(task);
    return;
  }
  const bool fan_out = fan_out_.fan_out();
  const auto start = std::chrono::steady_clock::now();
  if (fan_out) {
    pool_.run_each(task);
  } else {
    for (int env = 0; env < num_envs_; ++env) step_env(env, actions[idx(env)], batch);
  }
  fan_out_.record(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

std::vector<EnvEpisodeState> VectorEnv::episode_states() const {
  if (!record_actions_) throw std::logic_error("VectorEnv::episode_states: construct with record_actions");
  std::vector<EnvEpisodeState> states(idx(num_envs_));
  for (int env = 0; env < num_envs_; ++env) states[idx(env)] = {episode_counts_[idx(env)], actions_[idx(env)]};
  return states;
}

void VectorEnv::restore(const std::vector<EnvEpisodeState>& states, Span<std::uint8_t> batch) {
  check_batch(batch);
  if (states.size() != idx(num_envs_)) {
    throw EnvError(fmt::format("restore: {} env states for {} envs", states.size(), num_envs_));
  }
  for (int env = 0; env < num_envs_; ++env) {
    const EnvEpisodeState& state = states[idx(env)];
    if (state.episodes_started < 1) throw EnvError(fmt::format("restore: env {} has started no episode", env));
    episode_counts_[idx(env)] = state.episodes_started - 1;
    reset_env(env, batch);
    for (std::size_t t = 0; t < state.actions.size(); ++t) {
      const int action = state.actions[t];
      if (action < 0 || action >= spec_.num_actions) {
        throw EnvError(fmt::format("restore: env {}'s action {} is out of range", env, action));
      }
      if (envs_[idx(env)]->step(action, slot(batch, env)).done()) {
        throw EnvError(
            fmt::format("restore: env {}'s episode ended at its step {} of {}; the env is not "
                        "deterministic or the state belongs to another env",
                        env, t + 1, state.actions.size()));
      }
    }
    if (record_actions_) actions_[idx(env)] = state.actions;
  }
  std::fill(rewards_.begin(), rewards_.end(), 0.F);
  std::fill(utilities_.begin(), utilities_.end(), 0.F);
  std::fill(terminated_.begin(), terminated_.end(), 0);
  std::fill(truncated_.begin(), truncated_.end(), 0);
}

}  // namespace ivrl::envs
