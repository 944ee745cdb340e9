// Learning tests: A2C, PPO, IV-A2C and IV-PPO, each with its shipped CartPole preset, must reach a mean
// greedy return of at least 195 over 20 episodes within the preset's budget (evaluated every 10000 steps) for
// at least 2 of 3 seeds; the IV variants' needs weights must move (see learning_probe.h for why k of n).

#include "tests/agents/learning_probe.h"

namespace ivrl::agents {
namespace {

using testing::LearningTarget;

LearningTarget ac_target() {
  return testing::two_of_three_seeds(10000);
}

void expect_needs_learned(const std::vector<testing::SeedOutcome>& outcomes) {
  for (const testing::SeedOutcome& outcome : outcomes) {
    ASSERT_EQ(outcome.needs_first.size(), 3U);
    // The weights acted with are learned, not stuck at their near-uniform start.
    if (outcome.reached) {
      EXPECT_GT(testing::needs_movement(outcome), 0.02) << "seed " << outcome.seed;
    }
  }
}

TEST(ActorCriticLearning, A2cSolvesCartPole) {
  EXPECT_GE(testing::count_reached(testing::train_seeds("a2c", ac_target())), 2);
}
TEST(ActorCriticLearning, PpoSolvesCartPole) {
  EXPECT_GE(testing::count_reached(testing::train_seeds("ppo", ac_target())), 2);
}

TEST(ActorCriticLearning, IvA2cSolvesCartPoleAndItsNeedsWeightsMove) {
  const std::vector<testing::SeedOutcome> outcomes = testing::train_seeds("iv-a2c", ac_target());
  EXPECT_GE(testing::count_reached(outcomes), 2);
  expect_needs_learned(outcomes);
}
TEST(ActorCriticLearning, IvPpoSolvesCartPoleAndItsNeedsWeightsMove) {
  const std::vector<testing::SeedOutcome> outcomes = testing::train_seeds("iv-ppo", ac_target());
  EXPECT_GE(testing::count_reached(outcomes), 2);
  expect_needs_learned(outcomes);
}

}  // namespace
}  // namespace ivrl::agents
