#pragma once
// The innate-value reward R = w · u of the IVRL model (shared/reference/ivrl.md): the one place it is
// computed. The IV agents weigh the utilities with their needs, the baselines with fixed weights (0.25 each in
// the paper); a baseline may instead learn from the env's native reward.

#include <string>

namespace ivrl::agents {

/// Where a step's scalar reward comes from.
enum class RewardRule {
  kWeighted,  ///< w · u (the IV agents' needs, or the baselines' fixed weights)
  kNative,    ///< the env's own reward (baselines with `reward: native`)
};

/// The rule a config's `reward` value ("fixed" or "native") names; an IV agent always weighs.
RewardRule reward_rule(const std::string& reward, bool innate);

/// Σ_k weights[k]·utilities[k] over `k` utilities, summed in double.
double innate_reward(const float* weights, const float* utilities, int k);

/// One step's scalar reward under `rule`: `native`, or innate_reward(weights, utilities, k).
double step_reward(RewardRule rule, float native, const float* weights, const float* utilities, int k);

}  // namespace ivrl::agents
