#include "envs/game/turret_policy.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "envs/game/buttons.h"
#include "envs/game/geometry.h"
#include "envs/game/monster_class.h"

namespace ivrl::envs::game {

namespace {

/// Aim errors up to this count as on target even against a far, thin monster: a turn held for one agent step
/// of 4 tics at the slow rate already turns ~7°, so a finer error cannot be corrected by turning.
constexpr double kMinAimTolerance = 3.5 * kPi / 180.0;

int action_of(const std::vector<std::string>& buttons, const std::string& button) {
  if (std::find(buttons.begin(), buttons.end(), button) == buttons.end()) {
    throw EnvError(
        fmt::format("the turret policy needs TURN_LEFT, TURN_RIGHT and ATTACK among the buttons; "
                    "{} is missing from [{}]",
                    button, fmt::join(buttons, ", ")));
  }
  return action_for_buttons(buttons, {button});
}

}  // namespace

TurretPolicy::TurretPolicy(const std::vector<std::string>& buttons)
    : turn_left_(action_of(buttons, "TURN_LEFT")),
      turn_right_(action_of(buttons, "TURN_RIGHT")),
      attack_(action_of(buttons, "ATTACK")) {}

int TurretPolicy::action(const Game& game) const {
  const Player& player = game.player();
  const Monster* target = nullptr;
  double target_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < game.monsters().size(); ++i) {
    const Monster& m = game.monsters()[i];
    if (!game.alive(static_cast<int>(i))) continue;
    const double d = distance(player.pos, m.pos);
    if (d < target_distance && game.map().line_of_sight(player.pos, m.pos)) {
      target = &m;
      target_distance = d;
    }
  }
  if (target == nullptr) return turn_left_;
  const double error = wrap_angle(angle_to(player.pos, target->pos) - player.angle);
  const double tolerance =
      std::max(kMinAimTolerance, std::atan2(monster_class(target->kind).radius, std::max(target_distance, 1.0)));
  if (std::abs(error) <= tolerance) return attack_;
  return error > 0 ? turn_left_ : turn_right_;
}

}  // namespace ivrl::envs::game
