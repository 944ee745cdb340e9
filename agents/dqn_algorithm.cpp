#include "agents/dqn_algorithm.h"

#include <torch/torch.h>

#include <algorithm>

#include "agents/state_archive.h"
#include "agents/train_config.h"
#include "agents/training_loop.h"

namespace ivrl::agents {

const std::vector<std::string>& dqn_metric_names() {
  static const std::vector<std::string> kNames = {"epsilon", "loss", "q_mean"};
  return kNames;
}

namespace {

ReplayBufferOptions replay_options(const DqnConfig& config, const envs::EnvSpec& spec, int n) {
  ReplayBufferOptions options;
  options.capacity = std::max<std::int64_t>(config.buffer_size, 4 * n);
  options.num_envs = n;
  options.num_actions = spec.num_actions;
  options.pixels = spec.obs_type == envs::ObsType::kPixels;
  options.frame_shape.assign(spec.obs_shape.begin(), spec.obs_shape.end());
  options.frame_shape[0] /= spec.frame_stack;
  options.stack = spec.frame_stack;
  return options;
}

}  // namespace

DqnAlgorithm::DqnAlgorithm(const TrainConfig& config, const envs::EnvSpec& spec, int num_envs, torch::Device device)
    : config_(config.dqn),
      checkpoint_replay_(config.checkpoint_replay),
      agent_(spec, config.dqn, device, config.seed),
      buffer_(replay_options(config.dqn, spec, num_envs)),
      sample_rng_(derive_seed(config.seed, "replay")),
      next_target_(config.dqn.target_update_interval),
      next_train_(config.dqn.learning_starts),
      soft_target_(config.dqn.target_update == "soft") {}

void DqnAlgorithm::begin(const torch::Tensor& obs) {
  for (int i = 0; i < obs.size(0); ++i) buffer_.start_episode(i, obs[i]);
}

const Acting& DqnAlgorithm::act(const torch::Tensor& obs, const RunClock& clock) {
  epsilon_ = agent_.epsilon(clock.steps, clock.episodes, clock.total_steps);
  acted_ = agent_.act(obs, epsilon_);
  return acted_;
}

void DqnAlgorithm::observe(const StepBatch& step) {
  const auto weights = acted_.weights.accessor<float, 2>();
  for (int i = 0; i < step.num_envs; ++i) {
    const float reward = agent_.reward(step.rewards[i], step.utilities_of(i), &weights[i][0]);
    const bool done = step.done(i);
    const auto index = static_cast<std::size_t>(i);
    buffer_.add(i, acted_.actions[index], reward, step.terminated[i] != 0, step.truncated[i] != 0,
                done ? step.final_obs[index] : step.next_obs[i]);
    if (done) buffer_.start_episode(i, step.next_obs[i]);
  }
}

bool DqnAlgorithm::ready(std::int64_t steps) const {
  return steps >= next_train_ || (!soft_target_ && steps >= next_target_);
}

void DqnAlgorithm::update(const torch::Tensor& /*obs*/, const RunClock& clock) {
  const std::int64_t steps = clock.steps;
  // One round of gradient_steps updates per train_freq agent steps, however many envs a vector step adds
  // (steps grow by N): 8 envs with train_freq 4 give two rounds per vector step.
  while (steps >= next_train_) {
    next_train_ += config_.train_freq;
    for (int g = 0; g < config_.gradient_steps; ++g) {
      last_ = agent_.update(buffer_.sample(config_.batch_size, config_.n_step, config_.gamma, sample_rng_));
      ++updates_;
      check_finite(last_.loss, "TD loss", steps);
      if (soft_target_) agent_.update_target(config_.tau);
    }
  }
  if (!soft_target_ && steps >= next_target_) {
    while (next_target_ <= steps) next_target_ += config_.target_update_interval;
    agent_.update_target(1.0);
  }
}

std::vector<double> DqnAlgorithm::metrics() const {
  return {epsilon_, last_.loss, last_.q_mean};
}

std::vector<int> DqnAlgorithm::greedy(const torch::Tensor& obs, const std::vector<std::uint8_t>& /*starts*/) {
  return agent_.act(obs, 0.0).actions;
}

std::vector<torch::Tensor> DqnAlgorithm::replicated_tensors() {
  std::vector<torch::Tensor> tensors = Algorithm::replicated_tensors();
  torch::nn::Module& target = agent_.target_network();
  for (const torch::Tensor& p : target.parameters()) tensors.push_back(p);
  for (const torch::Tensor& b : target.buffers()) tensors.push_back(b);
  return tensors;
}

void DqnAlgorithm::save(Archive& archive) {
  agent_.save_state(archive.add_child("agent"));
  put_int(archive, "has_replay", checkpoint_replay_ ? 1 : 0);
  if (checkpoint_replay_) buffer_.save(archive.add_child("replay"));
  put_rng(archive, "sample_rng", sample_rng_);
  put_int(archive, "next_target", next_target_);
  put_int(archive, "next_train", next_train_);
  put_int(archive, "updates", updates_);
}

void DqnAlgorithm::load(const Archive& archive, const torch::Tensor& obs, std::int64_t steps) {
  agent_.load_state(archive.child("agent"));
  const bool has_replay = get_int(archive, "has_replay") != 0;
  if (has_replay) buffer_.load(archive.child("replay"));
  get_rng(archive, "sample_rng", sample_rng_);
  next_target_ = get_int(archive, "next_target");
  next_train_ = get_int(archive, "next_train");
  updates_ = get_int(archive, "updates");
  if (!has_replay) {
    // Without the stored buffer the run goes on from an empty one, which fills before learning resumes; each
    // env is mid-episode, so its stack's frames are stored as they are.
    for (int i = 0; i < obs.size(0); ++i) buffer_.resume_episode(i, obs[i]);
    next_train_ = std::max(next_train_, steps + config_.learning_starts);
  }
}

}  // namespace ivrl::agents
