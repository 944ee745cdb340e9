// The fan-out choice under step times that are fed to it: which way it settles on, how quickly, and what
// its probes of the slower way cost.

#include "core/fan_out_choice.h"

#include <gtest/gtest.h>

namespace ivrl {
namespace {

struct Simulated {
  double seconds = 0;       // total simulated step time
  std::int64_t fanned = 0;  // steps taken on the pool
};

// Takes `steps` steps whose time is `pool` when fanned out and `inline_` when not.
Simulated simulate(FanOutChoice& choice, std::int64_t steps, double pool, double inline_) {
  Simulated run;
  for (std::int64_t i = 0; i < steps; ++i) {
    const bool fan = choice.fan_out();
    const double t = fan ? pool : inline_;
    run.seconds += t;
    run.fanned += fan ? 1 : 0;
    choice.record(t);
  }
  return run;
}

TEST(FanOutChoice, KeepsThePoolWhileItIsFasterAndProbesRarely) {
  FanOutChoice choice;
  // Idle cores: 2 envs on 2 threads take 9 us a step, inline 17 us.
  const Simulated run = simulate(choice, 1000000, 9e-6, 17e-6);
  EXPECT_TRUE(choice.fan_out());
  EXPECT_EQ(choice.switches(), 0);
  // Gaps 256, 512, ..., 65536 (9 probes, 130k steps), then one per 65536 steps: 22 in 1M steps.
  EXPECT_EQ(choice.probes(), 22);
  EXPECT_LT(run.seconds, 1000000 * 9e-6 * 1.01);  // the probes cost under 1%
}

TEST(FanOutChoice, StepsInlineWhenTheHandOffCostsMoreThanTheStep) {
  FanOutChoice choice;
  // One core busy elsewhere: a fanned-out step waits 250 us for a descheduled worker, inline takes 17 us.
  const Simulated run = simulate(choice, 1000000, 250e-6, 17e-6);
  EXPECT_FALSE(choice.fan_out());
  EXPECT_EQ(choice.switches(), 1);
  // 256 steps before the first probe; after the switch each of the 22 probes of the pool stops after its first
  // step.
  EXPECT_EQ(run.fanned, 256 + 22);
  EXPECT_LT(run.seconds, 1000000 * 17e-6 * 1.01 + 256 * 250e-6);
}

TEST(FanOutChoice, FollowsTheLoadWhenItChanges) {
  FanOutChoice choice;
  simulate(choice, 100000, 250e-6, 17e-6);  // busy: inline
  EXPECT_FALSE(choice.fan_out());
  // The other process ends: within the longest probe gap the pool is back.
  simulate(choice, (1 << 16) + 100, 9e-6, 17e-6);
  EXPECT_TRUE(choice.fan_out());
  EXPECT_EQ(choice.switches(), 2);
}

TEST(FanOutChoice, ALuckyProbeIsUndoneWhenTheNewWayIsSlowerAfterAll) {
  // One core busy elsewhere: the worker gets its core in bursts, so the pool takes 9 us a step for 40 steps
  // and 400 us a step for the next 120 (mean 302 us); inline always takes 17 us.
  FanOutChoice choice;
  Simulated run;
  for (std::int64_t i = 0; i < 1000000; ++i) {
    const bool fan = choice.fan_out();
    const double t = fan ? (i % 160 < 40 ? 9e-6 : 400e-6) : 17e-6;
    run.seconds += t;
    run.fanned += fan ? 1 : 0;
    choice.record(t);
  }
  EXPECT_FALSE(choice.fan_out());
  EXPECT_GE(choice.reverts(), 1);  // the probes that landed in a burst were tried and undone
  EXPECT_LT(run.seconds, 1000000 * 17e-6 * 1.05);
}

TEST(FanOutChoice, NeedsAClearWinToSwitch) {
  FanOutChoice choice;
  // Inline is 5% faster: within the 10% margin, so the pool stays (no flapping on noise).
  simulate(choice, 200000, 10e-6, 9.5e-6);
  EXPECT_TRUE(choice.fan_out());
  EXPECT_EQ(choice.switches(), 0);
}

}  // namespace
}  // namespace ivrl
