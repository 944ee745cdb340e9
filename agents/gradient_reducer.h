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

/// True when every defined gradient of `params` is finite.
bool gradients_finite(const std::vector<at::Tensor>& params);

/// Averages the gradients of `params` through `reducer` (null: a single process, nothing to do) and says
/// whether the world's update is finite. After the average every rank gets the same answer: a rank whose own
/// loss is finite still learns that another rank's was not (the mean carries its NaN), so the whole world
/// reports the non-finite update at the same step instead of one rank dying alone.
inline bool average_gradients_finite(GradientReducer* reducer, const std::vector<at::Tensor>& params) {
  if (reducer == nullptr) return true;  // a single process judges its own loss
  reducer->average_gradients(params);
  return gradients_finite(params);
}

}  // namespace ivrl::agents
