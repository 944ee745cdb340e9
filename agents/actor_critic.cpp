#include "agents/actor_critic.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "agents/innate_reward.h"
#include "agents/state_archive.h"
#include "core/config.h"
#include "core/error.h"
#include "networks/chunked_gradients.h"

namespace ivrl::agents {

void AcConfig::describe(ConfigSchema& schema) {
  schema.add("method", &method, "a2c (one update per rollout) or ppo (clipped surrogate, minibatch epochs)")
      .choices({"a2c", "ppo"});
  schema.add("innate", &innate, "IV-A2C/IV-PPO: needs head, per-utility critic, innate advantage w.A");
  schema.add("n_steps", &n_steps, "rollout length per env").min(1).max(100000);
  schema.add("gamma", &gamma, "discount").min(0).max(1);
  schema.add("gae_lambda", &gae_lambda, "GAE lambda (1: n-step returns)").min(0).max(1);
  schema.add("optimizer", &optimizer, "optimizer").choices({"adam", "rmsprop"});
  schema.add("lr", &lr, "actor learning rate (and a shared trunk's)").greater_than(0).max(1);
  schema.add("critic_lr", &critic_lr, "critic learning rate (0: lr)").min(0).max(1);
  schema.add("needs_lr", &needs_lr, "needs learning rate (0: lr)").min(0).max(1);
  schema.add("optimizer_eps", &optimizer_eps, "Adam/RMSprop epsilon").greater_than(0);
  schema.add("rmsprop_alpha", &rmsprop_alpha, "RMSprop smoothing constant").greater_than(0).max(1);
  schema.add("anneal_lr", &anneal_lr, "learning rates fall linearly to 0 over the run");
  schema.add("ent_coef", &ent_coef, "entropy bonus coefficient").min(0);
  schema.add("anneal_ent_coef", &anneal_ent_coef, "the entropy bonus falls linearly to 0 over the run");
  schema
      .add("entropy_reduction", &entropy_reduction,
           "entropy bonus over an update batch: mean, or sum (the reference A2C's: n_steps x the mean)")
      .choices({"mean", "sum"});
  schema.add("vf_coef", &vf_coef, "critic loss coefficient").min(0);
  schema.add("needs_coef", &needs_coef, "needs loss coefficient").min(0);
  schema.add("max_grad_norm", &max_grad_norm, "gradient-norm clip (0: none)").min(0);
  schema.add("actor_objective", &actor_objective, "policy term: log_prob (unbiased) or prob (the paper's form)")
      .choices({"log_prob", "prob"});
  schema.add("epochs", &epochs, "PPO: passes over each rollout").min(1).max(1000);
  schema.add("minibatches", &minibatches, "PPO: minibatches per pass").min(1).max(65536);
  schema.add("clip_range", &clip_range, "PPO: probability-ratio clip").greater_than(0).max(1);
  schema.add("clip_range_vf", &clip_range_vf, "PPO: value clip around the old values (0: none)").min(0);
  schema.add("normalize_advantage", &normalize_advantage, "PPO: normalise advantages per minibatch");
  schema
      .add("update_chunks", &update_chunks,
           "each update batch's gradient as this many chunks' on the torch threads, one thread each, summed in "
           "order: faster on few cores, and the same bits for any torch_threads (1: one pass on torch's threads)")
      .min(1)
      .max(4096);
  schema.add("trunk", &trunk, "one encoder shared by the heads, or one per head").choices({"shared", "separate"});
  schema.add("cnn", &cnn, "pixel encoder").choices(networks::cnn_names());
  schema.add("trunk_fc", &trunk_fc, "a fully connected layer closing each trunk (0: none)").min(0).max(65536);
  schema.add("hidden", &hidden, "head hidden size (0: linear heads)").min(0).max(65536);
  schema
      .add("gru", &gru,
           "GRU units after the shared trunk: a recurrent policy that remembers past frames, trained on whole "
           "env sequences (0: none)")
      .min(0)
      .max(4096);
  schema
      .add("novelty", &novelty,
           "exploration bonus: this times the novelty of each step's next observation (random network "
           "distillation, normalised), added to the reward the agent learns from (0: none)")
      .min(0)
      .max(1000);
  schema.add("novelty_lr", &novelty_lr, "the novelty predictor's Adam learning rate").greater_than(0).max(1);
  schema.add("mlp_hidden", &mlp_hidden, "encoder layer sizes for vector observations").min(1).max(65536).max_items(16);
  schema.add("reward", &reward, "baselines: fixed weights over the utilities, or the native reward")
      .choices({"fixed", "native"});
  schema.add("fixed_weight", &fixed_weight, "baselines: the weight on every utility").min(0);
}

/// A rollout flattened to B = T·N samples, on the agent's device.
struct ActorCriticAgent::Batch {
  torch::Tensor obs;         ///< [B, obs...]
  torch::Tensor actions;     ///< [B]
  torch::Tensor log_probs;   ///< [B] at acting time
  torch::Tensor values;      ///< [B, V] at acting time
  torch::Tensor advantages;  ///< [B, V]
  torch::Tensor returns;     ///< [B, V]
  torch::Tensor weights;     ///< [B, K] the needs weights acted with (IV variants; undefined for the baselines)
  torch::Tensor starts;      ///< [B] 1 where an episode starts (recurrent: B = T·N time-major; else undefined)
  torch::Tensor state;       ///< [N, H] the GRU state before the sequences' first step (recurrent only)

