// Proves the hot path allocates nothing: this test binary replaces the global operator new with a counting
// one and steps a VectorEnv (auto-resets included) with 1 and 2 threads.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "envs/cartpole.h"
#include "envs/registry.h"
#include "envs/vector_env.h"

#if !defined(__SANITIZE_ADDRESS__)
namespace {
std::atomic<long> g_allocations{0};  // test-only instrumentation of the global allocator
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace ivrl::envs {
namespace {

TEST(VectorEnvAllocations, StepAllocatesNothing) {
  for (int threads : {1, 2}) {
    VectorEnv env([](int) { return std::make_unique<CartPole>(); }, VectorEnvOptions{64, threads, 1});
    std::vector<std::uint8_t> batch(env.batch_bytes());
    std::vector<int> actions(64, 0);
    env.reset(batch);
    env.step(actions, batch);  // warm-up: threads started, first task dispatched
    const long before = g_allocations.load();
    int episodes = 0;
    for (int t = 0; t < 5000; ++t) {
      for (std::size_t i = 0; i < actions.size(); ++i) actions[i] = static_cast<int>((t + i) % 3 == 0);
      env.step(actions, batch);
      for (int i = 0; i < 64; ++i) episodes += env.done(i) ? 1 : 0;
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << "threads=" << threads;
    EXPECT_GT(episodes, 100);  // auto-resets happened inside the measured window
  }
}

TEST(VectorEnvAllocations, GameStepsAllocateNothing) {
  for (const char* name : {"defend_the_center", "defend_the_line"}) {
    EnvConfig config;
    config.name = name;
    config.game.format = "rgb";
    VectorEnv env(make_env_factory(config), VectorEnvOptions{2, 2, 1});
    std::vector<std::uint8_t> batch(env.batch_bytes());
    std::vector<int> actions(2, 0);
    env.reset(batch);
    env.step(actions, batch);
    const long before = g_allocations.load();
    int episodes = 0;
    for (int t = 0; t < 3000; ++t) {
      actions[0] = t % env.spec().num_actions;
      actions[1] = (t * 7) % env.spec().num_actions;
      env.step(actions, batch);
      for (int i = 0; i < 2; ++i) episodes += env.done(i) ? 1 : 0;
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << name;
    EXPECT_GT(episodes, 0) << name;  // respawns, deaths and auto-resets happened inside the window
  }
}

// Recording actions (what a run's checkpoints replay) has room for a whole timed episode: a scenario of
// 5,000 tics at frame skip 1 records past 4,096 actions without growing mid-episode.
TEST(VectorEnvAllocations, RecordingAWholeTimedEpisodeAllocatesNothing) {
  const std::string path = ::testing::TempDir() + "long_room.yaml";
  {
    std::FILE* file = std::fopen(path.c_str(), "w");
    ASSERT_NE(file, nullptr);
    std::fputs(
        "name: long_room\nbuttons: [TURN_LEFT, TURN_RIGHT]\nepisode_timeout: 5000\nmap:\n  walls:\n    - loop: "
        "[[-512, -512], [512, -512], [512, 512], [-512, 512]]\nplayer: {position: [0, 0]}\nmonsters: []\n"
        "utilities:\n  - {name: env_reward, quantity: reward, scale: 1}\n",
        file);
    std::fclose(file);
  }
  EnvConfig config;
  config.name = path;
  config.game.frame_skip = 1;
  VectorEnvOptions options{1, 1, 1};
  options.record_actions = true;
  VectorEnv env(make_env_factory(config), options);
  std::vector<std::uint8_t> batch(env.batch_bytes());
  std::vector<int> actions(1, 0);
  env.reset(batch);
  env.step(actions, batch);
  const long before = g_allocations.load();
  for (int t = 0; t < 4500; ++t) {
    actions[0] = t % 2;
    env.step(actions, batch);
    ASSERT_FALSE(env.done(0)) << "step " << t;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ivrl::envs
#else
TEST(VectorEnvAllocations, SkippedUnderAddressSanitizer) {
  GTEST_SKIP() << "ASan owns operator new";
}
#endif
