#pragma once
// The DQN family's value network behind one interface: Q(s, ·) and, for IV-DQN, the needs W(s) that weigh
// its utility head. make_value_network() builds the plain, dueling or innate network (networks/q_network.h)
// from one set of options, so an agent holds one online and one target network, never a null member.

#include <torch/types.h>

#include <cstdint>
#include <memory>

#include "networks/encoder.h"

namespace torch::nn {
class Module;
}

namespace ivrl::networks {

struct ValueNetworkOptions {
  EncoderOptions encoder;
  std::int64_t num_actions = 0;
  std::int64_t num_utilities = 0;  ///< K, for the needs and utility heads (innate only)
  std::int64_t hidden = 512;       ///< head hidden size (0: linear heads; innate heads need > 0)
  bool dueling = false;            ///< V + A − mean A
  bool innate = false;             ///< IV-DQN: Q = Σ_k W_k(s) · U_{a,k}(s)
};

struct ValueOutput {
  torch::Tensor q;        ///< [B, A]
  torch::Tensor weights;  ///< [B, K]: the needs W(s) (innate), else undefined
};

class ValueNetwork {
 public:
  virtual ~ValueNetwork() = default;
  /// obs [B, obs...] → Q and (innate) W.
  virtual ValueOutput forward(const torch::Tensor& obs) = 0;
  /// The module holding the parameters (optimizer, checkpoints, device moves).
  virtual torch::nn::Module& module() = 0;
  /// A deep copy with the same parameters on the same device (a target network).
  virtual std::unique_ptr<ValueNetwork> clone() const = 0;
};

/// The network `options` describe, on the CPU.
std::unique_ptr<ValueNetwork> make_value_network(const ValueNetworkOptions& options);

}  // namespace ivrl::networks
