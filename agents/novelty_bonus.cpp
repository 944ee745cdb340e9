#include "agents/novelty_bonus.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include "agents/archive.h"
#include "agents/state_archive.h"
#include "core/error.h"

namespace ivrl::agents {

namespace {

constexpr std::int64_t kMinFrameSide = 36;  // the pooling and three convolutions' smallest input
constexpr double kClip = 5.0;
// The share of the novelty-sum moments forgotten per rollout (a half-life of ~14 rollouts): the bonus is
// novelty relative to the recent typical novelty sum, which falls by orders of magnitude as the predictor
// learns (my_way_home: 27x in the first 50k agent steps), so cumulative moments would let it vanish.
constexpr double kReturnForget = 0.05;

/// A small CNN on one plane: 2x2 average pooling (84x84 -> 42x42), then 8@4x4/2, 16@4x4/2, 16@3x3/2, leaky
/// ReLUs, a Linear to 256 (about 0.3 M multiply-adds per frame, under a fifth of the light actor-critic CNN).
torch::nn::Sequential pixel_body(std::int64_t height, std::int64_t width) {
  torch::nn::Sequential body(torch::nn::AvgPool2d(torch::nn::AvgPool2dOptions(2)),
                             torch::nn::Conv2d(torch::nn::Conv2dOptions(1, 8, 4).stride(2)), torch::nn::LeakyReLU(),
                             torch::nn::Conv2d(torch::nn::Conv2dOptions(8, 16, 4).stride(2)), torch::nn::LeakyReLU(),
                             torch::nn::Conv2d(torch::nn::Conv2dOptions(16, 16, 3).stride(2)), torch::nn::LeakyReLU(),
                             torch::nn::Flatten());
  torch::NoGradGuard no_grad;
  const std::int64_t flat = body->forward(torch::zeros({1, 1, height, width})).size(1);
  body->push_back(torch::nn::Linear(flat, 256));
  body->push_back(torch::nn::LeakyReLU());
  return body;
}

torch::nn::Sequential vector_body(std::int64_t size) {
  return torch::nn::Sequential(torch::nn::Linear(size, 64), torch::nn::LeakyReLU(), torch::nn::Linear(64, 256),
                               torch::nn::LeakyReLU());
}

/// The networks' input shape for one observation: [1, H, W] (the newest plane) or [D].
std::vector<std::int64_t> input_shape(const NoveltyBonusOptions& options) {
  if (!options.pixels) return options.obs_shape;
  if (options.obs_shape.size() != 3 || options.obs_shape[1] < kMinFrameSide || options.obs_shape[2] < kMinFrameSide) {
    throw ConfigError(
        fmt::format("ac.novelty: frames of {} are too small for the novelty networks (at least {}x{} "
                    "pixels): raise env.frames.height/width or set ac.novelty: 0",
                    fmt::join(options.obs_shape, "x"), kMinFrameSide, kMinFrameSide));
  }
  return {1, options.obs_shape[1], options.obs_shape[2]};
}

}  // namespace

/// The fixed target and the learning predictor (one more layer, as in the paper), registered as one module
/// so that they save together.
struct NoveltyBonus::Networks : torch::nn::Module {
  Networks(const NoveltyBonusOptions& options, const std::vector<std::int64_t>& shape) {
    const auto body = [&] { return options.pixels ? pixel_body(shape[1], shape[2]) : vector_body(shape[0]); };
    torch::nn::Sequential target_net = body();
    target_net->push_back(torch::nn::Linear(256, options.features));
    torch::nn::Sequential predictor_net = body();
    predictor_net->push_back(torch::nn::Linear(256, 256));
    predictor_net->push_back(torch::nn::ReLU());
    predictor_net->push_back(torch::nn::Linear(256, options.features));
    target = register_module("target", target_net);
    predictor = register_module("predictor", predictor_net);
    for (torch::Tensor& p : target->parameters()) p.set_requires_grad(false);
  }
  torch::nn::Sequential target{nullptr};
  torch::nn::Sequential predictor{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer;
};

NoveltyBonus::NoveltyBonus(NoveltyBonusOptions options)
    : options_(std::move(options)),
      obs_moments_(input_shape(options_)),
      return_moments_({}, kReturnForget),
      novelty_sums_(torch::zeros({options_.num_envs}, torch::kFloat64)) {
  torch::manual_seed(options_.seed);
  networks_ = std::make_unique<Networks>(options_, obs_moments_.mean().sizes().vec());
  networks_->to(options_.device);
  networks_->optimizer =
      std::make_unique<torch::optim::Adam>(networks_->predictor->parameters(), torch::optim::AdamOptions(options_.lr));
}

NoveltyBonus::~NoveltyBonus() = default;

torch::Tensor NoveltyBonus::inputs_of(const torch::Tensor& obs) const {
  if (!options_.pixels) return obs.to(options_.device, torch::kFloat32);
  const std::int64_t planes = obs.size(1);
  return obs.slice(1, planes - 1, planes).to(options_.device).to(torch::kFloat32).div_(255.0);
}

torch::Tensor NoveltyBonus::normalised(const torch::Tensor& inputs) const {
  const torch::Tensor mean = obs_moments_.mean().to(options_.device, torch::kFloat32);
  const torch::Tensor std = obs_moments_.var().add(1e-8).sqrt().to(options_.device, torch::kFloat32);
  return ((inputs - mean) / std).clamp(-kClip, kClip);
}

torch::Tensor NoveltyBonus::errors(const torch::Tensor& inputs) {
  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    target = networks_->target->forward(inputs);
  }
  return (networks_->predictor->forward(inputs) - target).pow(2).mean(1);
}

torch::Tensor NoveltyBonus::novelty(const torch::Tensor& obs) {
  torch::NoGradGuard no_grad;
  return errors(normalised(inputs_of(obs))).to(torch::kCPU);
}

torch::Tensor NoveltyBonus::rollout_bonus(const torch::Tensor& obs, const torch::Tensor& last_obs,
                                          const torch::Tensor& done) {
  const std::int64_t steps = obs.size(0);
  const std::int64_t envs = obs.size(1);
  if (envs != options_.num_envs || last_obs.size(0) != envs || done.dim() != 2 || done.size(0) != steps ||
      done.size(1) != envs) {
    throw std::invalid_argument("NoveltyBonus: obs must be [T, N, obs...], last_obs [N, obs...], done [T, N]");
  }
  // Step t led to observation t + 1, the last step to last_obs.
  const torch::Tensor inputs = torch::cat({inputs_of(obs.flatten(0, 1)).slice(0, envs), inputs_of(last_obs)});
  obs_moments_.update(inputs);
  const torch::Tensor x = normalised(inputs);
  const torch::Tensor per_sample = errors(x);
  const torch::Tensor loss = per_sample.mean();
  last_loss_ = loss.item<double>();
  networks_->optimizer->zero_grad();
  loss.backward();
  if (reducer_ != nullptr) reducer_->average_gradients(networks_->predictor->parameters());
  networks_->optimizer->step();
  const torch::Tensor raw = per_sample.detach().to(torch::kCPU, torch::kFloat64).view({steps, envs}) *
                            (1.0 - done.to(torch::kFloat64));  // a final observation is the next episode's business
  torch::Tensor sums = torch::empty_like(raw);
  for (std::int64_t t = 0; t < steps; ++t) {
    novelty_sums_ = novelty_sums_ * options_.gamma + raw[t];
    sums[t].copy_(novelty_sums_);
  }
  return_moments_.update(sums.flatten());
  // The root mean square of the sums, not their standard deviation: where every frame is about equally novel
  // the sums are about equal, their spread vanishes once the moments have forgotten the sums' ramp-up from 0,
  // and dividing by it makes the bonus explode. With the RMS, a steady novelty earns 1 - gamma per step.
  const double mean = return_moments_.mean().item<double>();
  const double rms = std::sqrt(return_moments_.var().item<double>() + mean * mean + 1e-12);
  const torch::Tensor bonus = (raw / rms).to(torch::kFloat32);
  last_bonus_ = bonus.mean().item<double>();
  return bonus;
}

std::vector<torch::Tensor> NoveltyBonus::parameters() const {
  std::vector<torch::Tensor> tensors = networks_->target->parameters();
  for (const torch::Tensor& p : networks_->predictor->parameters()) tensors.push_back(p);
  return tensors;
}

void NoveltyBonus::save(Archive& archive) {
  write_module(archive.add_child("networks"), *networks_);
  write_optimizer(archive.add_child("optimizer"), *networks_->optimizer);
  obs_moments_.save(archive.add_child("obs_moments"));
  return_moments_.save(archive.add_child("return_moments"));
  put_tensor(archive, "novelty_sums", novelty_sums_);
}

void NoveltyBonus::load(const Archive& archive) {
  read_module(archive.child("networks"), *networks_);
  read_optimizer(archive.child("optimizer"), *networks_->optimizer);
  obs_moments_.load(archive.child("obs_moments"));
  return_moments_.load(archive.child("return_moments"));
  get_tensor(archive, "novelty_sums", novelty_sums_);
}

}  // namespace ivrl::agents
