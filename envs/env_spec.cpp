#include "envs/env_spec.h"

namespace ivrl::envs {

std::size_t EnvSpec::obs_elements() const {
  std::size_t count = obs_shape.empty() ? 0 : 1;
  for (int dim : obs_shape) count *= static_cast<std::size_t>(dim);
  return count;
}

int EnvSpec::frame_channels() const {
  if (obs_type != ObsType::kPixels || obs_shape.empty()) return 0;
  return obs_shape[0] / frame_stack;
}

std::vector<std::string> EnvSpec::utility_names() const {
  std::vector<std::string> names;
  names.reserve(utilities.size());
  for (const UtilitySpec& utility : utilities) names.push_back(utility.name);
  return names;
}

}  // namespace ivrl::envs
