#include "agents/running_moments.h"

#include <torch/torch.h>

#include <stdexcept>

#include "agents/archive.h"
#include "agents/state_archive.h"

namespace ivrl::agents {

RunningMoments::RunningMoments(std::vector<std::int64_t> shape, double forget)
    : mean_(torch::zeros(shape, torch::kFloat64)), var_(torch::ones(shape, torch::kFloat64)), forget_(forget) {
  if (!(forget >= 0 && forget < 1)) throw std::invalid_argument("RunningMoments: forget must be in [0, 1)");
}

void RunningMoments::update(const torch::Tensor& batch) {
  const std::int64_t rows = batch.size(0);
  if (rows == 0) return;
  // The batch's own moments in its precision (one pass), merged in double precision.
  const auto [var32, mean32] = torch::var_mean(batch.detach(), 0, /*unbiased=*/false);
  const torch::Tensor batch_mean = mean32.to(torch::kCPU, torch::kFloat64);
  const torch::Tensor batch_var = var32.to(torch::kCPU, torch::kFloat64);
  if (count_ == 0) {
    mean_ = batch_mean;
    var_ = batch_var;
    count_ = static_cast<double>(rows);
    return;
  }
  count_ *= 1.0 - forget_;
  const double n = static_cast<double>(rows);
  const double total = count_ + n;
  const torch::Tensor delta = batch_mean - mean_;
  // M2 = M2_a + M2_b + δ²·n_a·n_b/n
  const torch::Tensor m2 = var_ * count_ + batch_var * n + delta.pow(2) * (count_ * n / total);
  mean_ = mean_ + delta * (n / total);
  var_ = m2 / total;
  count_ = total;
}

void RunningMoments::save(Archive& archive) const {
  put_tensor(archive, "mean", mean_);
  put_tensor(archive, "var", var_);
  put_doubles(archive, "count", {count_});
}

void RunningMoments::load(const Archive& archive) {
  get_tensor(archive, "mean", mean_);
  get_tensor(archive, "var", var_);
  const std::vector<double> count = get_doubles(archive, "count");
  count_ = count.empty() ? 0 : count[0];
}

}  // namespace ivrl::agents
