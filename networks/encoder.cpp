#include "networks/encoder.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <array>

#include "core/error.h"
#include "networks/layers.h"

namespace ivrl::networks {

namespace {
std::int64_t conv_out(std::int64_t size, std::int64_t kernel, std::int64_t stride) {
  return (size - kernel) / stride + 1;
}
}  // namespace

const std::vector<std::string>& cnn_names() {
  static const std::vector<std::string> kNames = {"nature", "light"};
  return kNames;
}

EncoderOptions encoder_options(const envs::EnvSpec& spec, std::vector<std::int64_t> mlp_hidden, std::string cnn) {
  EncoderOptions options;
  options.cnn = std::move(cnn);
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
    if (options.obs_shape.size() != 3) throw Error("CNN encoder: pixel observations must be [C, H, W]");
    const bool light = options.cnn == "light";
    if (!light && options.cnn != "nature") {
      throw Error(fmt::format("CNN encoder: unknown architecture '{}'; choose nature or light", options.cnn));
    }
    const std::int64_t c = options.obs_shape[0];
    std::int64_t h = options.obs_shape[1];
    std::int64_t w = options.obs_shape[2];
    const std::int64_t min_size = light ? 20 : 36;
    if (h < min_size || w < min_size) {
      throw Error(
          fmt::format("{} CNN: {}x{} observations are too small; it needs at least {}x{} (use "
                      "env.frames to resize)",
                      options.cnn, w, h, min_size, min_size));
    }
    // (out channels, kernel, stride) per layer.
    const std::vector<std::array<std::int64_t, 3>> layers =
        light ? std::vector<std::array<std::int64_t, 3>>{{16, 8, 4}, {32, 4, 2}}
              : std::vector<std::array<std::int64_t, 3>>{{32, 8, 4}, {64, 4, 2}, {64, 3, 1}};
    std::int64_t in = c;
    for (const auto& [out, kernel, stride] : layers) {
      body_->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, kernel).stride(stride)));
      body_->push_back(torch::nn::ReLU());
      h = conv_out(h, kernel, stride);
      w = conv_out(w, kernel, stride);
      in = out;
    }
    body_->push_back(torch::nn::Flatten());
    output_size_ = in * h * w;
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
  if (options.fc > 0) {
    body_->push_back(torch::nn::Linear(output_size_, options.fc));
    body_->push_back(torch::nn::ReLU());
    output_size_ = options.fc;
  }
  register_module("body", body_);
}

torch::Tensor EncoderImpl::forward(torch::Tensor obs) {
  if (options.pixels) {
    // uint8 → float once, scaled in place on the fresh copy (a float input is not the caller's to modify).
    obs = obs.scalar_type() == torch::kUInt8 ? obs.to(torch::kFloat32).mul_(1.0 / 255.0) : obs.div(255.0);
  }
  return run_layers(body_, obs);
}

void EncoderImpl::pretty_print(std::ostream& stream) const {
  if (options.pixels) {
    stream << fmt::format("ivrl::networks::Encoder({}CNN, input=[{}, {}, {}], features={})",
                          options.cnn == "light" ? "Light" : "Nature", options.obs_shape[0], options.obs_shape[1],
                          options.obs_shape[2], output_size_);
  } else {
    stream << fmt::format("ivrl::networks::Encoder(MLP, input={}, hidden=[{}], features={})", options.obs_shape[0],
                          fmt::join(options.mlp_hidden, ", "), output_size_);
  }
}

}  // namespace ivrl::networks
