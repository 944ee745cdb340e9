#include "agents/dqn_training.h"

#include <torch/torch.h>

#include <algorithm>

#include "agents/evaluation.h"
#include "agents/obs_view.h"
#include "agents/state_archive.h"
#include "core/progress.h"
#include "envs/vector_env.h"

namespace ivrl::agents {

const std::vector<std::string>& dqn_metric_names() {
  static const std::vector<std::string> kNames = {"epsilon", "loss", "q_mean"};
  return kNames;
}

namespace {

ReplayBufferOptions replay_options(const TrainConfig& config, const envs::EnvSpec& spec, int n) {
  ReplayBufferOptions options;
  options.capacity = std::max<std::int64_t>(config.dqn.buffer_size, 4 * n);
  options.num_envs = n;
  options.pixels = spec.obs_type == envs::ObsType::kPixels;
  const int stack = config.env.frames.enabled ? config.env.frames.stack : 1;
  options.frame_shape.assign(spec.obs_shape.begin(), spec.obs_shape.end());
  options.frame_shape[0] /= stack;
  options.stack = stack;
  return options;
}

}  // namespace

DqnLoop::DqnLoop(const TrainConfig& config, DqnAgent& agent)
    : config_(config),
      agent_(agent),
      env_(envs::make_env_factory(config.env),
           envs::VectorEnvOptions{config.num_envs, config.env_threads, derive_seed(config.seed, "envs"),
                                  /*record_actions=*/true}),
      buffer_(replay_options(config, env_.spec(), env_.num_envs())),
      sample_rng_(derive_seed(config.seed, "replay")),
      batch_(env_.batch_bytes()),
      innate_return_(static_cast<std::size_t>(env_.num_envs()), 0.0),
      log_(env_.spec().num_utilities(), env_.spec().frame_skip),
      next_log_(config.log_interval),
      next_target_(config.dqn.target_update_interval),
      next_train_(config.dqn.learning_starts),
      soft_target_(config.dqn.target_update == "soft") {
  // Observations live in one host buffer that torch views without copying.
  obs_ = batch_view(batch_, env_.spec(), env_.num_envs());
}

DqnLoop::~DqnLoop() = default;

void DqnLoop::start() {
  env_.reset(batch_);
  for (int i = 0; i < env_.num_envs(); ++i) buffer_.start_episode(i, obs_[i]);
  started_ = true;
}

void DqnLoop::step_envs(double epsilon) {
  const int n = env_.num_envs();
  const int k = env_.spec().num_utilities();
  const DqnAction action = agent_.act(obs_, epsilon);
  env_.step(action.actions, batch_);
  const auto weights = action.weights.accessor<float, 2>();
  for (int i = 0; i < n; ++i) {
    const auto index = static_cast<std::size_t>(i);
    const float* u = env_.utilities().data() + index * static_cast<std::size_t>(k);
    const float reward = agent_.reward(env_.rewards()[index], u, &weights[i][0]);
    innate_return_[index] += reward;
    log_.add_weights(&weights[i][0]);
    const bool done = env_.done(i);
    const torch::Tensor next = done ? observation_view(env_.final_observation(i).data(), env_.spec()) : obs_[i];
    buffer_.add(i, action.actions[index], reward, env_.terminated()[index] != 0, env_.truncated()[index] != 0, next);
    if (done) {
      buffer_.start_episode(i, obs_[i]);
      log_.end_episode(env_.episode(i).score, innate_return_[index], env_.episode(i).length_tics);
      innate_return_[index] = 0;
      ++episodes_;
    }
  }
  steps_ += n;
}

void DqnLoop::learn() {
  const DqnConfig& dqn = config_.dqn;
  // One round of gradient_steps updates per train_freq agent steps, however many envs a vector step adds
  // (steps_ grows by N): 8 envs with train_freq 4 give two rounds per vector step.
  while (steps_ >= next_train_) {
    next_train_ += dqn.train_freq;
    for (int g = 0; g < dqn.gradient_steps; ++g) {
      last_ = agent_.update(buffer_.sample(dqn.batch_size, dqn.n_step, dqn.gamma, sample_rng_));
      ++updates_;
      check_finite(last_.loss, "TD loss", steps_);
      if (soft_target_) agent_.update_target(dqn.tau);
    }
  }
  if (!soft_target_ && steps_ >= next_target_) {
    while (next_target_ <= steps_) next_target_ += dqn.target_update_interval;
    agent_.update_target(1.0);
  }
}

TrainResult DqnLoop::run(const LoopHooks& hooks) {
  if (!started_) start();
  const double start = steady_seconds();
  while (steps_ < config_.steps) {
    const double epsilon = agent_.epsilon(steps_, episodes_, config_.steps);
    step_envs(epsilon);
    learn();
    if (steps_ >= next_log_ || steps_ >= config_.steps) {
      next_log_ = steps_ + config_.log_interval;
      check_finite_parameters(agent_.network(), steps_);
      ProgressRow row = log_.row(steps_);
      row.metrics = {epsilon, last_.loss, last_.q_mean};
      if (hooks.log) hooks.log(row);
    }
    if (hooks.at_boundary && !hooks.at_boundary(steps_)) break;
  }
  return TrainResult{steps_, episodes_, steady_seconds() - start};
}

void DqnLoop::save(Archive& archive) {
  agent_.save_state(archive.add_child("agent"));
  put_int(archive, "has_replay", config_.checkpoint_replay ? 1 : 0);
  if (config_.checkpoint_replay) buffer_.save(archive.add_child("replay"));
  put_rng(archive, "sample_rng", sample_rng_);
  put_int(archive, "steps", steps_);
  put_int(archive, "episodes", episodes_);
  put_int(archive, "next_log", next_log_);
  put_int(archive, "next_target", next_target_);
  put_int(archive, "next_train", next_train_);
  put_int(archive, "updates", updates_);
  put_doubles(archive, "innate_return", innate_return_);
  save_env_states(archive, env_.episode_states());
  save_log_state(archive, log_.state());
}

void DqnLoop::load(const Archive& archive) {
  agent_.load_state(archive.child("agent"));
  const bool has_replay = get_int(archive, "has_replay") != 0;
  if (has_replay) buffer_.load(archive.child("replay"));
  get_rng(archive, "sample_rng", sample_rng_);
  steps_ = get_int(archive, "steps");
  episodes_ = get_int(archive, "episodes");
  next_log_ = get_int(archive, "next_log");
  next_target_ = get_int(archive, "next_target");
  next_train_ = get_int(archive, "next_train");
  updates_ = get_int(archive, "updates");
  innate_return_ = get_doubles(archive, "innate_return");
  if (innate_return_.size() != static_cast<std::size_t>(env_.num_envs())) {
    throw CheckpointError("checkpoint holds another number of envs than this run's num_envs");
  }
  env_.restore(load_env_states(archive, env_.num_envs()), batch_);
  log_.restore(load_log_state(archive), steps_);
  if (!has_replay) {
    // Without the stored buffer the run goes on from an empty one, which fills before learning resumes.
    for (int i = 0; i < env_.num_envs(); ++i) buffer_.start_episode(i, obs_[i]);
    next_train_ = std::max(next_train_, steps_ + config_.dqn.learning_starts);
  }
  started_ = true;
}

void DqnLoop::save_model(const std::string& path) {
  agent_.save(path);
}

envs::EpisodeLog DqnLoop::evaluate(int episodes, std::uint64_t seed) {
  return agents::evaluate(agent_, config_.env, episodes, 0.0, seed);
}

const std::vector<std::string>& DqnLoop::metric_names() const {
  return dqn_metric_names();
}

torch::nn::Module& DqnLoop::network() {
  return agent_.network();
}

TrainResult train_dqn(const TrainConfig& config, DqnAgent& agent, const std::function<void(const ProgressRow&)>& log) {
  DqnLoop loop(config, agent);
  return loop.run(LoopHooks{log, nullptr});
}

envs::EpisodeLog evaluate(DqnAgent& agent, const envs::EnvConfig& env_config, int episodes, double epsilon,
                          std::uint64_t seed) {
  return evaluate_policy([&](const torch::Tensor& obs) { return agent.act(obs, epsilon).actions; }, env_config,
                         episodes, seed);
}

}  // namespace ivrl::agents
