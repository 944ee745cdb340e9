#include "networks/value_network.h"

#include <torch/torch.h>

#include "networks/q_network.h"

namespace ivrl::networks {

namespace {

ValueOutput to_value_output(const QOutput& out) {
  return ValueOutput{out.q, torch::Tensor()};
}

ValueOutput to_value_output(const IvQOutput& out) {
  return ValueOutput{out.q, out.weights};
}

// A QNetwork or IvQNetwork (module holder `Holder`) seen as a ValueNetwork.
template <class Holder>
class HeldValueNetwork : public ValueNetwork {
 public:
  explicit HeldValueNetwork(Holder net) : net_(std::move(net)) {}
  ValueOutput forward(const torch::Tensor& obs) override { return to_value_output(net_->forward(obs)); }
  torch::nn::Module& module() override { return *net_; }
  std::unique_ptr<ValueNetwork> clone() const override {
    using Impl = typename Holder::ContainedType;
    return std::make_unique<HeldValueNetwork>(Holder(std::dynamic_pointer_cast<Impl>(net_->clone())));
  }

 private:
  Holder net_;
};

}  // namespace

std::unique_ptr<ValueNetwork> make_value_network(const ValueNetworkOptions& o) {
  if (o.innate) {
    return std::make_unique<HeldValueNetwork<IvQNetwork>>(
        IvQNetwork(IvQNetworkOptions{o.encoder, o.num_actions, o.num_utilities, o.hidden}));
  }
  return std::make_unique<HeldValueNetwork<QNetwork>>(
      QNetwork(QNetworkOptions{o.encoder, o.num_actions, o.hidden, o.dueling}));
}

}  // namespace ivrl::networks
