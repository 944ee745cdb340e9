#pragma once
// What an environment produces and accepts. Networks, buffers and tools are built from an EnvSpec; no
// observation size or action count is written anywhere else.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ivrl::envs {

/// Observation layout: uint8 pixels [C, H, W] or a float vector [D].
enum class ObsType { kPixels, kVector };

/// One component of the utility vector an env returns each step.
struct UtilitySpec {
  std::string name;   ///< e.g. "env_reward", "health", "alive"
  float scale = 1.F;  ///< raw quantity is divided by this (e.g. ΔHEALTH / 100)
  std::string doc;    ///< one line: what the utility measures
};

struct EnvSpec {
  std::string name;                       ///< env or scenario name
  ObsType obs_type = ObsType::kVector;    ///< pixels (uint8) or vector (float)
  std::vector<int> obs_shape;             ///< [C, H, W] for pixels, [D] for vectors
  int num_actions = 0;                    ///< discrete actions, indices [0, num_actions)
  std::vector<std::string> action_names;  ///< one per action, for logs and videos
  std::vector<std::string> buttons;       ///< buttons the actions combine (empty for non-game envs)
  std::vector<UtilitySpec> utilities;     ///< K ≥ 1 utilities, in the order of StepResult::utilities
  int frame_skip = 1;                     ///< tics advanced per agent step
  int max_episode_tics = 0;               ///< tics before truncation (0: none)
  int frame_stack = 1;                    ///< frames stacked along obs_shape[0], oldest first (1: none)

  /// Channels of one frame of a pixel observation (obs_shape[0] / frame_stack); 0 for vectors.
  int frame_channels() const;
  /// Number of observation elements (C·H·W or D).
  std::size_t obs_elements() const;
  /// Bytes one observation occupies (1 per pixel, 4 per float).
  std::size_t obs_bytes() const { return obs_elements() * (obs_type == ObsType::kPixels ? 1 : sizeof(float)); }
  /// K, the number of utilities.
  int num_utilities() const { return static_cast<int>(utilities.size()); }
  /// Utility names in order.
  std::vector<std::string> utility_names() const;
};

}  // namespace ivrl::envs