  /// The per-sample tensors with `f` applied (undefined ones stay undefined); the state is kept as it is.
  template <typename F>
  Batch map(F f) const {
    const auto apply = [&](const torch::Tensor& t) { return t.defined() ? f(t) : torch::Tensor(); };
    return Batch{apply(obs),     apply(actions), apply(log_probs), apply(values), apply(advantages),
                 apply(returns), apply(weights), apply(starts),    state};
  }
  Batch slice(std::int64_t begin, std::int64_t end) const {
    return map([&](const torch::Tensor& t) { return t.slice(0, begin, end); });
  }
  Batch select(const torch::Tensor& index) const {
    return map([&](const torch::Tensor& t) { return t.index_select(0, index); });
  }
  /// Recurrent: the number of env sequences.
  std::int64_t sequences() const { return state.size(0); }
  /// Recurrent: the rows (t·N + n, time-major) of the sequences `envs`, in that order at every step.
  torch::Tensor rows_of(const std::vector<std::int64_t>& envs) const {
    const std::int64_t n = sequences();
    const std::int64_t steps = obs.size(0) / n;
    std::vector<std::int64_t> rows;
    rows.reserve(static_cast<std::size_t>(steps) * envs.size());
    for (std::int64_t t = 0; t < steps; ++t) {
      for (const std::int64_t env : envs) rows.push_back(t * n + env);
    }
    return torch::tensor(rows, torch::kInt64).to(obs.device());
  }
  /// Recurrent: the whole sequences `envs` (selected by `rows` = rows_of(envs)) with their start states.
  Batch sequences_of(const std::vector<std::int64_t>& envs, const torch::Tensor& rows) const {
    Batch part = select(rows);
    part.state = state.index_select(0, torch::tensor(envs, torch::kInt64).to(state.device()));
    return part;
  }
};

namespace {

/// first, first + 1, ..., last − 1.
std::vector<std::int64_t> range(std::int64_t first, std::int64_t last) {
  std::vector<std::int64_t> out(static_cast<std::size_t>(std::max<std::int64_t>(0, last - first)));
  std::iota(out.begin(), out.end(), first);
  return out;
}

/// 0, 1, ..., n − 1 in an order drawn from `rng` (Fisher-Yates, from the back).
std::vector<std::int64_t> shuffled(std::int64_t n, Rng& rng) {
  std::vector<std::int64_t> order = range(0, n);
  for (std::size_t i = order.size() - 1; i > 0 && i < order.size(); --i) {
    std::swap(order[i], order[rng.below(static_cast<std::uint32_t>(i + 1))]);
  }
  return order;
}

}  // namespace

ActorCriticAgent::ActorCriticAgent(const envs::EnvSpec& spec, const AcConfig& config, torch::Device device,
                                   std::uint64_t seed)
    : config_(config),
      device_(device),
      num_actions_(spec.num_actions),
      num_utilities_(spec.num_utilities()),
      rng_(derive_seed(seed, "actor-critic")),
      entropy_sum_(config.entropy_reduction == "sum"),
      prob_objective_(config.actor_objective == "prob"),
      ppo_(config.method == "ppo"),
      reward_rule_(agents::reward_rule(config.reward, config.innate)) {
  torch::manual_seed(derive_seed(seed, "actor-critic-init"));
  networks::ActorCriticOptions options;
  options.encoder = networks::encoder_options(spec, config.mlp_hidden, config.cnn);
  options.encoder.fc = config.trunk_fc;
  options.num_actions = num_actions_;
  options.num_utilities = num_utilities_;
  options.hidden = config.hidden;
  options.shared_trunk = config.trunk == "shared";
  options.memory = config.gru;
  networks::ParameterGroups groups;
  if (config.innate) {
    innate_ = networks::IvActorCritic(options);
    innate_->to(device_);
    groups = innate_->parameter_groups();
  } else {
    plain_ = networks::ActorCritic(options);
    plain_->to(device_);
    groups = plain_->parameter_groups();
  }
  std::vector<std::pair<std::vector<torch::Tensor>, double>> group_lrs = {
      {groups.actor, config.lr}, {groups.critic, config.critic_lr > 0 ? config.critic_lr : config.lr}};
  if (!groups.needs.empty()) group_lrs.emplace_back(groups.needs, config.needs_lr > 0 ? config.needs_lr : config.lr);
  std::vector<torch::optim::OptimizerParamGroup> param_groups;
  for (auto& [params, lr] : group_lrs) {
    base_lrs_.push_back(lr);
    if (config.optimizer == "adam") {
      param_groups.emplace_back(
          params, std::make_unique<torch::optim::AdamOptions>(torch::optim::AdamOptions(lr).eps(config.optimizer_eps)));
    } else {
      param_groups.emplace_back(
          params, std::make_unique<torch::optim::RMSpropOptions>(
                      torch::optim::RMSpropOptions(lr).eps(config.optimizer_eps).alpha(config.rmsprop_alpha)));
    }
  }
  if (config.optimizer == "adam") {
    optimizer_ = std::make_unique<torch::optim::Adam>(std::move(param_groups),
                                                      torch::optim::AdamOptions(config.lr).eps(config.optimizer_eps));
  } else {
    optimizer_ = std::make_unique<torch::optim::RMSprop>(
        std::move(param_groups),
        torch::optim::RMSpropOptions(config.lr).eps(config.optimizer_eps).alpha(config.rmsprop_alpha));
  }
  fixed_weights_ = torch::full({num_utilities_}, config.fixed_weight, torch::kFloat32);
}

ActorCriticAgent::~ActorCriticAgent() = default;

torch::nn::Module& ActorCriticAgent::network() {
  return config_.innate ? static_cast<torch::nn::Module&>(*innate_) : *plain_;
}

networks::ActorCriticOutput ActorCriticAgent::forward(const torch::Tensor& obs, const torch::Tensor& state,
                                                      const torch::Tensor& starts) {
  if (recurrent() && !state.defined()) {
    throw std::invalid_argument("ActorCriticAgent: a recurrent policy needs its state [N, gru]");
  }
  const networks::RecurrentInput input{state.defined() ? state.to(device_) : state,
                                       starts.defined() ? starts.to(device_) : starts};
  return config_.innate ? innate_->forward(obs.to(device_), input) : plain_->forward(obs.to(device_), input);
}

torch::Tensor ActorCriticAgent::initial_state(std::int64_t n) const {
  return recurrent() ? torch::zeros({n, config_.gru}) : torch::Tensor();
}

int ActorCriticAgent::value_outputs() const {
  return config_.innate ? num_utilities_ : 1;
}

void ActorCriticAgent::begin_episodes(torch::Tensor& state, std::int64_t n,
                                      const std::vector<std::uint8_t>& starts) const {
  if (!recurrent()) return;
  if (!state.defined() || state.size(0) != n) state = initial_state(n);
  for (std::size_t i = 0; i < starts.size() && static_cast<std::int64_t>(i) < n; ++i) {
    if (starts[i] != 0) state[static_cast<std::int64_t>(i)].zero_();
  }
}

AcAction ActorCriticAgent::act(const torch::Tensor& obs, bool greedy, torch::Tensor* state) {
  torch::NoGradGuard no_grad;
  const networks::ActorCriticOutput out = forward(obs, state != nullptr ? *state : torch::Tensor());
  if (recurrent()) *state = out.hidden.to(torch::kCPU);
  const torch::Tensor log_p = torch::log_softmax(out.logits, 1).to(torch::kCPU);
  const std::int64_t n = obs.size(0);
  AcAction action;
  action.actions.resize(static_cast<std::size_t>(n));
  action.log_probs = torch::empty({n});
  const auto lp = log_p.accessor<float, 2>();
  auto chosen = action.log_probs.accessor<float, 1>();
  for (std::int64_t i = 0; i < n; ++i) {
    int mode = 0;
    for (int j = 1; j < num_actions_; ++j) mode = lp[i][j] > lp[i][mode] ? j : mode;
    int a = mode;
    if (!greedy) {
      // Inverse-CDF sampling with the agent's own generator: reproducible and independent of torch's. A u
      // past the float probabilities' sum (short of 1 by rounding) takes the mode, never an improbable last
      // action.
      const double u = rng_.uniform();
      double cumulative = 0;
      for (int j = 0; j < num_actions_; ++j) {
        cumulative += std::exp(static_cast<double>(lp[i][j]));
        if (u < cumulative) {
          a = j;
          break;
        }
      }
    }
    action.actions[static_cast<std::size_t>(i)] = a;
    chosen[i] = lp[i][a];
  }
  action.values = out.values.to(torch::kCPU);
  action.weights = config_.innate ? out.weights.to(torch::kCPU) : fixed_weights_.expand({n, num_utilities_});
  return action;
}

torch::Tensor ActorCriticAgent::values(const torch::Tensor& obs, const torch::Tensor& state) {
  torch::NoGradGuard no_grad;
  return forward(obs, state).values.to(torch::kCPU);
}

void ActorCriticAgent::reward(float native, const float* utilities, float* out) const {
  if (config_.innate) {
    std::copy(utilities, utilities + num_utilities_, out);
    return;
  }
  out[0] = static_cast<float>(
      step_reward(reward_rule_, native, fixed_weights_.data_ptr<float>(), utilities, num_utilities_));
}

void ActorCriticAgent::set_learning_rates(double scale) {
  auto& groups = optimizer_->param_groups();
  for (std::size_t i = 0; i < groups.size(); ++i) groups[i].options().set_lr(base_lrs_[i] * scale);
}

ActorCriticAgent::LossTerms ActorCriticAgent::loss_terms(const Batch& part, const torch::Tensor& advantage,
                                                         bool clipped, double ent_coef, std::int64_t batch_size) {
  const auto mean = [&](const torch::Tensor& t) { return t.sum() / static_cast<double>(batch_size); };
  const networks::ActorCriticOutput out = forward(part.obs, part.state, part.starts);
  const torch::Tensor log_p_all = torch::log_softmax(out.logits, 1);
  const torch::Tensor log_p = log_p_all.gather(1, part.actions.unsqueeze(1)).squeeze(1);
  const torch::Tensor entropy = mean(-(log_p_all.exp() * log_p_all).sum(1));

  torch::Tensor policy_loss;
  torch::Tensor ratio;
  if (clipped) {
    ratio = torch::exp(log_p - part.log_probs);
    const torch::Tensor clipped_ratio = torch::clamp(ratio, 1.0 - config_.clip_range, 1.0 + config_.clip_range);
    policy_loss = -mean(torch::min(ratio * advantage, clipped_ratio * advantage));
  } else if (prob_objective_) {
    policy_loss = -mean(advantage * log_p.exp());
  } else {
    policy_loss = -mean(advantage * log_p);
  }

  torch::Tensor value_error = (out.values - part.returns).pow(2);
  if (clipped && config_.clip_range_vf > 0) {
    const torch::Tensor clipped_values =
        part.values + torch::clamp(out.values - part.values, -config_.clip_range_vf, config_.clip_range_vf);
    value_error = torch::max(value_error, (clipped_values - part.returns).pow(2));
  }
  const torch::Tensor value_loss = mean(value_error.sum(1));

  // The bonus on the batch's mean entropy, or on its sum (the reference A2C's form, B times stronger).
  const double entropy_scale = entropy_sum_ ? static_cast<double>(batch_size) : 1.0;
  LossTerms terms;
  terms.loss = policy_loss - ent_coef * entropy_scale * entropy + config_.vf_coef * value_loss;
  if (config_.innate) {
    // The needs gradient: −π(a|s)·A_k per utility, through w only.
    const torch::Tensor needs_loss = -mean(log_p.exp().detach() * (out.weights * part.advantages).sum(1));
    terms.loss = terms.loss + config_.needs_coef * needs_loss;
    terms.needs = needs_loss.detach();
  }
  terms.policy = policy_loss.detach();
  terms.value = value_loss.detach();
  terms.entropy = entropy.detach();
  if (clipped) {
    torch::NoGradGuard no_grad;
    const torch::Tensor log_ratio = log_p.detach() - part.log_probs;
    terms.approx_kl = mean((log_ratio.exp() - 1) - log_ratio);
    terms.clip_fraction = mean(((ratio.detach() - 1).abs() > config_.clip_range).to(torch::kFloat32));
  }
  return terms;
}

AcMetrics ActorCriticAgent::step(const Batch& batch, bool clipped, double ent_coef) {
  // The scalar advantage: w·A with the weights the agent acted with (PPO's epochs move the needs head, and
  // the surrogate must score the actions by the reward they were taken for), or the baseline's one advantage;
  // normalised over the whole minibatch before it is split into chunks.
  torch::Tensor advantage = config_.innate ? (batch.weights * batch.advantages).sum(1) : batch.advantages.squeeze(1);
  if (clipped && config_.normalize_advantage && advantage.size(0) > 1) {
    advantage = (advantage - advantage.mean()) / (advantage.std() + 1e-8);
  }
  const std::int64_t size = batch.obs.size(0);
  // A recurrent batch splits into whole env sequences; a memoryless one into runs of samples.
  const std::int64_t units = recurrent() ? batch.sequences() : size;
  // Chunks run on the CPU's torch threads; on a GPU they would queue on one stream and only add launches.
  const int chunks = device_.is_cuda() ? 1 : static_cast<int>(std::min<std::int64_t>(config_.update_chunks, units));
  const std::vector<torch::Tensor> params = network().parameters();
  std::vector<LossTerms> terms(static_cast<std::size_t>(chunks));
  networks::compute_chunked_gradients(params, chunks, [&](int c) {
    const std::int64_t begin = units * c / chunks;
    const std::int64_t end = units * (c + 1) / chunks;
    LossTerms& part = terms[static_cast<std::size_t>(c)];
    if (recurrent()) {
      const std::vector<std::int64_t> envs = range(begin, end);
      const torch::Tensor rows = batch.rows_of(envs);
      part = loss_terms(batch.sequences_of(envs, rows), advantage.index_select(0, rows), clipped, ent_coef, size);
    } else {
      part = loss_terms(batch.slice(begin, end), advantage.slice(0, begin, end), clipped, ent_coef, size);
    }
    return part.loss;
  });
  const bool world_finite = average_gradients_finite(reducer_, params);
  if (config_.max_grad_norm > 0) torch::nn::utils::clip_grad_norm_(params, config_.max_grad_norm);
  optimizer_->step();

  AcMetrics metrics;
  const auto total = [&](torch::Tensor LossTerms::*term) {
    double sum = 0;
    for (const LossTerms& part : terms) sum += (part.*term).defined() ? (part.*term).item<double>() : 0.0;
    return sum;
  };
  metrics.loss = world_finite ? total(&LossTerms::loss) : std::numeric_limits<double>::quiet_NaN();
  metrics.policy_loss = total(&LossTerms::policy);
  metrics.value_loss = total(&LossTerms::value);
  metrics.needs_loss = total(&LossTerms::needs);
  metrics.entropy = total(&LossTerms::entropy);
  metrics.approx_kl = total(&LossTerms::approx_kl);
  metrics.clip_fraction = total(&LossTerms::clip_fraction);
  return metrics;
}

namespace {

// 1 − Var(returns − values) / Var(returns) over every sample and output.
double explained_variance(const torch::Tensor& values, const torch::Tensor& returns) {
  const double var = returns.var().item<double>();
  if (var <= 0) return 0;
  return 1.0 - (returns - values).var().item<double>() / var;
}

void accumulate(AcMetrics& total, const AcMetrics& m, double share) {
  total.loss += share * m.loss;
  total.policy_loss += share * m.policy_loss;
  total.value_loss += share * m.value_loss;
  total.needs_loss += share * m.needs_loss;
  total.entropy += share * m.entropy;
  total.approx_kl += share * m.approx_kl;
  total.clip_fraction += share * m.clip_fraction;
}

}  // namespace

AcMetrics ActorCriticAgent::update(const RolloutBuffer& rollout, double progress) {
  const double remaining = std::max(0.0, 1.0 - progress);
  const double scale = config_.anneal_lr ? remaining : 1.0;
  const double ent_coef = config_.ent_coef * (config_.anneal_ent_coef ? remaining : 1.0);
  set_learning_rates(scale);
  const std::int64_t size = static_cast<std::int64_t>(rollout.options().steps) * rollout.options().num_envs;
  const auto flat = [&](const torch::Tensor& t) { return t.flatten(0, 1).to(device_); };
  if (config_.innate && rollout.options().num_weights != num_utilities_) {
    throw std::invalid_argument("ActorCriticAgent: an IV rollout must store the K needs weights acted with");
  }
  if (recurrent() != rollout.initial_state().defined()) {
    throw std::invalid_argument("ActorCriticAgent: a recurrent agent's rollout must store its start state");
  }
  const Batch batch{flat(rollout.obs()),
                    flat(rollout.actions()),
                    flat(rollout.log_probs()),
                    flat(rollout.values()),
                    flat(rollout.advantages()),
                    flat(rollout.returns()),
                    config_.innate ? flat(rollout.weights()) : torch::Tensor(),
                    recurrent() ? flat(rollout.episode_starts()) : torch::Tensor(),
                    recurrent() ? rollout.initial_state().to(device_) : torch::Tensor()};

  AcMetrics metrics;
  if (!ppo_) {
    metrics = step(batch, false, ent_coef);
  } else if (recurrent()) {
    metrics = recurrent_epochs(batch, ent_coef);
  } else {
    const int minibatches = static_cast<int>(std::min<std::int64_t>(config_.minibatches, size));
    const double share = 1.0 / (config_.epochs * minibatches);
    for (int epoch = 0; epoch < config_.epochs; ++epoch) {
      const std::vector<std::int64_t> order = shuffled(size, rng_);
      const torch::Tensor permutation = torch::tensor(order, torch::kInt64).to(device_);
      for (int m = 0; m < minibatches; ++m) {
        const std::int64_t begin = size * m / minibatches;
        const std::int64_t end = size * (m + 1) / minibatches;
        accumulate(metrics, step(batch.select(permutation.slice(0, begin, end)), true, ent_coef), share);
      }
    }
  }
  metrics.explained_variance = explained_variance(rollout.values(), rollout.returns());
  metrics.lr = config_.lr * scale;
  return metrics;
}

AcMetrics ActorCriticAgent::recurrent_epochs(const Batch& batch, double ent_coef) {
  // PPO's minibatches as groups of whole env sequences (the GRU replays each from its start state), shuffled
  // per epoch like the memoryless minibatches' samples.
  const std::int64_t envs = batch.sequences();
  const int minibatches = static_cast<int>(std::min<std::int64_t>(config_.minibatches, envs));
  const double share = 1.0 / (config_.epochs * minibatches);
  AcMetrics metrics;
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    const std::vector<std::int64_t> order = shuffled(envs, rng_);
    for (int m = 0; m < minibatches; ++m) {
      const std::vector<std::int64_t> group(order.begin() + envs * m / minibatches,
                                            order.begin() + envs * (m + 1) / minibatches);
      accumulate(metrics, step(batch.sequences_of(group, batch.rows_of(group)), true, ent_coef), share);
    }
  }
  return metrics;
}

void ActorCriticAgent::save(const std::string& path) {
  save_module(network(), path);
}

void ActorCriticAgent::load(const std::string& path) {
  load_module(network(), path);
}

void ActorCriticAgent::save_state(Archive& archive) {
  write_module(archive.add_child("network"), network());
  write_optimizer(archive.add_child("optimizer"), *optimizer_);
  put_rng(archive, "rng", rng_);
}

void ActorCriticAgent::load_state(const Archive& archive) {
  read_module(archive.child("network"), network());
  read_optimizer(archive.child("optimizer"), *optimizer_);
  get_rng(archive, "rng", rng_);
}

}  // namespace ivrl::agents
