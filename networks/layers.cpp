#include "networks/layers.h"

namespace ivrl::networks {

torch::Tensor run_linear(const torch::nn::LinearImpl& linear, const torch::Tensor& input) {
  const bool one_row = input.dim() == 2 && input.size(0) == 1 && input.device().is_cpu() &&
                       input.scalar_type() == torch::kFloat32 && !torch::GradMode::is_enabled();
  if (!one_row) return torch::nn::functional::linear(input, linear.weight, linear.bias);
  const torch::Tensor row = input.select(0, 0);
  torch::Tensor out =
      linear.bias.defined() ? torch::addmv(linear.bias, linear.weight, row) : torch::mv(linear.weight, row);
  return out.unsqueeze(0);
}

torch::Tensor run_layers(torch::nn::Sequential& layers, torch::Tensor input) {
  for (auto& layer : *layers) {
    if (const auto* linear = layer.ptr()->as<torch::nn::Linear>()) {
      input = run_linear(*linear, input);
    } else {
      input = layer.forward(input);
    }
  }
  return input;
}

}  // namespace ivrl::networks
