#include "agents/innate_reward.h"

namespace ivrl::agents {

RewardRule reward_rule(const std::string& reward, bool innate) {
  return !innate && reward == "native" ? RewardRule::kNative : RewardRule::kWeighted;
}

double innate_reward(const float* weights, const float* utilities, int k) {
  double total = 0;
  for (int j = 0; j < k; ++j) total += static_cast<double>(weights[j]) * utilities[j];
  return total;
}

double step_reward(RewardRule rule, float native, const float* weights, const float* utilities, int k) {
  return rule == RewardRule::kNative ? native : innate_reward(weights, utilities, k);
}

}  // namespace ivrl::agents
