#include "agents/state_archive.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>
#include <vector>

#include "core/error.h"

namespace ivrl::agents {
namespace {

torch::nn::Sequential net(int hidden) {
  return torch::nn::Sequential(torch::nn::Linear(3, hidden), torch::nn::ReLU(), torch::nn::Linear(hidden, 2),
                               torch::nn::BatchNorm1d(2));
}

// Takes `n` optimizer steps on a fixed regression problem.
void train(torch::nn::Sequential& model, torch::optim::Optimizer& optimizer, int n) {
  const torch::Tensor x = torch::linspace(-1, 1, 24).view({8, 3});
  const torch::Tensor y = torch::linspace(0, 1, 16).view({8, 2});
  for (int i = 0; i < n; ++i) {
    optimizer.zero_grad();
    torch::mse_loss(model->forward(x), y).backward();
    optimizer.step();
  }
}

std::vector<torch::Tensor> state_of(torch::nn::Sequential& model) {
  std::vector<torch::Tensor> out;
  for (const auto& p : model->parameters()) out.push_back(p.detach().clone());
  for (const auto& b : model->buffers()) out.push_back(b.detach().clone());
  return out;
}

void expect_equal(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(torch::equal(a[i], b[i])) << i;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "no error";
}

TEST(StateArchive, ModulesRoundTripParametersAndBuffers) {
  torch::manual_seed(1);
  auto a = net(4);
  auto b = net(4);
  torch::optim::SGD sgd(a->parameters(), 0.1);
  train(a, sgd, 3);  // moves BatchNorm's running stats too
  Archive archive;
  write_module(archive, *a);
  read_module(Archive::from_bytes(archive.to_bytes()), *b);
  expect_equal(state_of(a), state_of(b));
}

TEST(StateArchive, ModulesOfAnotherShapeOrLayoutAreRefused) {
  auto a = net(4);
  Archive archive;
  write_module(archive, *a);
  auto wide = net(5);
  EXPECT_NE(error_of([&] {
              read_module(archive, *wide);
            }).find("the network's '0.weight' has shape [4, 3] in the checkpoint where this run has [5, 3]"),
            std::string::npos);
  Archive extra = archive;
  extra.add_child("9").write("weight", torch::ones({1}));
  auto same = net(4);
  EXPECT_NE(error_of([&] { read_module(extra, *same); }).find("holds 5 entries where this run's has 4"),
            std::string::npos);
  torch::nn::Sequential deeper(torch::nn::Linear(3, 4), torch::nn::ReLU(), torch::nn::Linear(4, 2),
                               torch::nn::BatchNorm1d(2), torch::nn::Linear(2, 2));
  EXPECT_NE(error_of([&] { read_module(archive, *deeper); }).find("the network has no '4'"), std::string::npos);
}

// Restoring an optimizer's state makes the next steps exactly those the original takes.
template <class Optimizer, class Options>
void expect_exact_resume(const Options& options) {
  torch::manual_seed(2);
  auto a = net(4);
  auto b = net(4);
  Optimizer opt_a(a->parameters(), options);
  Optimizer opt_b(b->parameters(), options);
  train(a, opt_a, 5);
  Archive archive;
  write_module(archive.add_child("net"), *a);
  write_optimizer(archive.add_child("opt"), opt_a);
  const Archive back = Archive::from_bytes(archive.to_bytes());
  read_module(back.child("net"), *b);
  read_optimizer(back.child("opt"), opt_b);
  train(a, opt_a, 4);
  train(b, opt_b, 4);
  expect_equal(state_of(a), state_of(b));
}

TEST(StateArchive, AdamResumesExactly) {
  expect_exact_resume<torch::optim::Adam>(torch::optim::AdamOptions(0.01));
  expect_exact_resume<torch::optim::Adam>(torch::optim::AdamOptions(0.01).amsgrad(true));
}

TEST(StateArchive, RmspropResumesExactly) {
  expect_exact_resume<torch::optim::RMSprop>(torch::optim::RMSpropOptions(0.01).alpha(0.9));
  expect_exact_resume<torch::optim::RMSprop>(torch::optim::RMSpropOptions(0.01).momentum(0.5).centered(true));
}

TEST(StateArchive, TheLearningRateIsRestored) {
  auto a = net(4);
  torch::optim::Adam opt(a->parameters(), torch::optim::AdamOptions(0.01));
  opt.param_groups()[0].options().set_lr(0.0025);
  Archive archive;
  write_optimizer(archive, opt);
  torch::optim::Adam fresh(a->parameters(), torch::optim::AdamOptions(0.01));
  read_optimizer(archive, fresh);
  EXPECT_EQ(fresh.param_groups()[0].options().get_lr(), 0.0025);
}

TEST(StateArchive, ForeignOptimizerStatesAreRefusedAndChangeNothing) {
  auto a = net(4);
  torch::optim::Adam adam(a->parameters(), torch::optim::AdamOptions(0.01));
  train(a, adam, 1);
  Archive archive;
  write_optimizer(archive, adam);

  torch::optim::RMSprop rms(a->parameters(), torch::optim::RMSpropOptions(0.01));
  EXPECT_NE(error_of([&] {
              read_optimizer(archive, rms);
            }).find("the checkpoint's optimizer state is Adam's where this run uses RMSprop"),
            std::string::npos);
  EXPECT_TRUE(rms.state().empty());

  auto wide = net(5);
  torch::optim::Adam other(wide->parameters(), torch::optim::AdamOptions(0.01));
  EXPECT_NE(error_of([&] {
              read_optimizer(archive, other);
            }).find("the optimizer's exp_avg of parameter 0 has shape [4, 3] where the parameter has [5, 3]"),
            std::string::npos);
  EXPECT_TRUE(other.state().empty());

  torch::optim::Adam amsgrad(a->parameters(), torch::optim::AdamOptions(0.01).amsgrad(true));
  EXPECT_NE(error_of([&] { read_optimizer(archive, amsgrad); }).find("lacks 'max_exp_avg_sq'"), std::string::npos);

  torch::optim::Adam fewer(a->ptr(0)->parameters(), torch::optim::AdamOptions(0.01));
  EXPECT_NE(error_of([&] { read_optimizer(archive, fewer); }).find("parameters this run does not have"),
            std::string::npos);
}

TEST(StateArchive, ScalarsVectorsAndRngsRoundTrip) {
  Archive archive;
  put_int(archive, "i", -5);
  put_doubles(archive, "d", {0.5, 1e300});
  put_ints(archive, "v", {});
  Rng rng(9);
  rng.next_u64();
  put_rng(archive, "rng", rng);
  const Archive back = Archive::from_bytes(archive.to_bytes());
  EXPECT_EQ(get_int(back, "i"), -5);
  EXPECT_EQ(get_doubles(back, "d"), (std::vector<double>{0.5, 1e300}));
  EXPECT_TRUE(get_ints(back, "v").empty());
  Rng restored(0);
  get_rng(back, "rng", restored);
  EXPECT_EQ(restored.next_u64(), rng.next_u64());
  EXPECT_NE(error_of([&] { get_ints(back, "i"); }).find("checkpoint's 'i' has the wrong type"), std::string::npos);
  EXPECT_NE(error_of([&] { get_int(back, "d"); }).find("has the wrong type"), std::string::npos);
}

TEST(StateArchive, AnAllZeroRngStateIsRefusedAndChangesNothing) {
  // xoshiro256** draws 0 forever from it: Rng::below's rejection loop would never end (a resume that hangs).
  Archive archive;
  put_tensor(archive, "rng", torch::zeros({4}, torch::kInt64));
  Rng rng(9);
  const Rng before = rng;
  EXPECT_NE(error_of([&] {
              get_rng(archive, "rng", rng);
            }).find("checkpoint's 'rng' is an all-zero RNG state, which no run writes"),
            std::string::npos);
  EXPECT_EQ(rng.state(), before.state());
}

}  // namespace
}  // namespace ivrl::agents
