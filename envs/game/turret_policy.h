#pragma once
// A scripted reference policy for the game scenarios that reads the game's state (it sees through nothing:
// only monsters in the player's line of sight count): turn towards the nearest visible monster, fire once the
// aim is within the monster's width, and turn left to scan when none is visible. It never moves. A measure
// of what turning and shooting alone can score on a scenario (ivrl-rollout --policy turret), not an agent.

#include <string>
#include <vector>

#include "envs/game/game.h"

namespace ivrl::envs::game {

class TurretPolicy {
 public:
  /// For the action space `buttons`; throws EnvError unless TURN_LEFT, TURN_RIGHT and ATTACK are among them.
  explicit TurretPolicy(const std::vector<std::string>& buttons);

  /// The action for the game's current state.
  int action(const Game& game) const;

 private:
  int turn_left_;
  int turn_right_;
  int attack_;
};

}  // namespace ivrl::envs::game
