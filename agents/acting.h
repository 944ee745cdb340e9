#pragma once
// What an agent chose for a batch of N observations: the actions and the needs weights that go with them.
// One struct for the DQN agent, the Algorithm interface and the policies loaded from checkpoints.

#include <torch/types.h>

#include <vector>

namespace ivrl::agents {

struct Acting {
  std::vector<int> actions;  ///< [N]
  torch::Tensor weights;     ///< [N, K] float32 on the CPU: the needs weights acted with (fixed for the baselines);
                             ///< read-only (the DQN family's is an inference tensor: clone it to modify it)
};

}  // namespace ivrl::agents
