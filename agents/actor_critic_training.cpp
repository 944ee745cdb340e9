#include "agents/actor_critic_training.h"

#include <torch/torch.h>

#include <algorithm>

#include "agents/evaluation.h"
#include "agents/innate_reward.h"
#include "agents/obs_view.h"
#include "agents/state_archive.h"
#include "core/progress.h"

namespace ivrl::agents {

const std::vector<std::string>& actor_critic_metric_names() {
  static const std::vector<std::string> kNames = {"loss",    "policy_loss",        "value_loss", "needs_loss",
                                                  "entropy", "explained_variance", "approx_kl",  "clip_fraction",
                                                  "lr",      "torch_fraction"};
  return kNames;
}

namespace {

RolloutBufferOptions rollout_options(const TrainConfig& config, const envs::EnvSpec& spec, int n, int values,
                                     int weights) {
  RolloutBufferOptions options;
  options.steps = config.ac.n_steps;
  options.num_envs = n;
  options.obs_shape.assign(spec.obs_shape.begin(), spec.obs_shape.end());
  options.pixels = spec.obs_type == envs::ObsType::kPixels;
  options.num_utilities = values;
  options.num_weights = weights;
  return options;
}

}  // namespace

ActorCriticLoop::ActorCriticLoop(const TrainConfig& config, ActorCriticAgent& agent)
    : config_(config),
      agent_(agent),
      env_(envs::make_env_factory(config.env),
           envs::VectorEnvOptions{config.num_envs, config.env_threads, derive_seed(config.seed, "envs"),
                                  /*record_actions=*/true}),
      rollout_(rollout_options(config, env_.spec(), env_.num_envs(), agent.value_outputs(),
                               config.ac.innate ? env_.spec().num_utilities() : 0)),
      batch_(env_.batch_bytes()),
      innate_return_(static_cast<std::size_t>(env_.num_envs()), 0.0),
      log_(env_.spec().num_utilities(), env_.spec().frame_skip),
      next_log_(config.log_interval) {
  // Observations live in one host buffer that torch views without copying.
  const int n = env_.num_envs();
  const int v = agent.value_outputs();
  obs_ = batch_view(batch_, env_.spec(), n);
  rewards_ = torch::zeros({n, v});
  terminated_ = torch::zeros({n});
  truncated_ = torch::zeros({n});
  final_values_ = torch::zeros({n, v});
  actions_ = torch::zeros({n}, torch::kInt64);
}

ActorCriticLoop::~ActorCriticLoop() = default;

template <class Body>
void ActorCriticLoop::in_agent(Body&& body) {
  const double t0 = steady_seconds();
  body();
  torch_seconds_ += steady_seconds() - t0;
}

void ActorCriticLoop::collect_step(int t) {
  const int n = env_.num_envs();
  const int k = env_.spec().num_utilities();
  const RewardRule rule = agent_.reward_rule();
  AcAction action;
  in_agent([&] {
    action = agent_.act(obs_);
    auto chosen = actions_.accessor<std::int64_t, 1>();
    for (int i = 0; i < n; ++i) chosen[i] = action.actions[static_cast<std::size_t>(i)];
    rollout_.record_action(t, obs_, actions_, action.log_probs, action.values,
                           config_.ac.innate ? action.weights : torch::Tensor());
  });
  env_.step(action.actions, batch_);

  const auto weights = action.weights.accessor<float, 2>();
  auto reward_rows = rewards_.accessor<float, 2>();
  auto term = terminated_.accessor<float, 1>();
  auto trunc = truncated_.accessor<float, 1>();
  final_obs_.clear();
  truncated_envs_.clear();
  for (int i = 0; i < n; ++i) {
    const auto index = static_cast<std::size_t>(i);
    const float* u = env_.utilities().data() + index * static_cast<std::size_t>(k);
    agent_.reward(env_.rewards()[index], u, &reward_rows[i][0]);
    innate_return_[index] += step_reward(rule, env_.rewards()[index], &weights[i][0], u, k);
    log_.add_weights(&weights[i][0]);
    term[i] = env_.terminated()[index] != 0 ? 1.F : 0.F;
    trunc[i] = env_.truncated()[index] != 0 ? 1.F : 0.F;
    if (env_.truncated()[index] != 0 && env_.terminated()[index] == 0) {
      truncated_envs_.push_back(i);
      final_obs_.push_back(observation_view(env_.final_observation(i).data(), env_.spec()));
    }
    if (env_.done(i)) {
      log_.end_episode(env_.episode(i).score, innate_return_[index], env_.episode(i).length_tics);
      innate_return_[index] = 0;
      ++episodes_;
    }
  }
  in_agent([&] {
    final_values_.zero_();
    if (!truncated_envs_.empty()) {
      const torch::Tensor values = agent_.values(torch::stack(final_obs_));
      for (std::size_t j = 0; j < truncated_envs_.size(); ++j) final_values_[truncated_envs_[j]].copy_(values[j]);
    }
    rollout_.record_outcome(t, rewards_, terminated_, truncated_, final_values_);
  });
  steps_ += n;
}

void ActorCriticLoop::emit_row(const LoopHooks& hooks, bool scheduled) {
  if (scheduled) next_log_ = steps_ + config_.log_interval;  // a session's last row leaves the schedule alone
  logged_steps_ = steps_;
  const double now = steady_seconds();
  ProgressRow row = log_.row(steps_);
  row.metrics = {last_.loss,       last_.policy_loss,
                 last_.value_loss, last_.needs_loss,
                 last_.entropy,    last_.explained_variance,
                 last_.approx_kl,  last_.clip_fraction,
                 last_.lr,         torch_seconds_ / std::max(1e-9, now - window_start_)};
  torch_seconds_ = 0;
  window_start_ = now;
  if (hooks.log) hooks.log(row);
}

TrainResult ActorCriticLoop::run(const LoopHooks& hooks) {
  if (!started_) {
    env_.reset(batch_);
    started_ = true;
  }
  const double start = steady_seconds();
  window_start_ = start;
  torch_seconds_ = 0;
  logged_steps_ = steps_;
  while (steps_ < config_.steps) {
    for (int t = 0; t < config_.ac.n_steps; ++t) {
      collect_step(t);
      if (steps_ >= next_log_) emit_row(hooks, true);
    }
    in_agent([&] {
      rollout_.compute(agent_.values(obs_), config_.ac.gamma, config_.ac.gae_lambda);
      last_ = agent_.update(rollout_, static_cast<double>(steps_) / static_cast<double>(config_.steps));
    });
    check_finite(last_.loss, "actor-critic loss", steps_);
    if (hooks.at_boundary && !hooks.at_boundary(steps_)) break;
  }
  check_finite_parameters(agent_.network(), steps_);
  if (steps_ > logged_steps_) emit_row(hooks, false);
  return TrainResult{steps_, episodes_, steady_seconds() - start};
}

void ActorCriticLoop::save(Archive& archive) {
  agent_.save_state(archive.add_child("agent"));
  put_int(archive, "steps", steps_);
  put_int(archive, "episodes", episodes_);
  put_int(archive, "next_log", next_log_);
  put_doubles(archive, "innate_return", innate_return_);
  save_env_states(archive, env_.episode_states());
  save_log_state(archive, log_.state());
}

void ActorCriticLoop::load(const Archive& archive) {
  agent_.load_state(archive.child("agent"));
  steps_ = get_int(archive, "steps");
  episodes_ = get_int(archive, "episodes");
  next_log_ = get_int(archive, "next_log");
  innate_return_ = get_doubles(archive, "innate_return");
  if (innate_return_.size() != static_cast<std::size_t>(env_.num_envs())) {
    throw CheckpointError("checkpoint holds another number of envs than this run's num_envs");
  }
  env_.restore(load_env_states(archive, env_.num_envs()), batch_);
  log_.restore(load_log_state(archive), steps_);
  started_ = true;
}

void ActorCriticLoop::save_model(const std::string& path) {
  agent_.save(path);
}

envs::EpisodeLog ActorCriticLoop::evaluate(int episodes, std::uint64_t seed) {
  return agents::evaluate(agent_, config_.env, episodes, /*greedy=*/true, seed);
}

const std::vector<std::string>& ActorCriticLoop::metric_names() const {
  return actor_critic_metric_names();
}

torch::nn::Module& ActorCriticLoop::network() {
  return agent_.network();
}

TrainResult train_actor_critic(const TrainConfig& config, ActorCriticAgent& agent,
                               const std::function<void(const ProgressRow&)>& log) {
  ActorCriticLoop loop(config, agent);
  return loop.run(LoopHooks{log, nullptr});
}

envs::EpisodeLog evaluate(ActorCriticAgent& agent, const envs::EnvConfig& env_config, int episodes, bool greedy,
                          std::uint64_t seed) {
  return evaluate_policy([&](const torch::Tensor& obs) { return agent.act(obs, greedy).actions; }, env_config, episodes,
                         seed);
}

}  // namespace ivrl::agents
