#include "networks/chunked_gradients.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <stdexcept>
#include <vector>

namespace ivrl::networks {
namespace {

// A small conv net (oneDNN convolutions and BLAS matrix products, as the real encoders use) and a batch.
struct Problem {
  torch::nn::Sequential net{torch::nn::Conv2d(torch::nn::Conv2dOptions(4, 8, 8).stride(4)),
                            torch::nn::ReLU(),
                            torch::nn::Conv2d(torch::nn::Conv2dOptions(8, 16, 4).stride(2)),
                            torch::nn::ReLU(),
                            torch::nn::Flatten(),
                            torch::nn::Linear(16 * 9 * 9, 6)};
  torch::Tensor obs;
  torch::Tensor target;

  explicit Problem(std::int64_t batch) {
    torch::manual_seed(7);
    for (auto& p : net->parameters()) p.data().normal_(0, 0.1);
    obs = torch::rand({batch, 4, 84, 84});
    target = torch::rand({batch, 6});
  }
  // The mean squared error of rows [begin, end) summed and divided by the whole batch: the chunks' losses
  // add up to the batch mean.
  torch::Tensor loss(std::int64_t begin, std::int64_t end) {
    const torch::Tensor out = net->forward(obs.slice(0, begin, end));
    return (out - target.slice(0, begin, end)).pow(2).sum() / static_cast<double>(obs.size(0));
  }
  std::vector<torch::Tensor> grads() const {
    std::vector<torch::Tensor> g;
    for (const auto& p : net->parameters()) g.push_back(p.grad().clone());
    return g;
  }
};

// The gradients of the problem's loss in `chunks` chunks on `threads` torch threads (the caller's count after).
std::vector<torch::Tensor> chunked(Problem& problem, int threads, int chunks) {
  const int before = torch::get_num_threads();
  torch::set_num_threads(threads);
  const std::int64_t n = problem.obs.size(0);
  compute_chunked_gradients(problem.net->parameters(), chunks,
                            [&](int c) { return problem.loss(n * c / chunks, n * (c + 1) / chunks); });
  torch::set_num_threads(before);
  return problem.grads();
}

TEST(ChunkedGradients, TheChunksAddUpToTheWholeBatchGradient) {
  Problem problem(48);
  problem.net->zero_grad();
  problem.loss(0, 48).backward();
  const std::vector<torch::Tensor> whole = problem.grads();
  const std::vector<torch::Tensor> parts = chunked(problem, 2, 4);
  ASSERT_EQ(whole.size(), parts.size());
  for (std::size_t p = 0; p < whole.size(); ++p) {
    EXPECT_TRUE(torch::allclose(parts[p], whole[p], 1e-4, 1e-6)) << "parameter " << p;
    EXPECT_GT(whole[p].abs().max().item<float>(), 0.0f);
  }
}

TEST(ChunkedGradients, OneChunkIsExactlyThePlainBackwardPass) {
  Problem problem(16);
  problem.net->zero_grad();
  problem.loss(0, 16).backward();
  const std::vector<torch::Tensor> plain = problem.grads();
  const std::vector<torch::Tensor> one = chunked(problem, torch::get_num_threads(), 1);
  for (std::size_t p = 0; p < plain.size(); ++p) EXPECT_TRUE(torch::equal(one[p], plain[p])) << "parameter " << p;
}

TEST(ChunkedGradients, TheSameBitsForAnyThreadCount) {
  Problem problem(40);
  const std::vector<torch::Tensor> one = chunked(problem, 1, 5);
  for (int threads : {2, 3, 5}) {
    const std::vector<torch::Tensor> many = chunked(problem, threads, 5);
    for (std::size_t p = 0; p < one.size(); ++p) {
      EXPECT_TRUE(torch::equal(many[p], one[p])) << threads << " threads, parameter " << p;
    }
  }
}

TEST(ChunkedGradients, TheCallerAndTorchsThreadsKeepTheirThreadCounts) {
  Problem problem(16);
  torch::set_num_threads(2);
  chunked(problem, 2, 4);
  EXPECT_EQ(torch::get_num_threads(), 2);
  at::parallel_for(0, 2, 1, [](std::int64_t, std::int64_t) {
    EXPECT_EQ(torch::get_num_threads(), 2);  // torch's own threads too: each chunk's one thread was undone
  });
}

TEST(ChunkedGradients, AnUnusedParameterGetsZeros) {
  torch::nn::Linear used(3, 2);
  torch::nn::Linear unused(3, 2);
  std::vector<torch::Tensor> params = used->parameters();
  for (const auto& p : unused->parameters()) params.push_back(p);
  const torch::Tensor x = torch::ones({4, 3});
  compute_chunked_gradients(params, 2, [&](int c) { return used->forward(x.slice(0, 2 * c, 2 * c + 2)).sum(); });
  EXPECT_TRUE(torch::equal(used->bias.grad(), torch::full({2}, 4.0f)));  // four rows, each adds 1
  EXPECT_TRUE(torch::equal(unused->weight.grad(), torch::zeros({2, 3})));
  EXPECT_TRUE(torch::equal(unused->bias.grad(), torch::zeros({2})));
}

TEST(ChunkedGradients, AChunksErrorIsRethrownAfterTheOthersEnd) {
  Problem problem(16);
  torch::set_num_threads(2);
  const auto params = problem.net->parameters();
  EXPECT_THROW(compute_chunked_gradients(params, 4,
                                         [&](int c) {
                                           if (c == 2) throw std::runtime_error("chunk 2");
                                           return problem.loss(4 * c, 4 * c + 4);
                                         }),
               std::runtime_error);
  compute_chunked_gradients(params, 4, [&](int c) { return problem.loss(4 * c, 4 * c + 4); });
  EXPECT_TRUE(torch::equal(problem.grads()[0], chunked(problem, 1, 4)[0]));
}

TEST(ChunkedGradients, RefusesNoChunks) {
  torch::nn::Linear net(1, 1);
  EXPECT_THROW(compute_chunked_gradients(net->parameters(), 0, [&](int) { return net->weight.sum(); }),
               std::invalid_argument);
}

}  // namespace
}  // namespace ivrl::networks
