// ivrl-train's contract: the run directory's files and columns, and one-line bad-input errors that leave
// no run directory behind.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

class IvrlTrain : public ToolTest {
 protected:
  IvrlTrain() : ToolTest(IVRL_TRAIN_PATH) {}
};

TEST_F(IvrlTrain, WritesTheRunDirectory) {
  const std::string run = dir_.file("run");
  const CommandResult result = this->run("--algo iv-dqn --env cartpole --steps 600 --seed 3 --run-dir " + run +
                                         " --set dqn.learning_starts=100 --set log_interval=200 --set eval_episodes=2");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"config.yaml", "progress.csv", "model.pt", "eval.json", "checkpoints/latest/meta.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(run + "/" + file)) << file;
  }
  const std::string csv = slurp(run + "/progress.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "env_steps,frames,episodes,score_mean,innate_return_mean,episode_tics_mean,agent_steps_per_s,epsilon,"
            "loss,q_mean,torch_fraction,needs_alive,needs_centered,needs_upright");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header + rows at 200, 400, 600
  const std::string config = slurp(run + "/config.yaml");
  EXPECT_NE(config.find("algo: \"iv-dqn\""), std::string::npos) << config;
  EXPECT_NE(config.find("innate: true"), std::string::npos) << config;
  EXPECT_NE(config.find("learning_starts: 100"), std::string::npos) << config;
  EXPECT_NE(slurp(run + "/eval.json").find("\"score_mean\": "), std::string::npos);
  expect_bad_input("--algo iv-dqn --env cartpole --run-dir " + run,
                   "holds a run with another config (stored 'seed: 3'");
  EXPECT_EQ(result.err.find("note:"), std::string::npos) << result.err;  // it updated from step 100
}

// A run that ends before its first update trains nothing: it runs (a smoke test may want that), but says so.
TEST_F(IvrlTrain, ARunTooShortForItsFirstUpdateSaysSo) {
  const CommandResult dqn =
      run("--algo dqn --env cartpole --steps 300 --set eval_episodes=1 --run-dir " + dir_.file("dqn"));
  ASSERT_EQ(dqn.exit_code, 0) << dqn.err;
  EXPECT_NE(dqn.err.find("ivrl-train: note: 300 agent steps end before the first update (after 1,000: "
                         "dqn.learning_starts 1000); the network will not learn"),
            std::string::npos)
      << dqn.err;
  const CommandResult a2c =
      run("--algo a2c --env cartpole --steps 40 --set num_envs=4 --set ac.n_steps=16 "
          "--set eval_episodes=1 --run-dir " +
          dir_.file("a2c"));
  ASSERT_EQ(a2c.exit_code, 0) << a2c.err;
  EXPECT_NE(a2c.err.find("note: 40 agent steps end before the first update (after 64: ac.n_steps 16 x num_envs 4)"),
            std::string::npos)
      << a2c.err;
}

TEST_F(IvrlTrain, TrainsAnActorCriticWithItsOwnColumns) {
  const std::string run = dir_.file("run");
  const CommandResult result = this->run("--algo iv-ppo --env cartpole --steps 512 --seed 3 --run-dir " + run +
                                         " --set ac.n_steps=32 --set num_envs=4 --set log_interval=256 "
                                         "--set eval_episodes=2");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string csv = slurp(run + "/progress.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "env_steps,frames,episodes,score_mean,innate_return_mean,episode_tics_mean,agent_steps_per_s,loss,"
            "policy_loss,value_loss,needs_loss,entropy,explained_variance,approx_kl,clip_fraction,lr,"
            "torch_fraction,needs_alive,needs_centered,needs_upright");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header + rows at 256, 512
  const std::string config = slurp(run + "/config.yaml");
  EXPECT_NE(config.find("method: \"ppo\""), std::string::npos) << config;
  EXPECT_NE(config.find("innate: true"), std::string::npos) << config;
  EXPECT_TRUE(std::filesystem::exists(run + "/model.pt"));
  EXPECT_NE(slurp(run + "/eval.json").find("\"episodes\": 2"), std::string::npos);
}

TEST_F(IvrlTrain, BadInputIsOneLineAndLeavesNoRunDirectory) {
  const std::string run = dir_.file("never");
  expect_bad_input("--algo dqm --env cartpole --run-dir " + run, "algo = 'dqm': did you mean 'dqn'?");
  expect_bad_input("--algo ppo --env cartpole --set ac.trunk=split --run-dir " + run, "ac.trunk = 'split'");
  expect_bad_input("--algo ppo --env cartpole --set ac.anneal_ent_coef=maybe --run-dir " + run,
                   "ac.anneal_ent_coef = 'maybe': expected true or false");
  expect_bad_input("--algo ppo --env cartpole --set ac.gru=100000 --run-dir " + run, "ac.gru");
  expect_bad_input("--algo ppo --env cartpole --set ac.gru=16 --run-dir " + run,
                   "ac.gru is 16 but ac.trunk is separate");
  expect_bad_input("--algo ppo --env cartpole --set ac.novelty=-1 --run-dir " + run, "ac.novelty");
  expect_bad_input("--algo ppo --env basic --set ac.novelty=0.1 --set env.frames.width=30 --run-dir " + run,
                   "too small for the novelty networks");
  expect_bad_input("--algo iv-a2c --env cartpole --preset papr --run-dir " + run, "--preset papr: none shipped");
  expect_bad_input("--algo dqn --env cartpol --run-dir " + run, "env 'cartpol' is unknown");
  expect_bad_input("--algo dqn --env cartpole --preset paper --run-dir " + run, "--preset paper: none shipped");
  expect_bad_input("--algo dqn --env cartpole --set dqn.gama=0.9 --run-dir " + run, "did you mean 'dqn.gamma'?");
  expect_bad_input("--algo dqn --env cartpole --steps -5 --run-dir " + run, "--steps -5");
  expect_bad_input("--algo dqn --env cartpole --device tpu --run-dir " + run, "device = 'tpu'");
  // The preset follows --algo and --env: a file or --set that chose another would train it on wrong settings.
  expect_bad_input("--algo dqn --env cartpole --set algo=ppo --run-dir " + run,
                   "--set algo=ppo: algo is chosen by --algo, which also picks the preset; remove it and pass --algo "
                   "instead");
  write_text(dir_.file("other-env.yaml"), "env:\n  name: lure\n");
  expect_bad_input("--algo dqn --env cartpole --config " + dir_.file("other-env.yaml") + " --run-dir " + run,
                   "other-env.yaml:2: env.name is chosen by --env");
  write_text(dir_.file("bad.yaml"), "dqn:\n  loss: l1\n");
  expect_bad_input("--algo dqn --env cartpole --config " + dir_.file("bad.yaml") + " --run-dir " + run,
                   "bad.yaml:2: dqn.loss = 'l1'");
  EXPECT_FALSE(std::filesystem::exists(run));
}

}  // namespace
}  // namespace ivrl::testing
