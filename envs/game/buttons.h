#pragma once
// ViZDoom button names and the discrete action space they span: with n buttons there are 2^n actions, and
// action i presses button j when bit (n − 1 − j) of i is set (the first button is the most significant
// bit; action 0 presses nothing).

#include <string>
#include <string_view>
#include <vector>

#include "envs/game/game.h"

namespace ivrl::envs::game {

/// The button names the engine understands.
const std::vector<std::string>& known_buttons();
/// True if `name` is a known button.
bool is_known_button(std::string_view name);
/// The buttons action `action` presses, in order.
std::vector<std::string> buttons_of_action(const std::vector<std::string>& buttons, int action);
/// "TURN_LEFT+ATTACK" (or "NOOP") for action `action`.
std::string action_name(const std::vector<std::string>& buttons, int action);
/// The action that presses exactly `pressed` (each must be in `buttons`); throws EnvError naming the button.
int action_for_buttons(const std::vector<std::string>& buttons, const std::vector<std::string>& pressed);
/// The tic input of every action, indexed by action.
std::vector<TicInput> action_inputs(const std::vector<std::string>& buttons);

}  // namespace ivrl::envs::game
