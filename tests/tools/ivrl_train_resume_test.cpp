// What makes runs survive: exact resume (N steps in one session = N/2 + resume + N/2, bit for bit), graceful
// SIGINT, SIGKILL at random moments never breaking checkpoints/latest, one-line errors for damaged or
// foreign checkpoints, and a diagnostic checkpoint when a loss turns non-finite.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "agents/actor_critic.h"
#include "agents/checkpoint.h"
#include "agents/dqn.h"
#include "agents/train_config.h"
#include "core/config.h"
#include "core/files.h"
#include "core/rng.h"
#include "envs/registry.h"
#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

namespace fs = std::filesystem;

agents::TrainConfig config_of(const std::string& run) {
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  load_yaml_file(run + "/config.yaml", schema);
  config.apply_algorithm();
  return config;
}

// The parameters in a run's model.pt, loaded through the agent its config describes.
std::vector<torch::Tensor> parameters_of(const std::string& run) {
  const agents::TrainConfig config = config_of(run);
  const envs::EnvSpec spec = envs::make_env_factory(config.env)(0)->spec();
  if (agents::is_dqn_family(config.algo)) {
    agents::DqnAgent agent(spec, config.dqn, torch::kCPU, 99);
    agent.load(run + "/model.pt");
    return agent.network().parameters();
  }
  agents::ActorCriticAgent agent(spec, config.ac, torch::kCPU, 99);
  agent.load(run + "/model.pt");
  return agent.network().parameters();
}

// The env_steps column of a run's progress.csv.
std::vector<std::int64_t> logged_steps(const std::string& run) {
  std::istringstream in(slurp(run + "/progress.csv"));
  std::vector<std::int64_t> steps;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) steps.push_back(std::stoll(line.substr(0, line.find(','))));
  return steps;
}

// Starts ivrl-train with `args` in the background; stderr goes to `err`.
pid_t spawn(const std::vector<std::string>& args, const std::string& err) {
  return spawn_program(IVRL_TRAIN_PATH, args, err);
}

class IvrlTrainResume : public ToolTest {
 protected:
  IvrlTrainResume() : ToolTest(IVRL_TRAIN_PATH) {}
};

TEST_F(IvrlTrainResume, HalfRunPlusResumeGivesBitIdenticalParameters) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"dqn", "--set dqn.learning_starts=200 --set dqn.buffer_size=2000 --set dqn.target_update_interval=300"},
      {"ppo", "--set ac.n_steps=32 --set num_envs=4 --set ac.epochs=2"},
      // recurrent: the envs' GRU states mid-episode travel in the checkpoint
      {"ppo",
       "--set ac.n_steps=32 --set num_envs=4 --set ac.epochs=2 --set ac.gru=16 --set ac.minibatches=2 --set "
       "ac.trunk=shared"},
      // the novelty bonus: its networks, optimizer and running moments travel in the checkpoint
      {"ppo", "--set ac.n_steps=32 --set num_envs=4 --set ac.epochs=2 --set ac.novelty=0.5"}};
  int case_index = 0;
  for (const auto& [algo, extra] : cases) {
    const std::string name = algo + std::to_string(case_index++);
    const std::string common =
        "--algo " + algo + " --env cartpole --steps 3000 --seed 7 " + extra +
        " --device cpu --set torch_threads=1 --set checkpoint_interval=700 --set eval_interval=1000 "
        "--set eval_periodic_episodes=2 --set eval_episodes=1 --set log_interval=500";
    const std::string a = dir_.file(name + "-whole");
    const std::string b = dir_.file(name + "-halves");
    ASSERT_EQ(run(common + " --run-dir " + a).exit_code, 0) << algo;
    const CommandResult first = run(common + " --run-dir " + b + " --stop-at 1500");
    ASSERT_EQ(first.exit_code, 0) << first.err;
    EXPECT_NE(first.err.find("(--stop-at); rerun the same command to resume"), std::string::npos) << first.err;
    EXPECT_FALSE(fs::exists(b + "/model.pt"));
    const CommandResult second = run(common + " --run-dir " + b);
    ASSERT_EQ(second.exit_code, 0) << second.err;
    EXPECT_NE(second.err.find("(resuming at step 1,5"), std::string::npos) << second.err;

    const std::vector<torch::Tensor> whole = parameters_of(a);
    const std::vector<torch::Tensor> halves = parameters_of(b);
    ASSERT_EQ(whole.size(), halves.size());
    for (std::size_t i = 0; i < whole.size(); ++i) EXPECT_TRUE(torch::equal(whole[i], halves[i])) << name << " " << i;
    // progress.csv has each row once (those written after the checkpoint were dropped on resume) and every
    // row of the whole run (a session's end adds one of its own).
    const std::vector<std::int64_t> steps_a = logged_steps(a);
    const std::vector<std::int64_t> steps_b = logged_steps(b);
    EXPECT_TRUE(std::is_sorted(steps_b.begin(), steps_b.end()));
    EXPECT_EQ(std::adjacent_find(steps_b.begin(), steps_b.end()), steps_b.end()) << algo << ": a row repeats";
    EXPECT_TRUE(std::includes(steps_b.begin(), steps_b.end(), steps_a.begin(), steps_a.end())) << algo;
  }
}

