#include "agents/actor_critic_training.h"

#include <torch/torch.h>

#include <algorithm>

#include "agents/evaluation.h"
#include "core/progress.h"
#include "envs/vector_env.h"

namespace ivrl::agents {

const std::vector<std::string>& actor_critic_metric_names() {
  static const std::vector<std::string> kNames = {"loss",    "policy_loss",        "value_loss", "needs_loss",
                                                  "entropy", "explained_variance", "approx_kl",  "clip_fraction",
                                                  "lr",      "torch_fraction"};
  return kNames;
}

namespace {

// Σ_k w_k·u_k: the innate (or fixed-weight) reward of one step.
double weighted(const float* weights, const float* utilities, int k) {
  double total = 0;
  for (int j = 0; j < k; ++j) total += static_cast<double>(weights[j]) * utilities[j];
  return total;
}

}  // namespace

TrainResult train_actor_critic(const TrainConfig& config, ActorCriticAgent& agent,
                               const std::function<void(const ProgressRow&)>& log) {
  envs::VectorEnv env(envs::make_env_factory(config.env),
                      envs::VectorEnvOptions{config.num_envs, config.env_threads, derive_seed(config.seed, "envs")});
  const envs::EnvSpec& spec = env.spec();
  const AcConfig& ac = config.ac;
  const int n = env.num_envs();
  const int k = spec.num_utilities();
  const int v = agent.value_outputs();
  const bool pixels = spec.obs_type == envs::ObsType::kPixels;
  const bool native = !ac.innate && ac.reward == "native";

  RolloutBufferOptions rollout_options;
  rollout_options.steps = ac.n_steps;
  rollout_options.num_envs = n;
  rollout_options.obs_shape.assign(spec.obs_shape.begin(), spec.obs_shape.end());
  rollout_options.pixels = pixels;
  rollout_options.num_utilities = v;
  RolloutBuffer rollout(rollout_options);

  // Observations live in one host buffer that torch views without copying.
  std::vector<std::uint8_t> batch(env.batch_bytes());
  std::vector<std::int64_t> batch_shape = {n};
  batch_shape.insert(batch_shape.end(), spec.obs_shape.begin(), spec.obs_shape.end());
  const auto dtype = pixels ? torch::kUInt8 : torch::kFloat32;
  const torch::Tensor obs = torch::from_blob(batch.data(), batch_shape, dtype);
  std::vector<std::int64_t> one_shape(spec.obs_shape.begin(), spec.obs_shape.end());

  torch::Tensor rewards = torch::zeros({n, v});
  torch::Tensor terminated = torch::zeros({n});
  torch::Tensor truncated = torch::zeros({n});
  torch::Tensor final_values = torch::zeros({n, v});
  torch::Tensor action_tensor = torch::zeros({n}, torch::kInt64);
  std::vector<torch::Tensor> final_obs;
  std::vector<int> truncated_envs;

  env.reset(batch);
  std::vector<double> innate_return(static_cast<std::size_t>(n), 0.0);
  TrainingLog training_log(k, spec.frame_skip);
  AcMetrics last;
  TrainResult result;
  const double start = steady_seconds();
  double torch_seconds = 0;
  double window_start = start;
  std::int64_t next_log = config.log_interval;
  // Times `body` as time inside the agent.
  const auto in_agent = [&torch_seconds](auto&& body) {
    const double t0 = steady_seconds();
    body();
    torch_seconds += steady_seconds() - t0;
  };

  std::int64_t logged_steps = 0;
  const auto emit_row = [&] {
    next_log = result.steps + config.log_interval;
    logged_steps = result.steps;
    const double now = steady_seconds();
    ProgressRow row = training_log.row(result.steps);
    row.metrics = {last.loss,       last.policy_loss,
                   last.value_loss, last.needs_loss,
                   last.entropy,    last.explained_variance,
                   last.approx_kl,  last.clip_fraction,
                   last.lr,         torch_seconds / std::max(1e-9, now - window_start)};
    torch_seconds = 0;
    window_start = now;
    log(row);
  };

  while (result.steps < config.steps) {
    for (int t = 0; t < ac.n_steps; ++t) {
      AcAction action;
      in_agent([&] {
        action = agent.act(obs);
        for (int i = 0; i < n; ++i) action_tensor[i] = action.actions[static_cast<std::size_t>(i)];
        rollout.record_action(t, obs, action_tensor, action.log_probs, action.values);
      });
      env.step(action.actions, batch);

      const auto weights = action.weights.accessor<float, 2>();
      auto reward_rows = rewards.accessor<float, 2>();
      auto term = terminated.accessor<float, 1>();
      auto trunc = truncated.accessor<float, 1>();
      final_obs.clear();
      truncated_envs.clear();
      for (int i = 0; i < n; ++i) {
        const auto index = static_cast<std::size_t>(i);
        const float* u = env.utilities().data() + index * static_cast<std::size_t>(k);
        agent.reward(env.rewards()[index], u, &reward_rows[i][0]);
        innate_return[index] += native ? env.rewards()[index] : weighted(&weights[i][0], u, k);
        training_log.add_weights(&weights[i][0]);
        term[i] = env.terminated()[index] != 0 ? 1.F : 0.F;
        trunc[i] = env.truncated()[index] != 0 ? 1.F : 0.F;
        if (env.truncated()[index] != 0 && env.terminated()[index] == 0) {
          truncated_envs.push_back(i);
          final_obs.push_back(
              torch::from_blob(const_cast<std::uint8_t*>(env.final_observation(i).data()), one_shape, dtype));
        }
        if (env.done(i)) {
          training_log.end_episode(env.episode(i).score, innate_return[index], env.episode(i).length_tics);
          innate_return[index] = 0;
          ++result.episodes;
        }
      }
      in_agent([&] {
        final_values.zero_();
        if (!truncated_envs.empty()) {
          const torch::Tensor values = agent.values(torch::stack(final_obs));
          for (std::size_t j = 0; j < truncated_envs.size(); ++j) final_values[truncated_envs[j]].copy_(values[j]);
        }
        rollout.record_outcome(t, rewards, terminated, truncated, final_values);
      });
      result.steps += n;

      if (result.steps >= next_log) emit_row();
    }
    in_agent([&] {
      rollout.compute(agent.values(obs), ac.gamma, ac.gae_lambda);
      last = agent.update(rollout, static_cast<double>(result.steps) / static_cast<double>(config.steps));
    });
  }
  if (result.steps > logged_steps) emit_row();
  result.seconds = steady_seconds() - start;
  return result;
}

envs::EpisodeLog evaluate(ActorCriticAgent& agent, const envs::EnvConfig& env_config, int episodes, bool greedy,
                          std::uint64_t seed) {
  return evaluate_policy([&](const torch::Tensor& obs) { return agent.act(obs, greedy).actions; }, env_config, episodes,
                         seed);
}

}  // namespace ivrl::agents
