#pragma once
// Output heads on encoder features: Q-values, the dueling combination, the needs weights (a softmax over
// the K utilities) and the per-action utility values (A × K).

#include <torch/nn/cloneable.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/pimpl.h>

#include <cstdint>

namespace ivrl::networks {

struct HeadOptions {
  std::int64_t in = 0;        ///< feature size
  std::int64_t hidden = 512;  ///< hidden layer (0: a single linear layer)
  std::int64_t out = 0;       ///< outputs (actions, utilities, ...)
};

/// Linear(in, hidden) ReLU Linear(hidden, out), or Linear(in, out) when hidden is 0.
torch::nn::Sequential mlp_head(const HeadOptions& options);

/// Q-values: features [B, F] → [B, A].
class QHeadImpl : public torch::nn::Cloneable<QHeadImpl> {
 public:
  explicit QHeadImpl(HeadOptions options);
  void reset() override;
  torch::Tensor forward(const torch::Tensor& features);
  HeadOptions options;

 private:
  torch::nn::Sequential net_{nullptr};
};
TORCH_MODULE(QHead);

/// Dueling Q-values: V(s) + A(s, a) − mean_a A(s, a), the mean per sample. features [B, F] → [B, A].
class DuelingHeadImpl : public torch::nn::Cloneable<DuelingHeadImpl> {
 public:
  explicit DuelingHeadImpl(HeadOptions options);
  void reset() override;
  torch::Tensor forward(const torch::Tensor& features);
  HeadOptions options;

 private:
  torch::nn::Sequential value_{nullptr};
  torch::nn::Sequential advantage_{nullptr};
};
TORCH_MODULE(DuelingHead);

/// Needs weights W(s) on the simplex: features [B, F] → softmax [B, K].
class NeedsHeadImpl : public torch::nn::Cloneable<NeedsHeadImpl> {
 public:
  explicit NeedsHeadImpl(HeadOptions options);
  void reset() override;
  torch::Tensor forward(const torch::Tensor& features);
  HeadOptions options;

 private:
  torch::nn::Sequential net_{nullptr};
};
TORCH_MODULE(NeedsHead);

/// Utility values U(s, a, k): features [B, F] → [B, A, K]; options.out is A·K.
class UtilityHeadImpl : public torch::nn::Cloneable<UtilityHeadImpl> {
 public:
  UtilityHeadImpl(HeadOptions options, std::int64_t num_actions, std::int64_t num_utilities);
  void reset() override;
  torch::Tensor forward(const torch::Tensor& features);
  HeadOptions options;
  std::int64_t num_actions;
  std::int64_t num_utilities;

 private:
  torch::nn::Sequential net_{nullptr};
};
TORCH_MODULE(UtilityHead);

}  // namespace ivrl::networks
