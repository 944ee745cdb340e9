#pragma once
// What a data-parallel world does to an agent's gradients before each optimizer step (the agents call it
// between the backward pass and the clip; agents/distributed.h implements it on c10d). Without one, an agent
// steps on its own gradients.

#include <ATen/core/Tensor.h>

#include <vector>

namespace ivrl::agents {

class GradientReducer {
 public:
  virtual ~GradientReducer() = default;
  /// Replaces every defined gradient of `params` by its mean over the ranks.
  virtual void average_gradients(const std::vector<at::Tensor>& params) = 0;
};

/// True when every defined gradient of `params` is finite. After an average, every rank gets the same answer:
/// a rank whose own loss is finite still learns that another rank's was not (the mean carries its NaN), so
/// the whole world reports the non-finite update at the same step instead of one rank dying alone.
bool gradients_finite(const std::vector<at::Tensor>& params);

}  // namespace ivrl::agents
