// Learning tests: each DQN-family algorithm, with its shipped CartPole preset, must reach a mean greedy
// return of at least 195 over 20 episodes within the preset's budget (evaluated every 4000 steps) for at
// least 2 of 3 seeds. Which step a seed crosses the threshold at depends on the BLAS kernel and threads, so
// one fixed run is not asked for (see learning_probe.h).

#include "tests/agents/learning_probe.h"

namespace ivrl::agents {
namespace {

using testing::LearningTarget;

LearningTarget dqn_target() {
  return testing::two_of_three_seeds(4000);
}

TEST(DqnLearning, DqnSolvesCartPole) {
  EXPECT_GE(testing::count_reached(testing::train_seeds("dqn", dqn_target())), 2);
}
TEST(DqnLearning, DoubleDqnSolvesCartPole) {
  EXPECT_GE(testing::count_reached(testing::train_seeds("double-dqn", dqn_target())), 2);
}
TEST(DqnLearning, DuelingDqnSolvesCartPole) {
  EXPECT_GE(testing::count_reached(testing::train_seeds("dueling-dqn", dqn_target())), 2);
}

TEST(DqnLearning, IvDqnSolvesCartPoleAndItsNeedsWeightsMove) {
  const std::vector<testing::SeedOutcome> outcomes = testing::train_seeds("iv-dqn", dqn_target());
  EXPECT_GE(testing::count_reached(outcomes), 2);
  for (const testing::SeedOutcome& outcome : outcomes) {
    ASSERT_EQ(outcome.needs_first.size(), 3U);
    std::printf("iv-dqn seed %llu needs: first %.3f %.3f %.3f, last %.3f %.3f %.3f\n",
                static_cast<unsigned long long>(outcome.seed), outcome.needs_first[0], outcome.needs_first[1],
                outcome.needs_first[2], outcome.needs_last[0], outcome.needs_last[1], outcome.needs_last[2]);
    // The needs weights the agent acts with are learned, not stuck at their init.
    if (outcome.reached) {
      EXPECT_GT(testing::needs_movement(outcome), 0.02) << "seed " << outcome.seed;
    }
  }
}

}  // namespace
}  // namespace ivrl::agents
