#include "agents/dqn.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <cmath>
#include <limits>

#include "agents/innate_reward.h"
#include "agents/state_archive.h"
#include "core/config.h"
#include "core/error.h"

namespace ivrl::agents {

void DqnConfig::describe(ConfigSchema& schema) {
  schema.add("double_q", &double_q, "Double DQN targets");
  schema.add("dueling", &dueling, "dueling head V + A - mean A");
  schema.add("innate", &innate, "IV-DQN: needs and utility heads, innate reward w.u");
  schema.add("n_step", &n_step, "n-step returns").min(1).max(100);
  schema.add("gamma", &gamma, "discount").min(0).max(1);
  schema.add("lr", &lr, "Adam learning rate").greater_than(0).max(1);
  schema.add("batch_size", &batch_size, "transitions per update").min(1).max(65536);
  schema.add("buffer_size", &buffer_size, "replay capacity in transitions").min(16);
  schema.add("learning_starts", &learning_starts, "agent steps before the first update").min(0);
  schema.add("train_freq", &train_freq, "agent steps between updates").min(1);
  schema.add("gradient_steps", &gradient_steps, "updates each time").min(1).max(100000);
  schema.add("target_update", &target_update, "hard copies or soft blends").choices({"hard", "soft"});
  schema.add("target_update_interval", &target_update_interval, "agent steps between hard copies").min(1);
  schema.add("tau", &tau, "soft target update rate").greater_than(0).max(1);
  schema.add("loss", &loss, "TD loss").choices({"huber", "mse"});
  schema.add("max_grad_norm", &max_grad_norm, "gradient-norm clip (0: none)").min(0);
  schema.add("epsilon_schedule", &epsilon_schedule, "decay by steps (linear) or episodes (exponential)")
      .choices({"steps", "episodes"});
  schema.add("epsilon_start", &epsilon_start, "initial epsilon").min(0).max(1);
  schema.add("epsilon_end", &epsilon_end, "final epsilon").min(0).max(1);
  schema.add("epsilon_fraction", &epsilon_fraction, "steps schedule: fraction of the run spent decaying")
      .greater_than(0)
      .max(1);
  schema.add("epsilon_episodes", &epsilon_episodes, "episodes schedule: decay constant in episodes").greater_than(0);
  schema.add("hidden", &hidden, "head hidden size (0: linear heads)").min(0).max(65536);
  schema.add("cnn", &cnn, "pixel encoder").choices(networks::cnn_names());
  schema.add("trunk_fc", &trunk_fc, "a fully connected layer closing the encoder, shared by the heads (0: none)")
      .min(0)
      .max(65536);
  schema.add("mlp_hidden", &mlp_hidden, "encoder layer sizes for vector observations").min(1).max(65536).max_items(16);
  schema.add("reward", &reward, "baselines: fixed weights over the utilities, or the native reward")
      .choices({"fixed", "native"});
  schema.add("fixed_weight", &fixed_weight, "baselines: the weight on every utility").min(0);
}

DqnAgent::DqnAgent(const envs::EnvSpec& spec, const DqnConfig& config, torch::Device device, std::uint64_t seed)
    : config_(config),
      device_(device),
      num_actions_(spec.num_actions),
      num_utilities_(spec.num_utilities()),
      rng_(derive_seed(seed, "dqn")),
      reward_rule_(agents::reward_rule(config.reward, config.innate)),
      huber_(config.loss != "mse"),
      epsilon_by_episodes_(config.epsilon_schedule == "episodes") {
  torch::manual_seed(derive_seed(seed, "dqn-init"));
  networks::EncoderOptions encoder = networks::encoder_options(spec, config.mlp_hidden, config.cnn);
  encoder.fc = config.trunk_fc;
  online_ = networks::make_value_network(networks::ValueNetworkOptions{std::move(encoder), num_actions_, num_utilities_,
                                                                       config.hidden, config.dueling, config.innate});
  online_->module().to(device_);
  target_ = online_->clone();
  optimizer_ = std::make_unique<torch::optim::Adam>(network().parameters(), torch::optim::AdamOptions(config.lr));
  fixed_weights_ = torch::full({num_utilities_}, config.fixed_weight, torch::kFloat32);
}

torch::nn::Module& DqnAgent::network() {
  return online_->module();
}

torch::nn::Module& DqnAgent::target_network() {
  return target_->module();
}

torch::Tensor DqnAgent::q_values(const torch::Tensor& obs) {
  torch::NoGradGuard no_grad;
  return online_->forward(obs.to(device_)).q;
}

Acting DqnAgent::act(const torch::Tensor& obs, double epsilon) {
  // Inference mode: no autograd bookkeeping at all (version counters, views); the outputs are only read.
  torch::InferenceMode inference;
  const std::int64_t n = obs.size(0);
  Acting out;
  out.actions.resize(static_cast<std::size_t>(n));
  const networks::ValueOutput values = online_->forward(obs.to(device_));
  const torch::Tensor greedy = values.q.argmax(1).to(torch::kCPU);
  // The needs W(s) of IV-DQN, else the baselines' fixed weights.
  const torch::Tensor needs =
      values.weights.defined() ? values.weights.to(torch::kCPU) : fixed_weights_.expand({n, num_utilities_}).clone();
  torch::Tensor acted = needs;  // a copy once exploration draws its own weights
  const auto greedy_a = greedy.accessor<std::int64_t, 1>();
  for (std::int64_t i = 0; i < n; ++i) {
    if (epsilon > 0 && rng_.uniform() < epsilon) {  // greedy acting draws nothing from the RNG
      out.actions[static_cast<std::size_t>(i)] = static_cast<int>(rng_.below(static_cast<std::uint32_t>(num_actions_)));
      if (config_.innate) {
        // The needs-behaviour distribution's exploration: random weights softmax(x), x ~ U[0, 1)^K.
        torch::Tensor x = torch::empty({num_utilities_}, torch::kFloat32);
        for (int k = 0; k < num_utilities_; ++k) x[k] = static_cast<float>(rng_.uniform());
        if (acted.is_same(needs)) acted = needs.clone();
        acted[i] = torch::softmax(x, 0);
      }
    } else {
      out.actions[static_cast<std::size_t>(i)] = static_cast<int>(greedy_a[i]);
    }
  }
  out.weights = acted;
  out.needs = needs;
  return out;
}

float DqnAgent::reward(float native, const float* utilities, const float* weights) const {
  return static_cast<float>(step_reward(reward_rule_, native, weights, utilities, num_utilities_));
}

DqnMetrics DqnAgent::update(const ReplayBatch& sampled) {
  const ReplayBatch batch = sampled.to(device_);  // the buffer lives on the host
  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor next_target = target_->forward(batch.next_obs).q;
    torch::Tensor next_value;
    if (config_.double_q) {
      const torch::Tensor best = online_->forward(batch.next_obs).q.argmax(1, /*keepdim=*/true);
      next_value = next_target.gather(1, best).squeeze(1);
    } else {
      next_value = std::get<0>(next_target.max(1));
    }
    target = batch.returns + batch.discount * next_value;
  }
  const torch::Tensor q = online_->forward(batch.obs).q.gather(1, batch.actions.unsqueeze(1)).squeeze(1);
  const torch::Tensor loss = huber_ ? torch::smooth_l1_loss(q, target) : torch::mse_loss(q, target);
  optimizer_->zero_grad();
  loss.backward();
  const bool world_finite = average_gradients_finite(reducer_, network().parameters());
  if (config_.max_grad_norm > 0) {
    torch::nn::utils::clip_grad_norm_(network().parameters(), config_.max_grad_norm);
  }
  optimizer_->step();
  DqnMetrics metrics;
  metrics.loss = world_finite ? loss.item<double>() : std::numeric_limits<double>::quiet_NaN();
  metrics.q_mean = q.mean().item<double>();
  metrics.target_mean = target.mean().item<double>();
  return metrics;
}