TEST_F(IvrlTrainResume, SigintFinishesTheUpdateWritesLatestAndExits130) {
  const std::string run_dir = dir_.file("run");
  const pid_t pid = spawn(words("--algo dqn --env cartpole --steps 100000000 --set dqn.learning_starts=100 "
                                "--set dqn.buffer_size=2000 --set log_interval=100 --set eval_interval=0 --run-dir " +
                                run_dir),
                          dir_.file("err.txt"));
  for (int i = 0; i < 600 && !fs::exists(run_dir + "/progress.csv"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  const std::string err = slurp(dir_.file("err.txt"));
  EXPECT_NE(err.find("interrupted at step"), std::string::npos) << err;
  const agents::CheckpointMeta meta = agents::verify_checkpoint(run_dir + "/checkpoints/latest");
  EXPECT_GT(meta.steps, 0);
  EXPECT_EQ(meta.algo, "dqn");
}

// A stop during the final evaluation (which can take minutes) ends it at once: exit 130, no eval.json, so the
// run is unfinished; the rerun evaluates again and finishes. (20,000 greedy CartPole episodes take ~3 s.)
TEST_F(IvrlTrainResume, SigtermDuringTheFinalEvaluationStopsItAndTheRerunEvaluates) {
  const std::string run_dir = dir_.file("run");
  const std::vector<std::string> args = words(
      "--algo a2c --env cartpole --steps 500 --set eval_interval=0 --set eval_episodes=20000 --run-dir " + run_dir);
  const pid_t pid = spawn(args, dir_.file("err.txt"));
  for (int i = 0; i < 1200 && !fs::exists(run_dir + "/model.pt"); ++i) {  // written just before the evaluation
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto sent = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 130);
  EXPECT_LT(std::chrono::steady_clock::now() - sent, std::chrono::seconds(10));  // not the whole evaluation
  const std::string err = slurp(dir_.file("err.txt"));
  EXPECT_NE(err.find("interrupted during the final evaluation (no eval.json); rerun the same command"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(run_dir + "/eval.json"));
  const pid_t again = spawn(args, dir_.file("err2.txt"));
  EXPECT_EQ(wait_exit(again), 0);
  const std::string err2 = slurp(dir_.file("err2.txt"));
  EXPECT_NE(err2.find("(resuming at step 5"), std::string::npos) << err2;  // the rollout past 500
  EXPECT_NE(slurp(run_dir + "/eval.json").find("\"episodes\": 20000"), std::string::npos);
}

TEST_F(IvrlTrainResume, LatestAlwaysLoadsAfterSigkillAtRandomMoments) {
  const std::string run_dir = dir_.file("run");
  const std::vector<std::string> args = words(
      "--algo dqn --env cartpole --steps 100000000 --seed 2 --set dqn.learning_starts=100 "
      "--set dqn.buffer_size=3000 --set checkpoint_interval=50 --set log_interval=100 --set eval_interval=0 "
      "--run-dir " +
      run_dir);
  Rng rng(11);
  int checked = 0;
  std::int64_t last_steps = 0;
  for (int kill_number = 0; kill_number < 10; ++kill_number) {
    const std::string err = dir_.file("err.txt");
    const pid_t pid = spawn(args, err);
    // Once the session says it is training (its first line), kill it at a random moment.
    for (int i = 0; i < 1200 && (!fs::exists(err) || fs::file_size(err) == 0); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100 + rng.below(900)));
    kill(pid, SIGKILL);
    EXPECT_EQ(wait_exit(pid), -SIGKILL);
    const std::string latest = run_dir + "/checkpoints/latest";
    if (!fs::exists(latest)) continue;
    // `latest` verifies (size and checksum) and loads into a loop built from its config.
    const agents::CheckpointMeta meta = agents::verify_checkpoint(latest);
    const agents::TrainConfig config = config_of(run_dir);
    const envs::EnvSpec spec = envs::make_env_factory(config.env)(0)->spec();
    const auto loop = agents::make_training_loop(config, spec, torch::kCPU);
    EXPECT_NO_THROW(agents::load_checkpoint(latest, *loop, "dqn", spec)) << "kill " << kill_number;
    EXPECT_GE(meta.steps, last_steps);  // every session resumed from the previous one's latest
    last_steps = meta.steps;
    ++checked;
  }
  EXPECT_GE(checked, 7);
  EXPECT_GT(last_steps, 0);
}

// Checkpoints load on any device: a run may resume on another one (a GPU run finished on the CPU); the
// device is not compared with the stored config.
TEST_F(IvrlTrainResume, ARunResumesOnAnotherDevice) {
  const std::string run_dir = dir_.file("run");
  const std::string common =
      "--algo ppo --env cartpole --steps 512 --set ac.n_steps=32 --set num_envs=4 "
      "--set eval_interval=0 --set eval_episodes=1 --run-dir " +
      run_dir;
  ASSERT_EQ(run(common + " --device cpu --stop-at 256").exit_code, 0);
  const CommandResult second = run(common + " --device auto");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_TRUE(fs::exists(run_dir + "/eval.json"));
}

TEST_F(IvrlTrainResume, DamagedMissingOrForeignCheckpointsAreOneLineErrors) {
  const std::string run_dir = dir_.file("run");
  const std::string common =
      "--algo ppo --env cartpole --steps 512 --set ac.n_steps=32 --set num_envs=4 "
      "--set eval_interval=0 --set eval_episodes=1 --run-dir " +
      run_dir;
  ASSERT_EQ(run(common + " --stop-at 256").exit_code, 0);
  const std::string latest = run_dir + "/checkpoints/latest";
  const std::string state = read_file(latest + "/state.pt");
  const std::string meta = read_file(latest + "/meta.yaml");

  write_file_atomic(latest + "/state.pt", state.substr(0, state.size() / 2));
  expect_bad_input(common, "truncated or corrupted");
  std::string flipped = state;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  write_file_atomic(latest + "/state.pt", flipped);
  expect_bad_input(common, "checksum mismatch");
  write_file_atomic(latest + "/state.pt", state);
  fs::remove(latest + "/meta.yaml");
  expect_bad_input(common, "the checkpoint is incomplete");
  write_file_atomic(latest + "/meta.yaml", meta);
  expect_bad_input(common + " --set ac.gamma=0.9", "holds a run with another config");

  const std::string other = dir_.file("dqn");
  ASSERT_EQ(
      run("--algo dqn --env cartpole --steps 400 --set eval_interval=0 --stop-at 300 --run-dir " + other).exit_code, 0);
  fs::rename(latest, run_dir + "/checkpoints/mine");
  fs::copy(other + "/checkpoints/latest", latest);
  expect_bad_input(common, "a checkpoint of dqn on cartpole, not of ppo on cartpole");
  fs::remove_all(latest);
  fs::rename(run_dir + "/checkpoints/mine", latest);

  const CommandResult resumed = run(common);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(fs::exists(run_dir + "/model.pt"));
}

TEST_F(IvrlTrainResume, ANonFiniteLossStopsTheRunWithADiagnosticCheckpoint) {
  const std::string run_dir = dir_.file("run");
  // Rewards of 1e38 per utility overflow the returns to infinity at the first update.
  const CommandResult result =
      run("--algo a2c --env cartpole --steps 2000 --set ac.fixed_weight=1e38 "
          "--set eval_interval=0 --run-dir " +
          run_dir);
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("actor-critic loss is"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("step "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("diagnostic checkpoint"), std::string::npos) << result.err;
  bool diagnostic = false;
  for (const auto& entry : fs::directory_iterator(run_dir + "/checkpoints")) {
    if (entry.path().filename().string().rfind("nonfinite-step", 0) == 0) {
      diagnostic = true;
      EXPECT_NO_THROW(agents::verify_checkpoint(entry.path().string()));
    }
  }
  EXPECT_TRUE(diagnostic);
  EXPECT_FALSE(fs::exists(run_dir + "/model.pt"));
}

}  // namespace
}  // namespace ivrl::testing
