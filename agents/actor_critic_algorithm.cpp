#include "agents/actor_critic_algorithm.h"

#include <torch/torch.h>

#include "agents/archive.h"
#include "agents/state_archive.h"
#include "agents/train_config.h"
#include "agents/training_loop.h"
#include "core/rng.h"

namespace ivrl::agents {

const std::vector<std::string>& actor_critic_metric_names() {
  static const std::vector<std::string> kNames = {"loss",       "policy_loss",   "value_loss",
                                                  "needs_loss", "entropy",       "explained_variance",
                                                  "approx_kl",  "clip_fraction", "lr"};
  return kNames;
}

namespace {

RolloutBufferOptions rollout_options(const AcConfig& config, const envs::EnvSpec& spec, int n, int values) {
  RolloutBufferOptions options;
  options.steps = config.n_steps;
  options.num_envs = n;
  options.obs_shape.assign(spec.obs_shape.begin(), spec.obs_shape.end());
  options.pixels = spec.obs_type == envs::ObsType::kPixels;
  options.num_utilities = values;
  options.num_weights = config.innate ? spec.num_utilities() : 0;
  options.state_size = config.gru;
  return options;
}

std::unique_ptr<NoveltyBonus> novelty_bonus(const TrainConfig& config, const envs::EnvSpec& spec, int n,
                                            torch::Device device) {
  if (config.ac.novelty <= 0) return nullptr;
  NoveltyBonusOptions options;
  options.obs_shape.assign(spec.obs_shape.begin(), spec.obs_shape.end());
  options.pixels = spec.obs_type == envs::ObsType::kPixels;
  options.num_envs = n;
  options.lr = config.ac.novelty_lr;
  options.gamma = config.ac.gamma;
  options.seed = derive_seed(config.seed, "novelty-init");
  options.device = device;
  return std::make_unique<NoveltyBonus>(options);
}

}  // namespace

ActorCriticAlgorithm::ActorCriticAlgorithm(const TrainConfig& config, const envs::EnvSpec& spec, int num_envs,
                                           torch::Device device)
    : config_(config.ac),
      agent_(spec, config.ac, device, config.seed),
      rollout_(rollout_options(config.ac, spec, num_envs, agent_.value_outputs())) {
  const int v = agent_.value_outputs();
  rewards_ = torch::zeros({num_envs, v});
  terminated_ = torch::zeros({num_envs});
  truncated_ = torch::zeros({num_envs});
  final_values_ = torch::zeros({num_envs, v});
  actions_ = torch::zeros({num_envs}, torch::kInt64);
  state_ = agent_.initial_state(num_envs);
  novelty_ = novelty_bonus(config, spec, num_envs, device);
  metric_names_ = actor_critic_metric_names();
  if (novelty_) metric_names_.insert(metric_names_.end(), {"novelty_loss", "bonus"});
}

const Acting& ActorCriticAlgorithm::act(const torch::Tensor& obs, const RunClock& /*clock*/) {
  if (t_ == 0 && state_.defined()) rollout_.record_state(state_);
  AcAction acted = agent_.act(obs, /*greedy=*/false, &state_);
  auto chosen = actions_.accessor<std::int64_t, 1>();
  for (std::size_t i = 0; i < acted.actions.size(); ++i) chosen[static_cast<std::int64_t>(i)] = acted.actions[i];
  rollout_.record_action(t_, obs, actions_, acted.log_probs, acted.values,
                         config_.innate ? acted.weights : torch::Tensor());
  acting_ = Acting{std::move(acted.actions), acted.weights, {}};
  return acting_;
}

void ActorCriticAlgorithm::observe(const StepBatch& step) {
  auto reward_rows = rewards_.accessor<float, 2>();
  auto term = terminated_.accessor<float, 1>();
  auto trunc = truncated_.accessor<float, 1>();
  final_obs_.clear();
  truncated_envs_.clear();
  for (int i = 0; i < step.num_envs; ++i) {
    agent_.reward(step.rewards[i], step.utilities_of(i), &reward_rows[i][0]);
    term[i] = step.terminated[i] != 0 ? 1.F : 0.F;
    trunc[i] = step.truncated[i] != 0 ? 1.F : 0.F;
    if (step.truncated[i] != 0 && step.terminated[i] == 0) {
      truncated_envs_.push_back(i);
      final_obs_.push_back(step.final_obs[static_cast<std::size_t>(i)]);
    }
  }
  // A truncated episode's last reward is bootstrapped from the value of the observation it ended on.
  // (A recurrent policy reads it with the state the episode reached.)
  final_values_.zero_();
  if (!truncated_envs_.empty()) {
    const torch::Tensor states =
        state_.defined() ? state_.index_select(0, torch::tensor(truncated_envs_, torch::kInt64)) : torch::Tensor();
    const torch::Tensor values = agent_.values(torch::stack(final_obs_), states);
    for (std::size_t j = 0; j < truncated_envs_.size(); ++j) final_values_[truncated_envs_[j]].copy_(values[j]);
  }
  rollout_.record_outcome(t_, rewards_, terminated_, truncated_, final_values_);
  if (state_.defined()) {
    for (int i = 0; i < step.num_envs; ++i) {
      if (step.done(i)) state_[i].zero_();  // the next episode starts from nothing
    }
  }
  ++t_;
}

void ActorCriticAlgorithm::update(const torch::Tensor& obs, const RunClock& clock) {
  if (novelty_) rollout_.add_bonus(config_.novelty * novelty_->rollout_bonus(rollout_.obs(), obs, rollout_.dones()));
  rollout_.compute(agent_.values(obs, state_), config_.gamma, config_.gae_lambda);
  last_ = agent_.update(rollout_, static_cast<double>(clock.steps) / static_cast<double>(clock.total_steps));
  t_ = 0;
  ++updates_;
  check_finite(last_.loss, "actor-critic loss", clock.steps);
}

std::vector<double> ActorCriticAlgorithm::metrics() const {
  std::vector<double> row = {last_.loss,       last_.policy_loss,   last_.value_loss,
                             last_.needs_loss, last_.entropy,       last_.explained_variance,
                             last_.approx_kl,  last_.clip_fraction, last_.lr};
  if (novelty_) row.insert(row.end(), {novelty_->last_loss(), config_.novelty * novelty_->last_bonus()});
  return row;
}

std::vector<int> ActorCriticAlgorithm::greedy(const torch::Tensor& obs, const std::vector<std::uint8_t>& starts) {
  agent_.begin_episodes(eval_state_, obs.size(0), starts);
  return agent_.act(obs, /*greedy=*/true, &eval_state_).actions;
}

void ActorCriticAlgorithm::save(Archive& archive) {
  agent_.save_state(archive.add_child("agent"));
  if (state_.defined()) put_tensor(archive, "recurrent_state", state_);
  if (novelty_) novelty_->save(archive.add_child("novelty"));
}

void ActorCriticAlgorithm::load(const Archive& archive, const torch::Tensor& /*obs*/, std::int64_t steps) {
  agent_.load_state(archive.child("agent"));
  if (state_.defined()) get_tensor(archive, "recurrent_state", state_);
  if (novelty_) novelty_->load(archive.child("novelty"));  // a checkpoint without it: CheckpointError
  t_ = 0;
  updates_ = steps / (static_cast<std::int64_t>(config_.n_steps) * rewards_.size(0));  // one per full rollout
}

void ActorCriticAlgorithm::set_gradient_reducer(GradientReducer* reducer) {
  agent_.set_gradient_reducer(reducer);
  if (novelty_) novelty_->set_gradient_reducer(reducer);
}

std::vector<torch::Tensor> ActorCriticAlgorithm::replicated_tensors() {
  std::vector<torch::Tensor> tensors = Algorithm::replicated_tensors();
  if (novelty_) {
    for (const torch::Tensor& t : novelty_->parameters()) tensors.push_back(t);
  }
  return tensors;
}

}  // namespace ivrl::agents
