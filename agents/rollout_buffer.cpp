#include "agents/rollout_buffer.h"

#include <torch/torch.h>

#include <stdexcept>

namespace ivrl::agents {

RolloutBuffer::RolloutBuffer(RolloutBufferOptions options) : options_(std::move(options)) {
  if (options_.steps < 1 || options_.num_envs < 1 || options_.num_utilities < 1 || options_.num_weights < 0 ||
      options_.state_size < 0) {
    throw std::invalid_argument("RolloutBuffer: steps, envs and utilities must be positive");
  }
  const std::int64_t t = options_.steps;
  const std::int64_t n = options_.num_envs;
  const std::int64_t k = options_.num_utilities;
  std::vector<std::int64_t> obs_shape = {t, n};
  obs_shape.insert(obs_shape.end(), options_.obs_shape.begin(), options_.obs_shape.end());
  obs_ = torch::zeros(obs_shape, options_.pixels ? torch::kUInt8 : torch::kFloat32);
  actions_ = torch::zeros({t, n}, torch::kInt64);
  log_probs_ = torch::zeros({t, n});
  values_ = torch::zeros({t, n, k});
  rewards_ = torch::zeros({t, n, k});
  terminated_ = torch::zeros({t, n});
  truncated_ = torch::zeros({t, n});
  final_values_ = torch::zeros({t, n, k});
  advantages_ = torch::zeros({t, n, k});
  returns_ = torch::zeros({t, n, k});
  if (options_.num_weights > 0) weights_ = torch::zeros({t, n, options_.num_weights});
  if (options_.state_size > 0) state_ = torch::zeros({n, options_.state_size});
}

void RolloutBuffer::record_state(const torch::Tensor& state) {
  if (!state_.defined()) throw std::invalid_argument("RolloutBuffer: states are stored only when state_size > 0");
  torch::NoGradGuard no_grad;
  state_.copy_(state);
}

torch::Tensor RolloutBuffer::dones() const {
  return torch::clamp(terminated_ + truncated_, 0, 1);
}

torch::Tensor RolloutBuffer::episode_starts() const {
  torch::Tensor starts = torch::zeros({options_.steps, options_.num_envs});
  if (options_.steps > 1) starts.slice(0, 1).copy_(dones().slice(0, 0, options_.steps - 1));
  return starts;
}

void RolloutBuffer::add_bonus(const torch::Tensor& bonus) {
  if (bonus.dim() != 2 || bonus.size(0) != options_.steps || bonus.size(1) != options_.num_envs) {
    throw std::invalid_argument("RolloutBuffer: a bonus must be [T, N]");
  }
  torch::NoGradGuard no_grad;
  rewards_.add_(bonus.to(torch::kFloat32).unsqueeze(2));
}

void RolloutBuffer::record_action(int t, const torch::Tensor& obs, const torch::Tensor& actions,
                                  const torch::Tensor& log_probs, const torch::Tensor& values,
                                  const torch::Tensor& weights) {
  if (t < 0 || t >= options_.steps) throw std::out_of_range("RolloutBuffer: step out of range");
  if (weights.defined() != (options_.num_weights > 0)) {
    throw std::invalid_argument("RolloutBuffer: weights are stored exactly when num_weights > 0");
  }
  torch::NoGradGuard no_grad;
  obs_[t].copy_(obs);
  actions_[t].copy_(actions);
  log_probs_[t].copy_(log_probs);
  values_[t].copy_(values);
  if (weights.defined()) weights_[t].copy_(weights);
}

void RolloutBuffer::record_outcome(int t, const torch::Tensor& rewards, const torch::Tensor& terminated,
                                   const torch::Tensor& truncated, const torch::Tensor& final_values) {
  if (t < 0 || t >= options_.steps) throw std::out_of_range("RolloutBuffer: step out of range");
  torch::NoGradGuard no_grad;
  rewards_[t].copy_(rewards);
  terminated_[t].copy_(terminated);
  truncated_[t].copy_(truncated);
  final_values_[t].copy_(final_values);
}

void RolloutBuffer::add(int t, const torch::Tensor& obs, const torch::Tensor& actions, const torch::Tensor& log_probs,
                        const torch::Tensor& values, const torch::Tensor& rewards, const torch::Tensor& terminated,
                        const torch::Tensor& truncated, const torch::Tensor& final_values,
                        const torch::Tensor& weights) {
  record_action(t, obs, actions, log_probs, values, weights);
  record_outcome(t, rewards, terminated, truncated, final_values);
}

void RolloutBuffer::compute(const torch::Tensor& last_values, double gamma, double lambda) {
  torch::NoGradGuard no_grad;
  torch::Tensor next_value = last_values.to(torch::kFloat32);
  torch::Tensor next_advantage = torch::zeros_like(next_value);
  for (int t = options_.steps - 1; t >= 0; --t) {
    const torch::Tensor term = terminated_[t].unsqueeze(1);
    const torch::Tensor trunc = truncated_[t].unsqueeze(1);
    const torch::Tensor done = torch::clamp(term + trunc, 0, 1);
    // After an episode end the "next" state is the final observation: worth 0 if terminated, its value if
    // truncated; nothing of the next episode leaks back.
    const torch::Tensor bootstrap = (1 - done) * next_value + trunc * final_values_[t];
    const torch::Tensor delta = rewards_[t] + gamma * bootstrap - values_[t];
    const torch::Tensor advantage = delta + gamma * lambda * (1 - done) * next_advantage;
    advantages_[t].copy_(advantage);
    next_advantage = advantage;
    next_value = values_[t];
  }
  returns_.copy_(advantages_ + values_);
}

}  // namespace ivrl::agents
