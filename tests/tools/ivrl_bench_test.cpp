// ivrl-bench's command-line contract: good runs write the JSON keys, bad input exits 2 with one line.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

const std::string kBench = IVRL_BENCH_PATH;

class IvrlBench : public ToolTest {
 protected:
  IvrlBench() : ToolTest(kBench) {}
};

TEST_F(IvrlBench, EnvWritesTheContractJson) {
  const CommandResult result =
      run("env --env cartpole --num-envs 8 --steps 20000 --repeats 3 --json " + dir_.file("bench.json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("cartpole x8 envs, 1 thread, frame skip 1:"), std::string::npos) << result.out;
  const std::string json = slurp(dir_.file("bench.json"));
  EXPECT_NE(json.find("\"agent_steps_per_s\": "), std::string::npos) << json;
  EXPECT_NE(json.find("\"frames_per_s\": "), std::string::npos) << json;
  EXPECT_NE(json.find("\"num_envs\": 8,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"repeats\": 3,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"steps_per_repeat\": 20000"), std::string::npos) << json;
  // Steps that are not whole vector steps: the JSON says what was timed (9 with 8 envs: one step of 8).
  ASSERT_EQ(run("env --env cartpole --num-envs 8 --steps 9 --repeats 1 --json " + dir_.file("b9.json")).exit_code, 0);
  EXPECT_NE(slurp(dir_.file("b9.json")).find("\"steps_per_repeat\": 8"), std::string::npos)
      << slurp(dir_.file("b9.json"));
}

TEST_F(IvrlBench, GameEnvTakesTheRenderFlags) {
  const CommandResult result =
      run("env --env defend_the_center --frame-skip 2 --resolution 84x64 --format rgb "
          "--steps 2000 --repeats 1 --json " +
          dir_.file("game.json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("defend_the_center x1 envs, 1 thread, frame skip 2:"), std::string::npos) << result.out;
  const std::string json = slurp(dir_.file("game.json"));
  EXPECT_NE(json.find("\"frame_skip\": 2,"), std::string::npos) << json;
}

TEST_F(IvrlBench, ConfigFileAndSetOverlayTheDefaults) {
  write_text(dir_.file("bench.yaml"), "num_envs: 4\nenv:\n  cartpole:\n    max_steps: 50\n");
  const CommandResult result =
      run("env --env cartpole --config " + dir_.file("bench.yaml") + " --set num_envs=2 --steps 1000 --repeats 1");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("cartpole x2 envs"), std::string::npos) << result.out;
}

TEST_F(IvrlBench, NegativeThreadCountIsBadInput) {
  expect_bad_input("env --env cartpole --threads -1",
                   "--threads -1: threads = -1: expected an integer in [1, 1024] (threads stepping the envs");
}

TEST_F(IvrlBench, MoreThreadsThanEnvsIsBadInput) {
  expect_bad_input("env --env cartpole --num-envs 2 --threads 4", "use at most --threads 2");
}

TEST_F(IvrlBench, TypoInConfigKeyIsBadInput) {
  write_text(dir_.file("typo.yaml"), "num_envs: 4\nnum_thread: 2\n");
  expect_bad_input("env --env cartpole --config " + dir_.file("typo.yaml"), "typo.yaml:2: unknown key 'num_thread'");
}

TEST_F(IvrlBench, WrongTypeInConfigIsBadInput) {
  write_text(dir_.file("type.yaml"), "env:\n  cartpole:\n    max_steps: lots\n");
  expect_bad_input("env --env cartpole --config " + dir_.file("type.yaml"),
                   "type.yaml:3: env.cartpole.max_steps = 'lots': expected an integer ≥ 1");
}

// --json never overwrites what the command reads (the config file, a scenario given as a file).
TEST_F(IvrlBench, TheJsonIsNeverAnInput) {
  write_text(dir_.file("b.yaml"), "repeats: 1\nsteps: 100\n");
  expect_bad_input("env --env cartpole --config " + dir_.file("b.yaml") + " --json " + dir_.file("b.yaml"),
                   "b.yaml, which this command reads");
  EXPECT_EQ(slurp(dir_.file("b.yaml")), "repeats: 1\nsteps: 100\n");
  const std::string scenario = dir_.file("s.yaml");
  std::filesystem::copy_file(std::string(IVRL_SOURCE_DIR) + "/envs/scenarios/basic.yaml", scenario);
  const std::string text = slurp(scenario);
  expect_bad_input("env --env " + scenario + " --steps 50 --repeats 1 --json " + scenario, "which this command reads");
  expect_bad_input("train --algo ppo --env " + scenario + " --loop-steps 4096 --json " + scenario,
                   "which this command reads");
  EXPECT_EQ(slurp(scenario), text);
}

// The micro benchmark's network and batches are estimated before anything is allocated (they were built,
// and LibTorch's allocation failure escaped as an internal error with its frame dump).
TEST_F(IvrlBench, AMicroBenchmarkThatCannotFitIsRefused) {
  expect_bad_input("train --size 1024 --batch 65536 --repeats 1",
                   "--size 1024 --batch 65536: the nature-CNN Q-network and its batches would take about");
}

TEST_F(IvrlBench, EnvsThatCannotFitAreRefused) {
  expect_bad_input("env --env defend_the_center --num-envs 65536 --resolution 1920x1080 --steps 1 --repeats 1",
                   "--num-envs 65536: 65536 envs of defend_the_center would take about");
}

TEST_F(IvrlBench, MissingConfigFileIsBadInput) {
  expect_bad_input("env --env cartpole --config " + dir_.file("none.yaml"), "cannot open config file");
}

TEST_F(IvrlBench, UnknownEnvIsBadInput) {
  expect_bad_input("env --env cartpol", "env 'cartpol' is unknown; did you mean 'cartpole'?");
}

TEST_F(IvrlBench, PixelFlagsOnCartPoleAreBadInput) {
  expect_bad_input("env --env cartpole --frame-skip 4", "--frame-skip 4: applies to pixel environments only");
}

TEST_F(IvrlBench, UnknownFlagAndMissingSubcommandAreBadInput) {
  expect_bad_input("env --env cartpole --bogus 1", "ivrl-bench: error:");
  expect_bad_input("", "ivrl-bench: error:");
}

TEST_F(IvrlBench, UnwritableJsonIsBadInputAndNamesThePath) {
  expect_bad_input("env --env cartpole --steps 100 --repeats 1 --json /nonexistent-dir/b.json",
                   "--json /nonexistent-dir/b.json: directory /nonexistent-dir does not exist");
}

TEST_F(IvrlBench, TrainWithAnAlgoTimesARealLoopAndSaysWhereTheTimeGoes) {
  const CommandResult result =
      run("train --algo ppo --env cartpole --device cpu --loop-steps 2048 --warmup 256 --loop-repeats 2 "
          "--set ac.n_steps=32 --set num_envs=4 --json " +
          dir_.file("loop.json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("ppo on cartpole (4 envs, 1 env threads, 1 torch threads, device cpu): "),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("time: env "), std::string::npos) << result.out;
  const std::string json = slurp(dir_.file("loop.json"));
  for (const char* key :
       {"\"agent_steps_per_s\": ", "\"env_share\": ", "\"act_share\": ", "\"buffer_share\": ", "\"update_share\": ",
        "\"other_share\": ", "\"updates_per_repeat\": 16,", "\"steps_per_repeat\": 2048,"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
  }
  // Bad input is one line and exit 2, as everywhere.
  expect_bad_input("train --algo ppo", "--algo needs --env");
  expect_bad_input("train --algo ppo --env cartpole --set ac.gama=1", "did you mean 'ac.gamma'");
  expect_bad_input("train --algo ppo --env cartpole --preset paper", "--preset paper: none shipped");
  expect_bad_input("train --algo sac --env cartpole", "sac");
  expect_bad_input("train --algo ppo --env cartpole --loop-steps 0", "--loop-steps");
  // Timing starts and ends on whole rollouts (here 4 envs x 32 steps): the steps reported are those timed.
  const CommandResult rounded =
      run("train --algo ppo --env cartpole --loop-steps 200 --warmup 256 --loop-repeats 1 --set ac.n_steps=32 "
          "--set num_envs=4");
  ASSERT_EQ(rounded.exit_code, 0) << rounded.err;
  EXPECT_NE(rounded.out.find("256 steps after 256 of warm-up"), std::string::npos) << rounded.out;
  const CommandResult cold =
      run("train --algo ppo --env cartpole --loop-steps 128 --warmup 0 --loop-repeats 1 --set ac.n_steps=32 --set "
          "num_envs=4");
  ASSERT_EQ(cold.exit_code, 0) << cold.err;
  EXPECT_NE(cold.out.find("128 steps after 0 of warm-up"), std::string::npos) << cold.out;
  expect_bad_input("train --algo ppo --env cartpole --loop-steps 100 --set ac.n_steps=32 --set num_envs=4",
                   "--loop-steps 100: fewer than the 128 agent steps between the loop's safe points");
  expect_bad_input("train --algo ppo --env nowhere/missing.yaml", "missing.yaml");
  // A flag of the other mode would do nothing: refused, naming it.
  expect_bad_input("train --algo ppo --env cartpole --batch 64", "--batch: a flag of the micro-benchmarks");
  expect_bad_input("train --loop-steps 100", "--loop-steps: needs --algo");
  expect_bad_input("train --set torch_threads=2", "--set: needs --algo");
  expect_bad_input("train --algo ppo --env cartpole --set steps=5", "--set steps=5: ivrl-bench train runs --warmup");
}

TEST_F(IvrlBench, HelpExitsZero) {
  const CommandResult result = run("env --help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("--num-envs"), std::string::npos);
}

}  // namespace
}  // namespace ivrl::testing
