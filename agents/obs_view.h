#pragma once
// Torch views of env observations without copying: a VectorEnv's batch buffer [N, obs...] and a single
// observation, uint8 for pixels and float32 for vectors.

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "envs/env_spec.h"

namespace ivrl::agents {

inline torch::ScalarType obs_dtype(const envs::EnvSpec& spec) {
  return spec.obs_type == envs::ObsType::kPixels ? torch::kUInt8 : torch::kFloat32;
}

/// The batch buffer of `n` observations of `spec` as a tensor [n, obs...] sharing its memory.
inline torch::Tensor batch_view(std::vector<std::uint8_t>& batch, const envs::EnvSpec& spec, int n) {
  std::vector<std::int64_t> shape = {n};
  shape.insert(shape.end(), spec.obs_shape.begin(), spec.obs_shape.end());
  return torch::from_blob(batch.data(), shape, obs_dtype(spec));
}

/// One observation of `spec` at `data` as a tensor [obs...] sharing its memory.
inline torch::Tensor observation_view(const std::uint8_t* data, const envs::EnvSpec& spec) {
  const std::vector<std::int64_t> shape(spec.obs_shape.begin(), spec.obs_shape.end());
  return torch::from_blob(const_cast<std::uint8_t*>(data), shape, obs_dtype(spec));
}

}  // namespace ivrl::agents
