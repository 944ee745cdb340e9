#include "networks/encoder.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include "core/error.h"

namespace ivrl::networks {

namespace {
std::int64_t conv_out(std::int64_t size, std::int64_t kernel, std::int64_t stride) {
  return (size - kernel) / stride + 1;
}
}  // namespace

EncoderOptions encoder_options(const envs::EnvSpec& spec, std::vector<std::int64_t> mlp_hidden) {
  EncoderOptions options;
  options.obs_shape = spec.obs_shape;
  options.pixels = spec.obs_type == envs::ObsType::kPixels;
  options.mlp_hidden = std::move(mlp_hidden);
  return options;
}

EncoderImpl::EncoderImpl(EncoderOptions options_) : options(std::move(options_)) {
  reset();
}

void EncoderImpl::reset() {
  body_ = torch::nn::Sequential();
  if (options.pixels) {
    if (options.obs_shape.size() != 3) throw Error("Nature CNN: pixel observations must be [C, H, W]");
    const std::int64_t c = options.obs_shape[0];
    std::int64_t h = options.obs_shape[1];
    std::int64_t w = options.obs_shape[2];
    if (h < 36 || w < 36) {
      throw Error(
          fmt::format("Nature CNN: {}x{} observations are too small; it needs at least 36x36 (use "
                      "env.frames to resize)",
                      w, h));
    }
    body_->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(c, 32, 8).stride(4)));
    body_->push_back(torch::nn::ReLU());
    body_->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(32, 64, 4).stride(2)));
    body_->push_back(torch::nn::ReLU());
    body_->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(64, 64, 3).stride(1)));
    body_->push_back(torch::nn::ReLU());
    body_->push_back(torch::nn::Flatten());
    h = conv_out(conv_out(conv_out(h, 8, 4), 4, 2), 3, 1);
    w = conv_out(conv_out(conv_out(w, 8, 4), 4, 2), 3, 1);
    output_size_ = 64 * h * w;
  } else {
    if (options.obs_shape.size() != 1) throw Error("MLP encoder: vector observations must be [D]");
    std::int64_t in = options.obs_shape[0];
    for (const std::int64_t hidden : options.mlp_hidden) {
      body_->push_back(torch::nn::Linear(in, hidden));
      body_->push_back(torch::nn::ReLU());
      in = hidden;
    }
    output_size_ = in;
  }
  register_module("body", body_);
}

torch::Tensor EncoderImpl::forward(torch::Tensor obs) {
  if (options.pixels) {
    // uint8 → float once, scaled in place on the fresh copy (a float input is not the caller's to modify).
    obs = obs.scalar_type() == torch::kUInt8 ? obs.to(torch::kFloat32).mul_(1.0 / 255.0) : obs.div(255.0);
  }
  return body_->forward(obs);
}

void EncoderImpl::pretty_print(std::ostream& stream) const {
  if (options.pixels) {
    stream << fmt::format("ivrl::networks::Encoder(NatureCNN, input=[{}, {}, {}], features={})", options.obs_shape[0],
                          options.obs_shape[1], options.obs_shape[2], output_size_);
  } else {
    stream << fmt::format("ivrl::networks::Encoder(MLP, input={}, hidden=[{}], features={})", options.obs_shape[0],
                          fmt::join(options.mlp_hidden, ", "), output_size_);
  }
}

}  // namespace ivrl::networks
