// One short training run of every algorithm (the actor-critics also with a GRU), with at least one update, and a greedy
// evaluation, on the CPU and (the *_CUDA variant, skipped without a GPU) on a CUDA device: the path that caught issue
// 12's bug 1, where the DQN family fed CPU replay batches to a CUDA network.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>
#include <utility>
#include <vector>

#include "agents/train_config.h"
#include "agents/training_loop.h"
#include "envs/cartpole.h"
#include "networks/device.h"

namespace ivrl::agents {
namespace {

TrainConfig tiny(const std::string& algo) {
  TrainConfig config;
  config.algo = algo;
  config.env.name = "cartpole";
  config.num_envs = 2;
  config.steps = 64;
  config.log_interval = 1000;
  config.dqn.learning_starts = 16;
  config.dqn.batch_size = 8;
  config.dqn.buffer_size = 256;
  config.dqn.mlp_hidden = {8};
  config.dqn.hidden = 0;
  config.ac.n_steps = 8;
  config.ac.minibatches = 2;
  config.ac.epochs = 2;
  config.ac.mlp_hidden = {8};
  config.ac.hidden = 0;
  config.apply_algorithm();
  return config;
}

std::vector<torch::Tensor> parameters_of(torch::nn::Module& module) {
  std::vector<torch::Tensor> out;
  for (const auto& p : module.parameters()) out.push_back(p.detach().cpu().clone());
  return out;
}

void trains_and_evaluates_every_algorithm(torch::Device device) {
  networks::configure_torch(1);
  const envs::CartPole probe;
  for (const std::string& algo : algorithm_names()) {
    // The actor-critics also recurrent (ac.gru) and with the novelty bonus (ac.novelty).
    for (const auto& [gru, novelty] : std::vector<std::pair<std::int64_t, double>>{{0, 0.0}, {8, 0.0}, {0, 0.5}}) {
      if ((gru > 0 || novelty > 0) && is_dqn_family(algo)) continue;
      SCOPED_TRACE(algo + " gru " + std::to_string(gru) + " novelty " + std::to_string(novelty));
      TrainConfig config = tiny(algo);
      config.ac.gru = gru;
      config.ac.novelty = novelty;
      const std::unique_ptr<TrainingLoop> loop = make_training_loop(config, probe.spec(), device);
      EXPECT_EQ(loop->network().parameters().front().device().type(), device.type());
      const std::vector<torch::Tensor> before = parameters_of(loop->network());
      EXPECT_EQ(loop->run(LoopHooks{}).steps, 64);
      const std::vector<torch::Tensor> after = parameters_of(loop->network());
      bool changed = false;
      for (std::size_t i = 0; i < before.size(); ++i) changed = changed || !torch::equal(before[i], after[i]);
      EXPECT_TRUE(changed) << "no update moved the network";
      EXPECT_EQ(loop->evaluate(2, 3).size(), 2U);
    }
  }
}

TEST(TrainingOnDevice, EveryAlgorithmTrainsAndEvaluatesOnTheCpu) {
  trains_and_evaluates_every_algorithm(torch::kCPU);
}

TEST(TrainingOnDevice, EveryAlgorithmTrainsAndEvaluatesOnCuda_CUDA) {
  trains_and_evaluates_every_algorithm(torch::Device(torch::kCUDA, 0));
}

}  // namespace
}  // namespace ivrl::agents
