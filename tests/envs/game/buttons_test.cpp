#include "envs/game/buttons.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace ivrl::envs::game {
namespace {

const std::vector<std::string> kDtc = {"TURN_LEFT", "TURN_RIGHT", "ATTACK"};

TEST(Buttons, FirstButtonIsTheMostSignificantBit) {
  const std::vector<TicInput> inputs = action_inputs(kDtc);
  ASSERT_EQ(inputs.size(), 8U);
  EXPECT_FALSE(inputs[0].attack || inputs[0].turn_left || inputs[0].turn_right);
  EXPECT_TRUE(inputs[1].attack && !inputs[1].turn_left && !inputs[1].turn_right);
  EXPECT_TRUE(inputs[4].turn_left && !inputs[4].attack);
  EXPECT_TRUE(inputs[6].turn_left && inputs[6].turn_right && !inputs[6].attack);
  EXPECT_EQ(action_name(kDtc, 5), "TURN_LEFT+ATTACK");
  EXPECT_EQ(action_name(kDtc, 0), "NOOP");
}

TEST(Buttons, ActionForButtonsInvertsTheEncoding) {
  EXPECT_EQ(action_for_buttons(kDtc, {"TURN_LEFT", "ATTACK"}), 5);
  EXPECT_EQ(action_for_buttons(kDtc, {}), 0);
  EXPECT_THROW(action_for_buttons(kDtc, {"MOVE_LEFT"}), EnvError);
}

}  // namespace
}  // namespace ivrl::envs::game
