#pragma once
// A trained agent rebuilt from a checkpoint for acting only (no envs, no replay buffer): what ivrl-eval
// uses. The checkpoint's own config.yaml says how to build the env and the network.

#include <torch/types.h>

#include <memory>
#include <string>
#include <vector>

#include "agents/acting.h"
#include "agents/train_config.h"
#include "envs/env_spec.h"

namespace ivrl::agents {

class Policy {
 public:
  virtual ~Policy() = default;
  /// Greedy actions (argmax Q, or the most probable action) for obs [N, obs...].
  virtual Acting act(const torch::Tensor& obs) = 0;
};

/// A checkpoint's policy and the config it was trained with.
struct LoadedPolicy {
  TrainConfig config;
  envs::EnvSpec spec;
  std::unique_ptr<Policy> policy;
};

/// Verifies checkpoint `dir`, reads its config and loads its agent onto `device`. Throws CheckpointError.
LoadedPolicy load_policy(const std::string& dir, torch::Device device);

}  // namespace ivrl::agents
