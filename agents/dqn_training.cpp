#include "agents/dqn_training.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>

#include "agents/evaluation.h"
#include "envs/vector_env.h"

namespace ivrl::agents {

const std::vector<std::string>& dqn_metric_names() {
  static const std::vector<std::string> kNames = {"epsilon", "loss", "q_mean"};
  return kNames;
}

TrainResult train_dqn(const TrainConfig& config, DqnAgent& agent, const std::function<void(const ProgressRow&)>& log) {
  envs::VectorEnv env(envs::make_env_factory(config.env),
                      envs::VectorEnvOptions{config.num_envs, config.env_threads, derive_seed(config.seed, "envs")});
  const envs::EnvSpec& spec = env.spec();
  const int n = env.num_envs();
  const int k = spec.num_utilities();
  const DqnConfig& dqn = config.dqn;

  ReplayBufferOptions buffer_options;
  buffer_options.capacity = std::max<std::int64_t>(dqn.buffer_size, 4 * n);
  buffer_options.num_envs = n;
  buffer_options.pixels = spec.obs_type == envs::ObsType::kPixels;
  const int stack = config.env.frames.enabled ? config.env.frames.stack : 1;
  std::vector<std::int64_t> frame_shape(spec.obs_shape.begin(), spec.obs_shape.end());
  frame_shape[0] /= stack;
  buffer_options.frame_shape = frame_shape;
  buffer_options.stack = stack;
  buffer_options.num_utilities = k;
  ReplayBuffer buffer(buffer_options);
  Rng sample_rng(derive_seed(config.seed, "replay"));

  // Observations live in one host buffer that torch views without copying.
  std::vector<std::uint8_t> batch(env.batch_bytes());
  std::vector<std::int64_t> batch_shape = {n};
  batch_shape.insert(batch_shape.end(), spec.obs_shape.begin(), spec.obs_shape.end());
  const auto dtype = buffer_options.pixels ? torch::kUInt8 : torch::kFloat32;
  const torch::Tensor obs = torch::from_blob(batch.data(), batch_shape, dtype);
  std::vector<std::int64_t> one_shape(spec.obs_shape.begin(), spec.obs_shape.end());

  env.reset(batch);
  for (int i = 0; i < n; ++i) buffer.start_episode(i, obs[i]);

  std::vector<double> innate_return(static_cast<std::size_t>(n), 0.0);
  TrainingLog training_log(k, spec.frame_skip);
  DqnMetrics last;
  TrainResult result;
  const auto start = std::chrono::steady_clock::now();
  std::int64_t next_log = config.log_interval;
  std::int64_t next_target = dqn.target_update_interval;
  std::int64_t next_train = dqn.learning_starts;

  while (result.steps < config.steps) {
    const double epsilon = agent.epsilon(result.steps, result.episodes, config.steps);
    const DqnAction action = agent.act(obs, epsilon);
    env.step(action.actions, batch);
    const auto weights = action.weights.accessor<float, 2>();
    for (int i = 0; i < n; ++i) {
      const float* u = env.utilities().data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(k);
      const float reward = agent.reward(env.rewards()[static_cast<std::size_t>(i)], u, &weights[i][0]);
      innate_return[static_cast<std::size_t>(i)] += reward;
      training_log.add_weights(&weights[i][0]);
      const bool done = env.done(i);
      const torch::Tensor next =
          done ? torch::from_blob(const_cast<std::uint8_t*>(env.final_observation(i).data()), one_shape, dtype)
               : obs[i];
      buffer.add(i, action.actions[static_cast<std::size_t>(i)], reward, torch::from_blob(const_cast<float*>(u), {k}),
                 action.weights[i], env.terminated()[static_cast<std::size_t>(i)] != 0,
                 env.truncated()[static_cast<std::size_t>(i)] != 0, next);
      if (done) {
        buffer.start_episode(i, obs[i]);
        training_log.end_episode(env.episode(i).score, innate_return[static_cast<std::size_t>(i)],
                                 env.episode(i).length_tics);
        innate_return[static_cast<std::size_t>(i)] = 0;
        ++result.episodes;
      }
    }
    result.steps += n;

    if (result.steps >= next_train) {
      next_train = result.steps + dqn.train_freq;
      for (int g = 0; g < dqn.gradient_steps; ++g) {
        last = agent.update(buffer.sample(dqn.batch_size, dqn.n_step, dqn.gamma, sample_rng));
        if (dqn.target_update == "soft") agent.update_target(dqn.tau);
      }
    }
    if (dqn.target_update == "hard" && result.steps >= next_target) {
      next_target = result.steps + dqn.target_update_interval;
      agent.update_target(1.0);
    }
    if (result.steps >= next_log || result.steps >= config.steps) {
      next_log = result.steps + config.log_interval;
      ProgressRow row = training_log.row(result.steps);
      row.metrics = {epsilon, last.loss, last.q_mean};
      log(row);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

envs::EpisodeLog evaluate(DqnAgent& agent, const envs::EnvConfig& env_config, int episodes, double epsilon,
                          std::uint64_t seed) {
  return evaluate_policy([&](const torch::Tensor& obs) { return agent.act(obs, epsilon).actions; }, env_config,
                         episodes, seed);
}

}  // namespace ivrl::agents
