#pragma once
// Policy evaluation shared by the algorithm families: play N episodes on a fresh single env with the
// evaluation seed and collect their statistics.

#include <torch/types.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "envs/episode_log.h"
#include "envs/registry.h"
#include "envs/vector_env.h"

namespace ivrl::agents {

/// Agent steps evaluation allows per requested episode before it stops with the episodes finished so far.
inline constexpr std::int64_t kMaxEvalStepsPerEpisode = 20000;

/// Chooses one action per observation of obs [N, obs...]; starts[i] != 0 where obs i is its episode's first.
using PolicyFn = std::function<std::vector<int>(const torch::Tensor& obs, const std::vector<std::uint8_t>& starts)>;
/// Sees the env after each step (the batch holds the next observation, or the next episode's first).
using StepObserver = std::function<void(const envs::VectorEnv& env, const std::vector<std::uint8_t>& batch)>;

/// Plays `episodes` episodes of `env_config` with `policy`, stopping early (with fewer episodes) after
/// episodes × kMaxEvalStepsPerEpisode steps (a scenario without a timeout could otherwise run forever) or once
/// a stop signal arrived (StopSignals::requested(): the caller then keeps nothing of a cut-short evaluation).
envs::EpisodeLog evaluate_policy(const PolicyFn& policy, const envs::EnvConfig& env_config, int episodes,
                                 std::uint64_t seed, const StepObserver& observer = nullptr);

}  // namespace ivrl::agents
