#pragma once
// The environment interface. An Env owns all of its mutable state (no globals, no shared RNG), so two envs
// in two threads never interact, and the same seed and actions give bit-identical observations.

#include <array>
#include <cstdint>

#include "core/span.h"
#include "envs/env_spec.h"

namespace ivrl::envs {

/// Upper bound on K; utilities travel in a fixed array so a step allocates nothing.
inline constexpr int kMaxUtilities = 8;

/// Totals of one finished episode.
struct EpisodeStats {
  double score = 0;        ///< sum of native rewards (the scenario score)
  int length_steps = 0;    ///< agent steps
  int length_tics = 0;     ///< engine tics (steps × frame skip, less at the end)
  int kills = 0;           ///< KILLCOUNT at the end (game envs)
  float health_lost = 0;   ///< damage taken (game envs)
  float ammo_used = 0;     ///< bullets fired (game envs)
  float final_health = 0;  ///< HEALTH at the end (game envs)
  float final_ammo = 0;    ///< AMMO2 at the end (game envs)
  bool died = false;       ///< the episode ended in the player's death
  bool goal = false;       ///< it ended at the scenario's goal (an item that ends it: Deadly Corridor's vest)
};

/// Outcome of one agent step.
struct StepResult {
  float reward = 0;                              ///< native reward of the step
  std::array<float, kMaxUtilities> utilities{};  ///< first spec().num_utilities() entries are valid
  bool terminated = false;                       ///< the episode ended (no bootstrapping past it)
  bool truncated = false;                        ///< the episode was cut by the time limit (bootstrap)
  EpisodeStats episode;                          ///< the finished episode, valid when done()

  bool done() const { return terminated || truncated; }
};

/// A rectangle of an image in pixels: columns [x, x + width), rows [y, y + height).
struct PixelWindow {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

/// Where an env writes one observation: spec().obs_bytes() bytes, floats for vector observations.
using ObsSlot = Span<std::uint8_t>;

class Env {
 public:
  virtual ~Env() = default;
  Env() = default;
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  virtual const EnvSpec& spec() const = 0;
  /// Starts an episode from `seed` and writes its first observation into `obs`.
  virtual void reset(std::uint64_t seed, ObsSlot obs) = 0;
  /// Applies `action` ∈ [0, num_actions) and writes the next observation into `obs`.
  virtual StepResult step(int action, ObsSlot obs) = 0;
  /// Tells a pixel env that its caller reads only `window` of each observation plane (a crop), so the pixels
  /// outside it may hold anything from then on: a renderer may skip them. The pixels inside stay exactly as
  /// they would be. The default ignores the hint.
  virtual void set_read_window(const PixelWindow& window) { static_cast<void>(window); }
  /// Tells an RGB pixel env that its caller reads only the gray of each observation (envs/gray.h of the R, G
  /// and B planes). An env that returns true writes from then on that gray into the first plane and may leave
  /// the other planes as they were; the default returns false and changes nothing.
  virtual bool set_read_gray() { return false; }
};

/// The float view of a vector observation slot.
inline float* obs_values(ObsSlot obs) {
  return reinterpret_cast<float*>(obs.data());
}

}  // namespace ivrl::envs
