#pragma once
// The first-person game as an Env: a scenario, a renderer and the action space of its buttons. One agent
// step holds the action's buttons for `frame_skip` tics and renders only the last one. Utilities follow
// the scenario's definition (the paper's: env_reward/400, ΔHEALTH/100, ΔAMMO2/200, ΔKILLCOUNT).

#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"
#include "envs/game/assets.h"
#include "envs/game/game.h"
#include "envs/game/renderer.h"

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::envs::game {

struct GameEnvConfig {
  int width = 160;                   ///< render width in pixels
  int height = 120;                  ///< render height in pixels
  std::string format = "gray";       ///< gray (1 channel) or rgb (3 planar channels)
  int frame_skip = 4;                ///< tics per agent step; only the last is rendered
  std::vector<std::string> buttons;  ///< overrides the scenario's buttons (empty: the scenario's)
  bool weapon = true;                ///< draw the player's weapon
  bool depth = false;                ///< also fill the renderer's depth buffer (GameEnv::renderer().depth())
  bool labels = false;               ///< also fill the renderer's object-label buffer

  void describe(ConfigSchema& schema);
};

class GameEnv final : public Env {
 public:
  GameEnv(std::shared_ptr<const Scenario> scenario, std::shared_ptr<const Assets> assets, const GameEnvConfig& config);

  const EnvSpec& spec() const override { return spec_; }
  void reset(std::uint64_t seed, ObsSlot obs) override;
  StepResult step(int action, ObsSlot obs) override;
  /// Renders only `window` from now on (Renderer::set_window).
  void set_read_window(const PixelWindow& window) override;
  bool set_read_gray() override;

  const Game& game() const { return game_; }
  Game& mutable_game() { return game_; }
  const Renderer& renderer() const { return renderer_; }
  /// Renders the current view into `obs` (e.g. after a test changed the game).
  void render(ObsSlot obs) { renderer_.render(game_, obs.data()); }

 private:
  double quantity(UtilityQuantity q) const;

  std::shared_ptr<const Scenario> scenario_;
  Game game_;
  Renderer renderer_;
  int frame_skip_;
  std::vector<TicInput> inputs_;  ///< per action
  EnvSpec spec_;
  int steps_ = 0;
  double score_ = 0;
  std::array<double, kMaxUtilities> previous_{};  ///< quantities at the end of the last step
};

/// Renderer options from a GameEnvConfig. Throws EnvError naming the bad value.
RenderOptions render_options(const GameEnvConfig& config);

}  // namespace ivrl::envs::game
