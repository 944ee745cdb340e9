#pragma once
// Running mean and variance of a stream of tensors, elementwise, merged batch by batch (Chan et al.'s
// parallel form of Welford's update): after batches x_1..x_m of shape [B_i, shape...] it holds the mean
// and the population variance over all ΣB_i rows, as one pass over their concatenation would (or, with
// forgetting, over the rows weighted by how recent their batch is).

#include <torch/types.h>

#include <cstdint>
#include <vector>

namespace ivrl::agents {

class Archive;

class RunningMoments {
 public:
  /// Moments of elements shaped `shape` ({} for scalars), in double precision on the CPU. With `forget` in
  /// (0, 1) each update first discounts the rows merged so far by 1 − forget (exponential forgetting: the
  /// moments follow a drifting stream); 0 keeps every row's full weight.
  explicit RunningMoments(std::vector<std::int64_t> shape, double forget = 0);

  /// Merges `batch` [B, shape...] (a float type, any device) into the moments; an empty batch is a no-op.
  void update(const torch::Tensor& batch);
  const torch::Tensor& mean() const { return mean_; }  ///< [shape...] (0 before any update)
  const torch::Tensor& var() const { return var_; }    ///< [shape...] population variance (1 before any update)
  double count() const { return count_; }              ///< the rows' total weight

  void save(Archive& archive) const;
  /// Restores what save() wrote; throws CheckpointError when the saved shape differs.
  void load(const Archive& archive);

 private:
  torch::Tensor mean_, var_;
  double count_ = 0;
  double forget_ = 0;
};

}  // namespace ivrl::agents
