#include "agents/algorithm.h"

#include <torch/nn/module.h>

#include "agents/actor_critic_algorithm.h"
#include "agents/dqn_algorithm.h"
#include "agents/train_config.h"

namespace ivrl::agents {

std::vector<torch::Tensor> Algorithm::replicated_tensors() {
  std::vector<torch::Tensor> tensors = network().parameters();
  for (const torch::Tensor& b : network().buffers()) tensors.push_back(b);
  return tensors;
}

std::unique_ptr<Algorithm> make_algorithm(const TrainConfig& config, const envs::EnvSpec& spec, int num_envs,
                                          torch::Device device) {
  if (is_dqn_family(config.algo)) return std::make_unique<DqnAlgorithm>(config, spec, num_envs, device);
  return std::make_unique<ActorCriticAlgorithm>(config, spec, num_envs, device);
}

}  // namespace ivrl::agents
