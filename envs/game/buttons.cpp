#include "envs/game/buttons.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"

namespace ivrl::envs::game {

const std::vector<std::string>& known_buttons() {
  static const std::vector<std::string> kButtons = {"ATTACK",     "TURN_LEFT",    "TURN_RIGHT",   "MOVE_LEFT",
                                                    "MOVE_RIGHT", "MOVE_FORWARD", "MOVE_BACKWARD"};
  return kButtons;
}

bool is_known_button(std::string_view name) {
  const auto& buttons = known_buttons();
  return std::find(buttons.begin(), buttons.end(), name) != buttons.end();
}

namespace {
bool pressed(int num_buttons, int action, int button) {
  return ((action >> (num_buttons - 1 - button)) & 1) != 0;
}
}  // namespace

std::vector<std::string> buttons_of_action(const std::vector<std::string>& buttons, int action) {
  std::vector<std::string> out;
  const int n = static_cast<int>(buttons.size());
  for (int j = 0; j < n; ++j) {
    if (pressed(n, action, j)) out.push_back(buttons[static_cast<std::size_t>(j)]);
  }
  return out;
}

std::string action_name(const std::vector<std::string>& buttons, int action) {
  const std::vector<std::string> names = buttons_of_action(buttons, action);
  return names.empty() ? "NOOP" : fmt::format("{}", fmt::join(names, "+"));
}

int action_for_buttons(const std::vector<std::string>& buttons, const std::vector<std::string>& wanted) {
  int action = 0;
  const int n = static_cast<int>(buttons.size());
  for (const std::string& name : wanted) {
    const auto it = std::find(buttons.begin(), buttons.end(), name);
    if (it == buttons.end()) {
      throw EnvError(fmt::format("button '{}' is not in this env's button list ({}); add it with --buttons", name,
                                 fmt::join(buttons, ", ")));
    }
    action |= 1 << (n - 1 - static_cast<int>(it - buttons.begin()));
  }
  return action;
}

std::vector<TicInput> action_inputs(const std::vector<std::string>& buttons) {
  const int n = static_cast<int>(buttons.size());
  std::vector<TicInput> inputs(static_cast<std::size_t>(1) << n);
  for (int action = 0; action < (1 << n); ++action) {
    TicInput& in = inputs[static_cast<std::size_t>(action)];
    for (int j = 0; j < n; ++j) {
      if (!pressed(n, action, j)) continue;
      const std::string& b = buttons[static_cast<std::size_t>(j)];
      in.attack |= b == "ATTACK";
      in.turn_left |= b == "TURN_LEFT";
      in.turn_right |= b == "TURN_RIGHT";
      in.move_left |= b == "MOVE_LEFT";
      in.move_right |= b == "MOVE_RIGHT";
      in.move_forward |= b == "MOVE_FORWARD";
      in.move_backward |= b == "MOVE_BACKWARD";
    }
  }
  return inputs;
}

}  // namespace ivrl::envs::game
