#include "agents/training_loop.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "agents/evaluation.h"
#include "agents/innate_reward.h"
#include "agents/obs_view.h"
#include "agents/state_archive.h"
#include "core/progress.h"

namespace ivrl::agents {

NonFiniteError::NonFiniteError(std::int64_t step, const std::string& what)
    : Error(fmt::format("step {}: {}; the run stopped (lower the learning rate or clip gradients, then start a "
                        "new run or resume from checkpoints/latest)",
                        step, what),
            kExitFailure),
      step_(step) {}

void check_finite(double value, const char* name, std::int64_t step) {
  if (!std::isfinite(value)) throw NonFiniteError(step, fmt::format("the {} is {}", name, value));
}

void check_finite_parameters(torch::nn::Module& module, std::int64_t step) {
  torch::NoGradGuard no_grad;
  for (const auto& item : module.named_parameters()) {
    if (!torch::isfinite(item.value()).all().item<bool>()) {
      throw NonFiniteError(step, fmt::format("parameter '{}' holds a NaN or an infinity", item.key()));
    }
  }
}

TrainingLoop::TrainingLoop(const TrainConfig& config, std::unique_ptr<Algorithm> algorithm)
    : config_(config),
      env_(envs::make_env_factory(config.env),
           envs::VectorEnvOptions{config.num_envs, config.env_threads, derive_seed(config.seed, "envs"),
                                  /*record_actions=*/true}),
      algorithm_(std::move(algorithm)),
      metric_names_(algorithm_->metric_names()),
      batch_(env_.batch_bytes()),
      innate_return_(static_cast<std::size_t>(env_.num_envs()), 0.0),
      log_(env_.spec().num_utilities(), env_.spec().frame_skip),
      next_log_(config.log_interval) {
  metric_names_.emplace_back("torch_fraction");
  // Observations live in one host buffer that torch views without copying.
  obs_ = batch_view(batch_, env_.spec(), env_.num_envs());
  step_.num_envs = env_.num_envs();
  step_.num_utilities = env_.spec().num_utilities();
  step_.next_obs = obs_;
  step_.final_obs.resize(static_cast<std::size_t>(env_.num_envs()));
}

TrainingLoop::~TrainingLoop() = default;

template <class Body>
decltype(auto) TrainingLoop::timed(double LoopTimes::*phase, Body&& body) {
  struct Clock {
    double* total;
    double t0 = steady_seconds();
    ~Clock() { *total += steady_seconds() - t0; }
  } clock{&(times_.*phase)};
  return body();
}

LoopTimes TrainingLoop::times() const {
  LoopTimes times = times_;
  if (run_start_ >= 0) times.total += steady_seconds() - run_start_;
  return times;
}

void TrainingLoop::start() {
  env_.reset(batch_);
  timed(&LoopTimes::observe, [&] { algorithm_->begin(obs_); });
  started_ = true;
}

void TrainingLoop::step_envs() {
  const int n = env_.num_envs();
  const int k = env_.spec().num_utilities();
  const Acting& acting = timed(&LoopTimes::act, [&]() -> const Acting& { return algorithm_->act(obs_, clock()); });
  timed(&LoopTimes::env, [&] { env_.step(acting.actions, batch_); });

  const RewardRule rule = algorithm_->reward_rule();
  const auto weights = acting.weights.accessor<float, 2>();
  const auto needs = acting.logged_needs().accessor<float, 2>();
  step_.rewards = env_.rewards().data();
  step_.utilities = env_.utilities().data();
  step_.terminated = env_.terminated().data();
  step_.truncated = env_.truncated().data();
  for (int i = 0; i < n; ++i) {
    const auto index = static_cast<std::size_t>(i);
    innate_return_[index] += step_reward(rule, step_.rewards[i], &weights[i][0], step_.utilities_of(i), k);
    log_.add_weights(&needs[i][0]);  // W(s), not exploration's random draws
    const bool done = env_.done(i);
    step_.final_obs[index] = done ? observation_view(env_.final_observation(i).data(), env_.spec()) : torch::Tensor();
    if (done) {
      log_.end_episode(env_.episode(i).score, innate_return_[index], env_.episode(i).length_tics);
      innate_return_[index] = 0;
      ++episodes_;
    }
  }
  timed(&LoopTimes::observe, [&] { algorithm_->observe(step_); });
  steps_ += n;
}

void TrainingLoop::emit_row(const LoopHooks& hooks, bool scheduled) {
  if (scheduled) next_log_ = steps_ + config_.log_interval;  // a session's last row leaves the schedule alone
  logged_steps_ = steps_;
  check_finite_parameters(algorithm_->network(), steps_);
  const double now = steady_seconds();
  ProgressRow row = log_.row(steps_);
  row.metrics = algorithm_->metrics();
  row.metrics.push_back((times_.algorithm() - window_algorithm_) / std::max(1e-9, now - window_start_));
  window_algorithm_ = times_.algorithm();
  window_start_ = now;
  if (hooks.log) hooks.log(row);
}

TrainResult TrainingLoop::run(const LoopHooks& hooks) {
  if (!started_) start();
  const double start = steady_seconds();
  run_start_ = start;
  window_start_ = start;
  window_algorithm_ = times_.algorithm();
  logged_steps_ = steps_;
  // A run ends at its first safe point at or past config.steps (an actor-critic finishes its rollout).
  while (steps_ < config_.steps || !algorithm_->at_safe_point()) {
    step_envs();
    if (algorithm_->ready(steps_)) timed(&LoopTimes::update, [&] { algorithm_->update(obs_, clock()); });
    if (steps_ >= next_log_) emit_row(hooks, true);
    if (algorithm_->at_safe_point() && hooks.at_boundary && !hooks.at_boundary(steps_)) break;
  }
  if (steps_ > logged_steps_) emit_row(hooks, false);
  const double seconds = steady_seconds() - start;
  times_.total += seconds;
  run_start_ = -1;
  return TrainResult{steps_, episodes_, seconds};
}

void TrainingLoop::save(Archive& archive) {
  algorithm_->save(archive);
  put_int(archive, "steps", steps_);
  put_int(archive, "episodes", episodes_);
  put_int(archive, "next_log", next_log_);
  put_doubles(archive, "innate_return", innate_return_);
  save_env_states(archive, env_.episode_states());
  save_log_state(archive, log_.state());
}

void TrainingLoop::load(const Archive& archive) {
  steps_ = get_int(archive, "steps");
  episodes_ = get_int(archive, "episodes");
  next_log_ = get_int(archive, "next_log");
  innate_return_ = get_doubles(archive, "innate_return");
  if (innate_return_.size() != static_cast<std::size_t>(env_.num_envs())) {
    throw CheckpointError("checkpoint holds another number of envs than this run's num_envs");
  }
  env_.restore(load_env_states(archive, env_.num_envs()), batch_);
  log_.restore(load_log_state(archive), steps_);
  algorithm_->load(archive, obs_, steps_);
  started_ = true;
}

envs::EpisodeLog TrainingLoop::evaluate(int episodes, std::uint64_t seed) {
  return evaluate_policy([&](const torch::Tensor& obs,
                             const std::vector<std::uint8_t>& starts) { return algorithm_->greedy(obs, starts); },
                         config_.env, episodes, seed);
}

std::unique_ptr<TrainingLoop> make_training_loop(const TrainConfig& config, const envs::EnvSpec& spec,
                                                 torch::Device device) {
  return std::make_unique<TrainingLoop>(config, make_algorithm(config, spec, config.num_envs, device));
}

}  // namespace ivrl::agents
