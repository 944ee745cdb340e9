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

TEST(SweepGrid, VariantsAreAnAxisWithTheirOwnDirectoryAndOverridesAfterTheGrids) {
  const SweepGrid grid = parse_sweep_grid(
      "algos: [a2c, iv-a2c]\nenvs: [cartpole]\nseeds: [1, 2]\nsteps: 100\nset: [\"ac.lr=0.001\"]\n"
      "variants:\n  base:\n  lr3e-4: [\"ac.lr=0.0003\", \"ac.ent_coef=0.02\"]\n",
      "grid.yaml");
  ASSERT_EQ(grid.variants.size(), 2u);
  EXPECT_EQ(grid.variants[0].name, "base");
  EXPECT_TRUE(grid.variants[0].sets.empty());
  EXPECT_EQ(grid.variants[1].name, "lr3e-4");
  const std::vector<SweepCell> cells = sweep_cells(grid);
  ASSERT_EQ(cells.size(), 8u);
  const char* dirs[] = {"cartpole/a2c@base/seed1",      "cartpole/a2c@base/seed2",     "cartpole/a2c@lr3e-4/seed1",
                        "cartpole/a2c@lr3e-4/seed2",    "cartpole/iv-a2c@base/seed1",  "cartpole/iv-a2c@base/seed2",
                        "cartpole/iv-a2c@lr3e-4/seed1", "cartpole/iv-a2c@lr3e-4/seed2"};
  for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells[i].dir, dirs[i]) << i;
  EXPECT_EQ(cells[0].variant, "base");
  EXPECT_EQ(cells[0].sets, std::vector<std::string>{"ac.lr=0.001"});
  const std::vector<std::string> overridden{"ac.lr=0.001", "ac.lr=0.0003", "ac.ent_coef=0.02"};
  EXPECT_EQ(cells[7].sets, overridden);  // the variant's come last, so they win
  EXPECT_EQ(cells[7].algo, "iv-a2c");
  EXPECT_EQ(sweep_algo_of("iv-a2c@lr3e-4"), "iv-a2c");
  EXPECT_EQ(sweep_algo_of("iv-a2c"), "iv-a2c");
}

TEST(SweepGrid, WithoutVariantsACellCarriesTheGridsOverrides) {
  const SweepGrid grid =
      parse_sweep_grid("algos: [dqn]\nenvs: [cartpole]\nseeds: [0]\nsteps: 1\nset: [\"log_interval=5\"]\n", "g");
  const std::vector<SweepCell> cells = sweep_cells(grid);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].dir, "cartpole/dqn/seed0");
  EXPECT_TRUE(cells[0].variant.empty());
  EXPECT_EQ(cells[0].sets, std::vector<std::string>{"log_interval=5"});
}

TEST(SweepGrid, MalformedVariantsAreRefusedNamingTheLine) {
  const std::string head = "algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\nsteps: 10\n";
  EXPECT_NE(error_of(head + "variants: [a, b]\n").find("grid.yaml:5: 'variants' must map names"), std::string::npos);
  EXPECT_NE(error_of(head + "variants: {}\n").find("'variants' must map names"), std::string::npos);
  EXPECT_NE(error_of(head + "varients: {}\n")
                .find("unknown key 'varients'; did you mean 'variants'?; allowed at the top level: algos, envs, "
                      "seeds, steps, preset, set, variants"),
            std::string::npos);
  EXPECT_NE(error_of(head + "variants:\n  \"../x\": []\n").find("grid.yaml:6: variants: '../x' is not a plain name"),
            std::string::npos);
  EXPECT_NE(error_of(head + "variants:\n  \"a@b\": []\n").find("not a plain name"), std::string::npos);
  EXPECT_NE(error_of(head + "variants:\n  a: ac.lr=1\n").find("variants: a: give a list"), std::string::npos);
  EXPECT_NE(error_of(head + "variants:\n  a: [[x]]\n").find("one \"key=value\" string"), std::string::npos);
  EXPECT_NE(error_of(head + "variants:\n  a: [\"seed=2\"]\n").find("variants: a: 'seed=2' overrides what the grid"),
            std::string::npos);
  EXPECT_NE(error_of(head + "variants:\n  a: []\n  a: []\n").find("a"), std::string::npos);
  std::string many = head + "variants:\n";
  for (int v = 0; v < 65; ++v) many += "  v" + std::to_string(v) + ": []\n";
  EXPECT_NE(error_of(many).find("65 variants; at most 64"), std::string::npos);
  // The keys after the variants are still checked, with their own lines.
  EXPECT_NE(error_of(head + "variants:\n  a: []\nsed: 1\n").find("grid.yaml:7: unknown key 'sed'"), std::string::npos);
}

TEST(SweepGrid, VariantsCountTowardsTheLimitOnRuns) {
  std::string seeds = "[0";
  for (int s = 1; s < 1000; ++s) seeds += ", " + std::to_string(s);
  seeds += "]";
  std::string grid =
      "algos: [ppo]\nenvs: [a, b, c, d, e, f]\nseeds: " + seeds + "\nsteps: 10\nvariants: {x: [], y: []}\n";
  EXPECT_NE(error_of(grid).find("12000 runs"), std::string::npos);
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
