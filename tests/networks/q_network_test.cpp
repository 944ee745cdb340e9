#include "networks/q_network.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <sstream>

namespace ivrl::networks {
namespace {

EncoderOptions pixels(int c, int h, int w) {
  EncoderOptions options;
  options.obs_shape = {c, h, w};
  options.pixels = true;
  return options;
}

EncoderOptions vector(int d) {
  EncoderOptions options;
  options.obs_shape = {d};
  return options;
}

TEST(Encoder, NatureCnnHas3136FeaturesOn84x84AndAdaptsToOtherSizes) {
  Encoder encoder(pixels(4, 84, 84));
  EXPECT_EQ(encoder->output_size(), 3136);
  const torch::Tensor obs = torch::randint(0, 256, {2, 4, 84, 84}, torch::kUInt8);
  EXPECT_EQ(encoder->forward(obs).sizes(), torch::IntArrayRef({2, 3136}));
  Encoder wide(pixels(1, 120, 160));
  EXPECT_EQ(wide->output_size(), 64 * 11 * 16);
  EXPECT_EQ(wide->forward(torch::zeros({1, 1, 120, 160}, torch::kUInt8)).size(1), wide->output_size());
  EXPECT_THROW(Encoder(pixels(1, 20, 20)), std::exception);
}

TEST(Encoder, Uint8IsScaledToUnitRangeInside) {
  Encoder encoder(pixels(1, 36, 36));
  const torch::Tensor bytes = torch::full({1, 1, 36, 36}, 255, torch::kUInt8);
  const torch::Tensor ones = torch::ones({1, 1, 36, 36});
  // Feeding 255 as uint8 equals feeding 255.0 as float: both are divided by 255.
  EXPECT_TRUE(torch::allclose(encoder->forward(bytes), encoder->forward(ones * 255)));
}

TEST(Encoder, MlpForVectors) {
  EncoderOptions options = vector(4);
  options.mlp_hidden = {32, 16};
  Encoder encoder(options);
  EXPECT_EQ(encoder->output_size(), 16);
  EXPECT_EQ(encoder->forward(torch::randn({5, 4})).sizes(), torch::IntArrayRef({5, 16}));
}

TEST(QNetwork, ShapesAndTheDuelingMeanAdvantageRule) {
  QNetwork plain(QNetworkOptions{vector(4), 3, 32, false});
  EXPECT_EQ(plain->forward(torch::randn({7, 4})).q.sizes(), torch::IntArrayRef({7, 3}));
  QNetwork dueling(QNetworkOptions{vector(4), 5, 32, true});
  const torch::Tensor obs = torch::randn({6, 4});
  const torch::Tensor q = dueling->forward(obs).q;
  ASSERT_EQ(q.sizes(), torch::IntArrayRef({6, 5}));
  // The advantage stream is centred per sample: shifting its output bias by a constant changes nothing.
  torch::Tensor bias;
  for (const auto& p : dueling->named_parameters()) {
    if (p.key().find("advantage") != std::string::npos && p.key().find("bias") != std::string::npos) bias = p.value();
  }
  ASSERT_TRUE(bias.defined());
  {
    torch::NoGradGuard no_grad;
    bias.add_(3.0);
  }
  EXPECT_TRUE(torch::allclose(dueling->forward(obs).q, q, 1e-5, 1e-5));
}

TEST(IvQNetwork, QIsTheNeedsWeightedSumOfUtilities) {
  IvQNetwork net(IvQNetworkOptions{vector(4), 3, 4, 32});
  const IvQOutput out = net->forward(torch::randn({8, 4}));
  ASSERT_EQ(out.q.sizes(), torch::IntArrayRef({8, 3}));
  ASSERT_EQ(out.weights.sizes(), torch::IntArrayRef({8, 4}));
  ASSERT_EQ(out.utilities.sizes(), torch::IntArrayRef({8, 3, 4}));
  EXPECT_TRUE(torch::allclose(out.weights.sum(1), torch::ones({8}), 1e-6, 1e-6));
  EXPECT_TRUE((out.weights > 0).all().item<bool>());
  for (int b = 0; b < 8; ++b) {
    for (int a = 0; a < 3; ++a) {
      const float expected = (out.utilities[b][a] * out.weights[b]).sum().item<float>();
      EXPECT_NEAR(out.q[b][a].item<float>(), expected, 1e-5);
    }
  }
}

TEST(IvQNetwork, GradientsReachEveryParameter) {
  IvQNetwork net(IvQNetworkOptions{pixels(4, 84, 84), 8, 4, 64});
  const IvQOutput out = net->forward(torch::randint(0, 256, {2, 4, 84, 84}, torch::kUInt8));
  (out.q.sum() + out.weights.pow(2).sum()).backward();
  for (const auto& p : net->named_parameters()) {
    ASSERT_TRUE(p.value().grad().defined()) << p.key();
    EXPECT_GT(p.value().grad().abs().sum().item<float>(), 0.F) << p.key();
  }
}

TEST(QNetwork, GradientsReachEveryDuelingParameter) {
  QNetwork net(QNetworkOptions{vector(4), 2, 16, true});
  net->forward(torch::randn({3, 4})).q.pow(2).sum().backward();
  for (const auto& p : net->named_parameters()) {
    ASSERT_TRUE(p.value().grad().defined()) << p.key();
    EXPECT_GT(p.value().grad().abs().sum().item<float>(), 0.F) << p.key();
  }
}

TEST(Networks, CloneGivesIndependentWeights) {
  IvQNetwork net(IvQNetworkOptions{vector(4), 2, 3, 16});
  auto copy = std::dynamic_pointer_cast<IvQNetworkImpl>(net->clone());
  ASSERT_NE(copy, nullptr);
  const torch::Tensor obs = torch::randn({4, 4});
  EXPECT_TRUE(torch::equal(net->forward(obs).q, copy->forward(obs).q));
  {
    torch::NoGradGuard no_grad;
    for (auto& p : copy->parameters()) p.add_(1.0);
  }
  EXPECT_FALSE(torch::equal(net->forward(obs).q, copy->forward(obs).q));
  // A module holder copy shares weights instead.
  IvQNetwork shared = net;
  EXPECT_EQ(shared->parameters()[0].data_ptr(), net->parameters()[0].data_ptr());
}

TEST(Networks, PrettyPrintNamesTheConfiguration) {
  std::ostringstream text;
  text << *IvQNetwork(IvQNetworkOptions{pixels(4, 84, 84), 8, 4, 512});
  EXPECT_NE(text.str().find("ivrl::networks::IvQNetwork(actions=8, utilities=4, hidden=512)"), std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("Encoder(NatureCNN, input=[4, 84, 84], features=3136)"), std::string::npos) << text.str();
  std::ostringstream dqn;
  dqn << *QNetwork(QNetworkOptions{vector(4), 2, 64, true});
  EXPECT_NE(dqn.str().find("QNetwork(actions=2, hidden=64, dueling=true)"), std::string::npos) << dqn.str();
}

}  // namespace
}  // namespace ivrl::networks
