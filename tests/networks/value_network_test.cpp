#include "networks/value_network.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "networks/q_network.h"

namespace ivrl::networks {
namespace {

ValueNetworkOptions options(bool dueling, bool innate) {
  ValueNetworkOptions o;
  o.encoder.obs_shape = {4};
  o.num_actions = 3;
  o.num_utilities = 2;
  o.hidden = 16;
  o.dueling = dueling;
  o.innate = innate;
  return o;
}

TEST(ValueNetwork, EachKindGivesQAndOnlyTheInnateOneGivesNeeds) {
  const torch::Tensor obs = torch::randn({5, 4});
  for (const auto& [dueling, innate] : {std::pair{false, false}, std::pair{true, false}, std::pair{false, true}}) {
    torch::manual_seed(1);
    const std::unique_ptr<ValueNetwork> net = make_value_network(options(dueling, innate));
    const ValueOutput out = net->forward(obs);
    EXPECT_EQ(out.q.sizes(), torch::IntArrayRef({5, 3}));
    EXPECT_EQ(out.weights.defined(), innate);
    if (innate) {
      EXPECT_EQ(out.weights.sizes(), torch::IntArrayRef({5, 2}));
      EXPECT_TRUE(torch::allclose(out.weights.sum(1), torch::ones({5})));
    }
  }
}

TEST(ValueNetwork, TheKindsAreTheNetworksOfQNetworkH) {
  // Same seed, same construction: the interface adds nothing to the plain, dueling or IV-DQN network.
  const torch::Tensor obs = torch::randn({3, 4});
  torch::manual_seed(7);
  const auto dueling = make_value_network(options(true, false));
  torch::manual_seed(7);
  QNetwork direct(QNetworkOptions{options(true, false).encoder, 3, 16, true});
  EXPECT_TRUE(torch::equal(dueling->forward(obs).q, direct->forward(obs).q));
  torch::manual_seed(7);
  const auto innate = make_value_network(options(false, true));
  torch::manual_seed(7);
  IvQNetwork iv(IvQNetworkOptions{options(false, true).encoder, 3, 2, 16});
  EXPECT_TRUE(torch::equal(innate->forward(obs).q, iv->forward(obs).q));
  EXPECT_TRUE(torch::equal(innate->forward(obs).weights, iv->forward(obs).weights));
}

TEST(ValueNetwork, CloneIsADeepCopy) {
  const std::unique_ptr<ValueNetwork> net = make_value_network(options(false, true));
  const std::unique_ptr<ValueNetwork> copy = net->clone();
  const auto a = net->module().parameters();
  const auto b = copy->module().parameters();
  ASSERT_EQ(a.size(), b.size());
  torch::NoGradGuard no_grad;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(torch::equal(a[i], b[i]));
    EXPECT_NE(a[i].data_ptr(), b[i].data_ptr());
  }
  b[0].add_(1.0);
  EXPECT_FALSE(torch::equal(a[0], b[0]));  // the original does not move with its copy
}

}  // namespace
}  // namespace ivrl::networks
