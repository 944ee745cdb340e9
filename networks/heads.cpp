#include "networks/heads.h"

#include <torch/torch.h>

#include "networks/layers.h"

namespace ivrl::networks {

torch::nn::Sequential mlp_head(const HeadOptions& options) {
  torch::nn::Sequential net;
  if (options.hidden > 0) {
    net->push_back(torch::nn::Linear(options.in, options.hidden));
    net->push_back(torch::nn::ReLU());
    net->push_back(torch::nn::Linear(options.hidden, options.out));
  } else {
    net->push_back(torch::nn::Linear(options.in, options.out));
  }
  return net;
}

QHeadImpl::QHeadImpl(HeadOptions options_) : options(options_) {
  reset();
}
void QHeadImpl::reset() {
  net_ = register_module("net", mlp_head(options));
}
torch::Tensor QHeadImpl::forward(const torch::Tensor& features) {
  return run_layers(net_, features);
}

DuelingHeadImpl::DuelingHeadImpl(HeadOptions options_) : options(options_) {
  reset();
}
void DuelingHeadImpl::reset() {
  value_ = register_module("value", mlp_head(HeadOptions{options.in, options.hidden, 1}));
  advantage_ = register_module("advantage", mlp_head(options));
}
torch::Tensor DuelingHeadImpl::forward(const torch::Tensor& features) {
  const torch::Tensor advantage = run_layers(advantage_, features);
  return run_layers(value_, features) + advantage - advantage.mean(1, /*keepdim=*/true);
}

NeedsHeadImpl::NeedsHeadImpl(HeadOptions options_) : options(options_) {
  reset();
}
void NeedsHeadImpl::reset() {
  net_ = register_module("net", mlp_head(options));
}
torch::Tensor NeedsHeadImpl::forward(const torch::Tensor& features) {
  return torch::softmax(run_layers(net_, features), 1);
}

UtilityHeadImpl::UtilityHeadImpl(HeadOptions options_, std::int64_t num_actions_, std::int64_t num_utilities_)
    : options(options_), num_actions(num_actions_), num_utilities(num_utilities_) {
  options.out = num_actions * num_utilities;
  reset();
}
void UtilityHeadImpl::reset() {
  net_ = register_module("net", mlp_head(options));
}
torch::Tensor UtilityHeadImpl::forward(const torch::Tensor& features) {
  return run_layers(net_, features).view({-1, num_actions, num_utilities});
}

}  // namespace ivrl::networks
