#include "core/sweep_grid.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace ivrl {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_sweep_grid(text, "grid.yaml");
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.exit_code(), 2);
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

TEST(SweepGrid, NamesOneCellPerEnvAlgoAndSeedInTheGridsOrder) {
  const SweepGrid grid = parse_sweep_grid(
      "algos: [ppo, a2c]\nenvs: [cartpole, scenarios/my_arena.yaml]\nseeds: [3, 1]\nsteps: 5000\n"
      "preset: tuned\nset: [\"log_interval=500\"]\n",
      "grid.yaml");
  EXPECT_EQ(grid.steps, 5000);
  EXPECT_EQ(grid.preset, "tuned");
  ASSERT_EQ(grid.sets.size(), 1u);
  EXPECT_EQ(grid.sets[0], "log_interval=500");
  const std::vector<SweepCell> cells = sweep_cells(grid);
  ASSERT_EQ(cells.size(), 8u);
  const char* dirs[] = {"cartpole/ppo/seed3", "cartpole/ppo/seed1", "cartpole/a2c/seed3", "cartpole/a2c/seed1",
                        "my_arena/ppo/seed3", "my_arena/ppo/seed1", "my_arena/a2c/seed3", "my_arena/a2c/seed1"};
  for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells[i].dir, dirs[i]) << i;
  EXPECT_EQ(cells[4].env, "scenarios/my_arena.yaml");
  EXPECT_EQ(cells[4].algo, "ppo");
  EXPECT_EQ(cells[4].seed, 3);
}

TEST(SweepGrid, ADefaultPresetAndNoOverridesAreAllowed) {
  const SweepGrid grid = parse_sweep_grid("algos: [dqn]\nenvs: [cartpole]\nseeds: [0]\nsteps: 1\n", "g");
  EXPECT_TRUE(grid.preset.empty());
  EXPECT_TRUE(grid.sets.empty());
  EXPECT_EQ(sweep_cells(grid).size(), 1u);
}

TEST(SweepGrid, MalformedGridsAreRefusedNamingTheKey) {
  const std::string ok_tail = "envs: [cartpole]\nseeds: [1]\nsteps: 10\n";
  EXPECT_NE(error_of("envs: [cartpole]\nseeds: [1]\nsteps: 10\n").find("'algos' is missing or empty"),
            std::string::npos);
  EXPECT_NE(error_of("algos: []\n" + ok_tail).find("'algos' is missing or empty"), std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\n").find("'steps' is missing"), std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\nenvs: [cartpole]\nseeds: [1, 2, 1]\nsteps: 10\n").find("'seeds' lists 1 twice"),
            std::string::npos);
  EXPECT_NE(error_of("algos: [ppo, ppo]\n" + ok_tail).find("'algos' lists ppo twice"), std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\n" + ok_tail + "sed: [1]\n").find("sed"), std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\nenvs: [cartpole]\nseeds: [-1]\nsteps: 10\n").find("seeds"), std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\nsteps: 0\n").find("steps"), std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\nsteps: many\n").find("steps"), std::string::npos);
  EXPECT_NE(error_of("algos: [\"../x\"]\n" + ok_tail).find("not an algorithm name"), std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\nenvs: [\"a/b c.yaml\"]\nseeds: [1]\nsteps: 10\n").find("directory name 'b c'"),
            std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\nenvs: [\"a/..yaml\"]\nseeds: [1]\nsteps: 10\n").find("directory name '.'"),
            std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\n" + ok_tail + "set: [\"seed=4\"]\n").find("'seed=4' overrides what the grid"),
            std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\n" + ok_tail + "set: [\"env.name=arena\"]\n").find("env.name=arena"),
            std::string::npos);
  EXPECT_NE(error_of("algos: [ppo]\nenvs: [x/arena.yaml, y/arena.yaml]\nseeds: [1]\nsteps: 10\n")
                .find("share the directory name 'arena'"),
            std::string::npos);
}

TEST(SweepGrid, AGridOfMoreThanTenThousandRunsIsRefused) {
  std::string seeds = "[0";
  for (int s = 1; s < 1000; ++s) seeds += ", " + std::to_string(s);
  seeds += "]";
  std::string envs = "[e0";
  for (int e = 1; e < 11; ++e) envs += ", e" + std::to_string(e);
  envs += "]";
  EXPECT_NE(error_of("algos: [ppo]\nenvs: " + envs + "\nseeds: " + seeds + "\nsteps: 10\n").find("11000 runs"),
            std::string::npos);
}

}  // namespace
}  // namespace ivrl
