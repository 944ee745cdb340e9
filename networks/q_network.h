#pragma once
// Value networks of the DQN family. QNetwork: encoder + Q or dueling head. IvQNetwork (IV-DQN): a shared
// encoder, a needs head W(s) ∈ Δ^K and a utility head U(s) ∈ R^{A×K}; Q(s, a) = Σ_k W_k(s) · U_{a,k}(s).

#include <torch/nn/cloneable.h>
#include <torch/nn/pimpl.h>

#include <cstdint>

#include "networks/encoder.h"
#include "networks/heads.h"

namespace ivrl::networks {

struct QNetworkOptions {
  EncoderOptions encoder;
  std::int64_t num_actions = 0;
  std::int64_t hidden = 512;  ///< head hidden size (0: linear heads)
  bool dueling = false;       ///< V + A − mean A instead of a plain Q head
};

struct QOutput {
  torch::Tensor q;  ///< [B, A]
};

class QNetworkImpl : public torch::nn::Cloneable<QNetworkImpl> {
 public:
  explicit QNetworkImpl(QNetworkOptions options);
  void reset() override;
  /// obs [B, obs...] → Q [B, A]
  QOutput forward(const torch::Tensor& obs);
  void pretty_print(std::ostream& stream) const override;
  QNetworkOptions options;

 private:
  Encoder encoder_{nullptr};
  QHead q_head_{nullptr};
  DuelingHead dueling_head_{nullptr};
};
TORCH_MODULE(QNetwork);

struct IvQNetworkOptions {
  EncoderOptions encoder;
  std::int64_t num_actions = 0;
  std::int64_t num_utilities = 0;
  std::int64_t hidden = 512;  ///< hidden size of the needs and utility heads
};

struct IvQOutput {
  torch::Tensor q;          ///< [B, A]: Σ_k W_k · U_{a,k}
  torch::Tensor weights;    ///< [B, K]: the needs W(s), rows sum to 1
  torch::Tensor utilities;  ///< [B, A, K]: U(s, a, k)
};

class IvQNetworkImpl : public torch::nn::Cloneable<IvQNetworkImpl> {
 public:
  explicit IvQNetworkImpl(IvQNetworkOptions options);
  void reset() override;
  /// obs [B, obs...] → Q [B, A], W [B, K], U [B, A, K]
  IvQOutput forward(const torch::Tensor& obs);
  void pretty_print(std::ostream& stream) const override;
  IvQNetworkOptions options;

 private:
  Encoder encoder_{nullptr};
  NeedsHead needs_{nullptr};
  UtilityHead utility_{nullptr};
};
TORCH_MODULE(IvQNetwork);

}  // namespace ivrl::networks
