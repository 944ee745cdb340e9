#include "networks/q_network.h"

#include <fmt/format.h>
#include <torch/torch.h>

namespace ivrl::networks {

QNetworkImpl::QNetworkImpl(QNetworkOptions options_) : options(std::move(options_)) {
  reset();
}

void QNetworkImpl::reset() {
  encoder_ = register_module("encoder", Encoder(options.encoder));
  const HeadOptions head{encoder_->output_size(), options.hidden, options.num_actions};
  if (options.dueling) {
    dueling_head_ = register_module("dueling_head", DuelingHead(head));
  } else {
    q_head_ = register_module("q_head", QHead(head));
  }
}

QOutput QNetworkImpl::forward(const torch::Tensor& obs) {
  const torch::Tensor features = encoder_->forward(obs);
  return QOutput{options.dueling ? dueling_head_->forward(features) : q_head_->forward(features)};
}

void QNetworkImpl::pretty_print(std::ostream& stream) const {
  stream << fmt::format("ivrl::networks::QNetwork(actions={}, hidden={}, dueling={})", options.num_actions,
                        options.hidden, options.dueling);
}

IvQNetworkImpl::IvQNetworkImpl(IvQNetworkOptions options_) : options(std::move(options_)) {
  reset();
}

void IvQNetworkImpl::reset() {
  encoder_ = register_module("encoder", Encoder(options.encoder));
  const std::int64_t features = encoder_->output_size();
  needs_ = register_module("needs", NeedsHead(HeadOptions{features, options.hidden, options.num_utilities}));
  utility_ = register_module(
      "utility", UtilityHead(HeadOptions{features, options.hidden, 0}, options.num_actions, options.num_utilities));
}

IvQOutput IvQNetworkImpl::forward(const torch::Tensor& obs) {
  const torch::Tensor features = encoder_->forward(obs);
  IvQOutput out;
  out.weights = needs_->forward(features);
  out.utilities = utility_->forward(features);
  out.q = (out.utilities * out.weights.unsqueeze(1)).sum(2);
  return out;
}

void IvQNetworkImpl::pretty_print(std::ostream& stream) const {
  stream << fmt::format("ivrl::networks::IvQNetwork(actions={}, utilities={}, hidden={})", options.num_actions,
                        options.num_utilities, options.hidden);
}

}  // namespace ivrl::networks
