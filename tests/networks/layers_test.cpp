// run_layers: the same function as Sequential::forward, with one-row Linear layers as matrix-vector products.

#include "networks/layers.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

namespace ivrl::networks {
namespace {

torch::nn::Sequential mlp() {
  torch::manual_seed(3);
  return torch::nn::Sequential(torch::nn::Linear(300, 64), torch::nn::ReLU(),
                               torch::nn::Linear(torch::nn::LinearOptions(64, 5).bias(false)));
}

TEST(RunLayers, OneRowWithoutGradientsMatchesTheSequentialWithinRounding) {
  torch::nn::Sequential layers = mlp();
  const torch::Tensor x = torch::randn({1, 300});
  torch::NoGradGuard no_grad;
  const torch::Tensor fast = run_layers(layers, x);
  const torch::Tensor reference = layers->forward(x);
  ASSERT_EQ(fast.sizes(), reference.sizes());
  EXPECT_TRUE(torch::allclose(fast, reference, /*rtol=*/1e-5, /*atol=*/1e-5));
  // It is the matrix-vector product, bit for bit.
  const auto* first = layers->ptr(0)->as<torch::nn::Linear>();
  const auto* last = layers->ptr(2)->as<torch::nn::Linear>();
  const torch::Tensor hidden = torch::relu(torch::addmv(first->bias, first->weight, x[0]));
  EXPECT_TRUE(torch::equal(fast[0], torch::mv(last->weight, hidden)));
}

TEST(RunLayers, BatchesAndGradientsTakeTheSequentialPathBitForBit) {
  torch::nn::Sequential layers = mlp();
  const torch::Tensor batch = torch::randn({4, 300});
  {
    torch::NoGradGuard no_grad;
    EXPECT_TRUE(torch::equal(run_layers(layers, batch), layers->forward(batch)));
  }
  const torch::Tensor row = torch::randn({1, 300});
  const torch::Tensor with_grad = run_layers(layers, row);  // training: the GEMM, bit for bit
  EXPECT_TRUE(with_grad.requires_grad());
  EXPECT_TRUE(torch::equal(with_grad, layers->forward(row)));
  with_grad.sum().backward();
  EXPECT_TRUE(layers->parameters()[0].grad().defined());
}

TEST(RunLayers, OneRowInInferenceModeTakesTheMatrixVectorProduct) {
  torch::nn::Sequential layers = mlp();
  const torch::Tensor x = torch::randn({1, 300});
  torch::Tensor reference;
  {
    torch::NoGradGuard no_grad;
    reference = layers->forward(x);
  }
  torch::InferenceMode inference;
  const torch::Tensor fast = run_layers(layers, x);
  EXPECT_TRUE(torch::allclose(fast, reference, 1e-5, 1e-5));
  const auto* first = layers->ptr(0)->as<torch::nn::Linear>();
  const auto* last = layers->ptr(2)->as<torch::nn::Linear>();
  const torch::Tensor hidden = torch::relu(torch::addmv(first->bias, first->weight, x[0]));
  EXPECT_TRUE(torch::equal(fast[0], torch::mv(last->weight, hidden)));  // the matrix-vector product
}

}  // namespace
}  // namespace ivrl::networks