void DqnAgent::update_target(double tau) {
  torch::NoGradGuard no_grad;
  const auto source = online_->module().parameters();
  auto destination = target_->module().parameters();
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (tau >= 1.0) {
      destination[i].copy_(source[i]);
    } else {
      destination[i].mul_(1.0 - tau).add_(source[i], tau);
    }
  }
}

double DqnAgent::epsilon(std::int64_t steps, std::int64_t episodes, std::int64_t total_steps) const {
  const double start = config_.epsilon_start;
  const double end = config_.epsilon_end;
  if (epsilon_by_episodes_) {
    return end + (start - end) * std::exp(-static_cast<double>(episodes) / config_.epsilon_episodes);
  }
  const double decay_steps = std::max(1.0, config_.epsilon_fraction * static_cast<double>(total_steps));
  const double progress = std::min(1.0, static_cast<double>(steps) / decay_steps);
  return start + (end - start) * progress;
}

void DqnAgent::save(const std::string& path) {
  save_module(network(), path);
}

void DqnAgent::load(const std::string& path) {
  load_module(network(), path);
  update_target(1.0);
}

void DqnAgent::save_state(Archive& archive) {
  write_module(archive.add_child("network"), network());
  write_module(archive.add_child("target"), target_->module());
  write_optimizer(archive.add_child("optimizer"), *optimizer_);
  put_rng(archive, "rng", rng_);
}

void DqnAgent::load_state(const Archive& archive) {
  read_module(archive.child("network"), network());
  read_module(archive.child("target"), target_->module());
  read_optimizer(archive.child("optimizer"), *optimizer_);
  get_rng(archive, "rng", rng_);
}

}  // namespace ivrl::agents
