#pragma once
// Observation encoders for uint8 pixels [C, H, W] of any size, scaled to [0, 1] inside the network: the
// Nature CNN (32@8×8/4, 64@4×4/2, 64@3×3/1) or a light CNN (16@8×8/4, 32@4×4/2, the 2013 DQN trunk, about
// 3.5× cheaper to train); and an MLP for float vectors. Built from the EnvSpec.

#include <torch/nn/cloneable.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/pimpl.h>

#include <cstdint>
#include <string>
#include <vector>

#include "envs/env_spec.h"

namespace ivrl::networks {

struct EncoderOptions {
  std::vector<int> obs_shape;  ///< [C, H, W] for pixels, [D] for vectors
  bool pixels = false;         ///< a CNN (true) or an MLP (false)
  std::string cnn = "nature";  ///< pixels: nature or light
  std::int64_t fc = 0;         ///< a final Linear(features, fc) + ReLU inside the encoder (0: none)
  std::vector<std::int64_t> mlp_hidden = {64, 64};  ///< MLP layer sizes (vectors only)
};

/// Options for an encoder of `spec`'s observations.
EncoderOptions encoder_options(const envs::EnvSpec& spec, std::vector<std::int64_t> mlp_hidden = {64, 64},
                               std::string cnn = "nature");
/// The CNN architectures encoders offer.
const std::vector<std::string>& cnn_names();

class EncoderImpl : public torch::nn::Cloneable<EncoderImpl> {
 public:
  explicit EncoderImpl(EncoderOptions options);
  void reset() override;
  /// obs [B, C, H, W] uint8 (or float in [0, 255]) or [B, D] float → features [B, output_size()]
  torch::Tensor forward(torch::Tensor obs);
  std::int64_t output_size() const { return output_size_; }
  void pretty_print(std::ostream& stream) const override;

  EncoderOptions options;

 private:
  torch::nn::Sequential body_{nullptr};
  std::int64_t output_size_ = 0;
};
TORCH_MODULE(Encoder);

}  // namespace ivrl::networks
