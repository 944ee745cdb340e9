#include "agents/dqn_training.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <numeric>

#include "core/config.h"
#include "core/error.h"
#include "envs/vector_env.h"

namespace ivrl::agents {

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> kNames = {"dqn", "double-dqn", "dueling-dqn", "iv-dqn",
                                                  "a2c", "ppo",        "iv-a2c",      "iv-ppo"};
  return kNames;
}

bool is_dqn_family(const std::string& algo) {
  return algo == "dqn" || algo == "double-dqn" || algo == "dueling-dqn" || algo == "iv-dqn";
}

void TrainConfig::describe(ConfigSchema& schema) {
  schema.add("algo", &algo, "algorithm").choices(algorithm_names());
  schema.section("env", &env, "the environment");
  schema.add("steps", &steps, "total agent steps").min(1);
  schema.add("seed", &seed, "run seed");
  schema.add("num_envs", &num_envs, "envs stepped together").min(1).max(4096);
  schema.add("env_threads", &env_threads, "threads stepping the envs").min(1).max(256);
  schema.add("torch_threads", &torch_threads, "torch intra-op threads").min(1).max(256);
  schema.add("device", &device, "cpu, cuda or auto").choices({"cpu", "cuda", "auto"});
  schema.add("log_interval", &log_interval, "agent steps between progress rows").min(1);
  schema.add("eval_episodes", &eval_episodes, "greedy evaluation episodes at the end").min(0);
  schema.section("dqn", &dqn, "DQN-family settings");
}

void TrainConfig::apply_algorithm() {
  if (!is_dqn_family(algo)) {
    throw ConfigError(
        fmt::format("--algo {}: not available yet (the actor-critic family arrives with its issue); "
                    "choose dqn, double-dqn, dueling-dqn or iv-dqn",
                    algo));
  }
  if (algo == "double-dqn") dqn.double_q = true;
  if (algo == "dueling-dqn") dqn.dueling = true;
  if (algo == "iv-dqn") dqn.innate = true;
}

namespace {

// Mean of the last (up to) 100 values.
double recent_mean(const std::deque<double>& values) {
  if (values.empty()) return 0;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

void push_recent(std::deque<double>& values, double value) {
  values.push_back(value);
  if (values.size() > 100) values.pop_front();
}

}  // namespace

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
  std::deque<double> scores;
  std::deque<double> innate_returns;
  std::deque<double> tics;
  std::vector<double> needs_sum(static_cast<std::size_t>(k), 0.0);
  std::int64_t needs_count = 0;
  DqnMetrics last;
  TrainResult result;
  const auto start = std::chrono::steady_clock::now();
  auto last_log_time = start;
  std::int64_t last_log_steps = 0;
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
      for (int j = 0; j < k; ++j) needs_sum[static_cast<std::size_t>(j)] += weights[i][j];
      const bool done = env.done(i);
      const torch::Tensor next =
          done ? torch::from_blob(const_cast<std::uint8_t*>(env.final_observation(i).data()), one_shape, dtype)
               : obs[i];
      buffer.add(i, action.actions[static_cast<std::size_t>(i)], reward, torch::from_blob(const_cast<float*>(u), {k}),
                 action.weights[i], env.terminated()[static_cast<std::size_t>(i)] != 0,
                 env.truncated()[static_cast<std::size_t>(i)] != 0, next);
      if (done) {
        buffer.start_episode(i, obs[i]);
        push_recent(scores, env.episode(i).score);
        push_recent(innate_returns, innate_return[static_cast<std::size_t>(i)]);
        push_recent(tics, env.episode(i).length_tics);
        innate_return[static_cast<std::size_t>(i)] = 0;
        ++result.episodes;
      }
    }
    needs_count += n;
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
      const auto now = std::chrono::steady_clock::now();
      ProgressRow row;
      row.env_steps = result.steps;
      row.frames = result.steps * spec.frame_skip;
      row.episodes = result.episodes;
      row.score_mean = recent_mean(scores);
      row.innate_return_mean = recent_mean(innate_returns);
      row.episode_tics_mean = recent_mean(tics);
      row.agent_steps_per_s = static_cast<double>(result.steps - last_log_steps) /
                              std::max(1e-9, std::chrono::duration<double>(now - last_log_time).count());
      row.epsilon = epsilon;
      row.loss = last.loss;
      row.q_mean = last.q_mean;
      for (int j = 0; j < k; ++j) {
        row.needs.push_back(needs_sum[static_cast<std::size_t>(j)] /
                            static_cast<double>(std::max<std::int64_t>(1, needs_count)));
      }
      std::fill(needs_sum.begin(), needs_sum.end(), 0.0);
      needs_count = 0;
      last_log_time = now;
      last_log_steps = result.steps;
      log(row);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

envs::EpisodeLog evaluate(DqnAgent& agent, const envs::EnvConfig& env_config, int episodes, double epsilon,
                          std::uint64_t seed) {
  envs::VectorEnv env(envs::make_env_factory(env_config), envs::VectorEnvOptions{1, 1, derive_seed(seed, "eval")});
  const envs::EnvSpec& spec = env.spec();
  std::vector<std::uint8_t> batch(env.batch_bytes());
  std::vector<std::int64_t> shape = {1};
  shape.insert(shape.end(), spec.obs_shape.begin(), spec.obs_shape.end());
  const torch::Tensor obs =
      torch::from_blob(batch.data(), shape, spec.obs_type == envs::ObsType::kPixels ? torch::kUInt8 : torch::kFloat32);
  envs::EpisodeLog log;
  env.reset(batch);
  // A scenario without a timeout (Defend the Line) could let a good agent play forever: cap the steps.
  const std::int64_t max_steps = static_cast<std::int64_t>(episodes) * kMaxEvalStepsPerEpisode;
  for (std::int64_t step = 0; static_cast<int>(log.size()) < episodes && step < max_steps; ++step) {
    env.step(agent.act(obs, epsilon).actions, batch);
    if (env.done(0)) log.add(env.episode(0));
  }
  return log;
}

}  // namespace ivrl::agents
