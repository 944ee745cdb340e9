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
  torch::Tensor needs;       ///< [N, K] the needs network's W(s), what a run logs; undefined: the same as weights
                             ///< (IV-DQN's exploration acts with random weights instead)

  /// The weights a run logs as the agent's needs: `needs` when set, else `weights`.
  const torch::Tensor& logged_needs() const { return needs.defined() ? needs : weights; }
};

}  // namespace ivrl::agents
