#include "envs/game/game_env.h"

#include <fmt/format.h>

#include "core/config.h"
#include "core/error.h"
#include "envs/game/buttons.h"

namespace ivrl::envs::game {

void GameEnvConfig::describe(ConfigSchema& schema) {
  schema.add("width", &width, "render width in pixels").min(8).max(4096);
  schema.add("height", &height, "render height in pixels").min(8).max(4096);
  schema.add("format", &format, "gray (1 channel) or rgb (3 planar channels)").choices({"gray", "rgb"});
  schema.add("frame_skip", &frame_skip, "tics per agent step; only the last is rendered").min(1).max(1000);
  schema.add("buttons", &buttons, "buttons spanning the action space (empty: the scenario's)").choices(known_buttons());
  schema.add("weapon", &weapon, "draw the player's weapon and muzzle flash");
  schema.add("depth", &depth, "also render a per-pixel depth buffer");
  schema.add("labels", &labels, "also render a per-pixel object-label buffer");
}

RenderOptions render_options(const GameEnvConfig& config) {
  RenderOptions options;
  options.width = config.width;
  options.height = config.height;
  if (config.format != "gray" && config.format != "rgb") {
    throw EnvError(fmt::format("format '{}' is unknown; choose gray or rgb", config.format));
  }
  options.format = config.format == "rgb" ? PixelFormat::kRgb24 : PixelFormat::kGray8;
  options.weapon = config.weapon;
  options.depth = config.depth;
  options.labels = config.labels;
  return options;
}

GameEnv::GameEnv(std::shared_ptr<const Scenario> scenario, std::shared_ptr<const Assets> assets,
                 const GameEnvConfig& config)
    : scenario_(scenario),
      game_(scenario),
      renderer_(std::move(assets), render_options(config)),
      frame_skip_(config.frame_skip) {
  const std::vector<std::string>& buttons = config.buttons.empty() ? scenario_->buttons : config.buttons;
  if (buttons.size() > 8) throw EnvError(fmt::format("{} buttons given; at most 8 are supported", buttons.size()));
  for (std::size_t i = 0; i < buttons.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (buttons[i] == buttons[j]) throw EnvError(fmt::format("button '{}' is listed twice", buttons[i]));
    }
  }
  inputs_ = action_inputs(buttons);
  spec_.name = scenario_->name;
  spec_.obs_type = ObsType::kPixels;
  spec_.obs_shape = {renderer_.channels(), config.height, config.width};
  spec_.num_actions = static_cast<int>(inputs_.size());
  for (int a = 0; a < spec_.num_actions; ++a) spec_.action_names.push_back(action_name(buttons, a));
  spec_.buttons = buttons;
  for (const UtilityDef& u : scenario_->utilities) {
    spec_.utilities.push_back({u.name, static_cast<float>(u.scale), u.doc});
  }
  spec_.frame_skip = frame_skip_;
  spec_.max_episode_tics = scenario_->episode_timeout;
}

double GameEnv::quantity(UtilityQuantity q) const {
  const Player& p = game_.player();
  switch (q) {
    case UtilityQuantity::kHealth:
      return p.health;
    case UtilityQuantity::kAmmo:
      return p.ammo;
    case UtilityQuantity::kKills:
      return game_.kills();
    case UtilityQuantity::kArmor:
      return p.armor;
    case UtilityQuantity::kReward:
      return 0;  // the step reward itself, not a running quantity
  }
  return 0;
}

void GameEnv::reset(std::uint64_t seed, ObsSlot obs) {
  game_.reset(seed);
  steps_ = 0;
  score_ = 0;
  for (std::size_t k = 0; k < scenario_->utilities.size(); ++k)
    previous_[k] = quantity(scenario_->utilities[k].quantity);
  renderer_.render(game_, obs.data());
}

void GameEnv::set_read_window(const PixelWindow& window) {
  renderer_.set_window(window.x, window.y, window.x + window.width, window.y + window.height);
}

bool GameEnv::set_read_gray() {
  if (renderer_.channels() != 3) return false;
  renderer_.set_gray_of_rgb();
  return true;
}

StepResult GameEnv::step(int action, ObsSlot obs) {
  const TicInput& input = inputs_[static_cast<std::size_t>(action)];
  const double reward_before = game_.scenario_reward();
  int tics = 0;
  for (; tics < frame_skip_ && !game_.episode_over(); ++tics) game_.tick(input);
  const Player& player = game_.player();
  const RewardRules& rules = scenario_->rewards;
  StepResult result;
  // ViZDoom's reward: Δ(scenario reward) + living reward per tic − the death penalty on death.
  const double reward =
      game_.scenario_reward() - reward_before + rules.living_reward * tics - (player.dead ? rules.death_penalty : 0.0);
  result.reward = static_cast<float>(reward);
  for (std::size_t k = 0; k < scenario_->utilities.size(); ++k) {
    const UtilityDef& def = scenario_->utilities[k];
    double value = 0;
    if (def.quantity == UtilityQuantity::kReward) {
      value = reward;
    } else {
      const double now = quantity(def.quantity);
      value = now - previous_[k];
      previous_[k] = now;
    }
    result.utilities[k] = static_cast<float>(value / def.scale);
  }
  ++steps_;
  score_ += reward;
  result.terminated = player.dead || game_.goal_reached();
  result.truncated = !result.terminated && game_.timed_out();
  if (result.done()) {
    EpisodeStats& stats = result.episode;
    stats.score = score_;
    stats.length_steps = steps_;
    stats.length_tics = game_.tic();
    stats.kills = game_.kills();
    stats.health_lost = static_cast<float>(player.damage_taken);
    stats.ammo_used = static_cast<float>(player.shots_fired);
    stats.final_health = static_cast<float>(player.health);
    stats.final_ammo = static_cast<float>(player.ammo);
    stats.died = player.dead;
    stats.goal = game_.goal_reached();
  }
  renderer_.render(game_, obs.data());
  return result;
}

}  // namespace ivrl::envs::game
