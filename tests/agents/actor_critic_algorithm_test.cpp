// The actor-critic algorithm's checkpoint contract: what it saves is what it needs to load, and a checkpoint
// that lacks a part the config asks for is refused, naming the part (ivrl-train adds the fix: a new --run-dir).

#include "agents/actor_critic_algorithm.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

#include "agents/archive.h"
#include "agents/train_config.h"
#include "core/error.h"
#include "envs/cartpole.h"
#include "networks/device.h"

namespace ivrl::agents {
namespace {

TrainConfig small_ppo(double novelty) {
  TrainConfig config;
  config.algo = "ppo";
  config.env.name = "cartpole";
  config.num_envs = 2;
  config.ac.n_steps = 8;
  config.ac.mlp_hidden = {8};
  config.ac.hidden = 0;
  config.ac.novelty = novelty;
  config.apply_algorithm();
  return config;
}

Archive saved(double novelty) {
  const envs::CartPole probe;
  ActorCriticAlgorithm algorithm(small_ppo(novelty), probe.spec(), 2, torch::kCPU);
  Archive archive;
  algorithm.save(archive);
  return archive;
}

TEST(ActorCriticAlgorithm, SavesTheNoveltyStateOnlyWhenTheBonusIsOn) {
  networks::configure_torch(1);
  EXPECT_FALSE(saved(0.0).has_child("novelty"));
  EXPECT_TRUE(saved(0.5).has_child("novelty"));
}

TEST(ActorCriticAlgorithm, RefusesACheckpointWithoutTheNoveltyStateTheConfigAsksFor) {
  networks::configure_torch(1);
  const envs::CartPole probe;
  const Archive archive = saved(0.0);
  ActorCriticAlgorithm with_bonus(small_ppo(0.5), probe.spec(), 2, torch::kCPU);
  try {
    with_bonus.load(archive, torch::zeros({2, 4}), 0);
    FAIL() << "loaded a checkpoint without the novelty state";
  } catch (const CheckpointError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("checkpoint has no 'novelty'"), std::string::npos) << message;  // names the part
  }
  // The same checkpoint loads into the config that wrote it.
  ActorCriticAlgorithm without(small_ppo(0.0), probe.spec(), 2, torch::kCPU);
  EXPECT_NO_THROW(without.load(archive, torch::zeros({2, 4}), 0));
}

}  // namespace
}  // namespace ivrl::agents
