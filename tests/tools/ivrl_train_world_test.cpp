// `ivrl-train` in a data-parallel world, as users start it: `--nproc N` on this machine (one run directory,
// all-ranks progress, every rank's state in latest, a small game env too), SIGINT on the launcher stopping
// every rank cleanly with a resumable latest, ranks started by hand from torchrun's variables where killing
// one ends the other within the timeout with exit code 1, and one-line errors for bad world flags.

#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "agents/archive.h"
#include "agents/checkpoint.h"
#include "core/files.h"
#include "core/rank_launcher.h"
#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Starts ivrl-train with `args` and the variables `env` in the background; stderr goes to `err`.
pid_t spawn(const std::vector<std::string>& args, const std::vector<std::pair<std::string, std::string>>& env,
            const std::string& err) {
  return spawn_program(IVRL_TRAIN_PATH, args, err, env);
}

void wait_for_rows(const std::string& run) {
  for (int i = 0; i < 1200 && (!fs::exists(run + "/progress.csv") || fs::file_size(run + "/progress.csv") < 400); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// The network of a checkpoint's state file, as bytes that compare bit for bit.
std::string network_of(const std::string& state_path) {
  const agents::Archive state = agents::Archive::from_bytes(read_file(state_path));
  agents::Archive copy;
  copy.add_child("network") = state.child("agent").child("network");
  return copy.to_bytes();
}

class IvrlTrainWorld : public ToolTest {
 protected:
  IvrlTrainWorld() : ToolTest(IVRL_TRAIN_PATH) {}
};

TEST_F(IvrlTrainWorld, NprocTwoTrainsOneRunWithBothRanksStates) {
  const std::string run_dir = dir_.file("run");
  const CommandResult r =
      run("--nproc 2 --algo ppo --env cartpole --steps 1024 --set num_envs=2 --set ac.n_steps=32 --set "
          "torch_threads=1 --set log_interval=256 --set eval_interval=0 --set eval_episodes=2 --run-dir " +
          run_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("2,048 agent steps"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 ranks, each 1,024 agent steps on 2 env(s)"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("2 ranks: rank 0 spent"), std::string::npos) << r.out;
  const std::string progress = slurp(run_dir + "/progress.csv");
  EXPECT_NE(progress.find("\n2048,"), std::string::npos) << progress;
  const std::string latest = run_dir + "/checkpoints/latest";
  EXPECT_EQ(agents::verify_checkpoint(latest).world_size, 2);
  EXPECT_EQ(network_of(latest + "/state.pt"), network_of(latest + "/state-rank1.pt"));
  EXPECT_TRUE(fs::exists(run_dir + "/model.pt"));
  // Rerun without --nproc: a lone process may not resume a 2-rank run.
  expect_bad_input(
      "--algo ppo --env cartpole --steps 2048 --set num_envs=2 --set ac.n_steps=32 --set "
      "torch_threads=1 --set log_interval=256 --set eval_interval=0 --set eval_episodes=2 --run-dir " +
          run_dir,
      "holds the states of 2 rank(s) and this run has 1");
}

TEST_F(IvrlTrainWorld, TwoRanksOnASmallGameEnvKeepOneNetwork) {
  const std::string run_dir = dir_.file("run");
  const CommandResult r =
      run("--nproc 2 --algo ppo --env basic --steps 256 --set num_envs=2 --set ac.n_steps=32 --set ac.epochs=1 "
          "--set torch_threads=1 --set eval_interval=0 --set eval_episodes=1 --run-dir " +
          run_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string latest = run_dir + "/checkpoints/latest";
  EXPECT_EQ(network_of(latest + "/state.pt"), network_of(latest + "/state-rank1.pt"));
}

TEST_F(IvrlTrainWorld, SigintOnTheLauncherStopsEveryRankAndTheRunResumes) {
  const std::string run_dir = dir_.file("run");
  const std::string args =
      "--nproc 2 --algo ppo --env cartpole --steps 100000000 --set num_envs=2 --set ac.n_steps=16 --set "
      "torch_threads=1 --set log_interval=64 --set eval_interval=0 --run-dir " +
      run_dir;
  const pid_t launcher = spawn(words(args), {}, dir_.file("err.txt"));
  wait_for_rows(run_dir);
  const auto start = Clock::now();
  kill(launcher, SIGINT);
  EXPECT_EQ(wait_exit(launcher), 130);
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(30));
  const std::string err = slurp(dir_.file("err.txt"));
  EXPECT_NE(err.find("interrupted at step"), std::string::npos) << err;
  const agents::CheckpointMeta meta = agents::verify_checkpoint(run_dir + "/checkpoints/latest");
  EXPECT_EQ(meta.world_size, 2);
  EXPECT_GT(meta.steps, 0);
  const CommandResult again = run(args + " --stop-at " + std::to_string(meta.steps + 64));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("(resuming at step"), std::string::npos) << again.err;
}

TEST_F(IvrlTrainWorld, KillingOneRankEndsTheOtherWithinTheTimeoutAndKeepsLatest) {
  const std::string run_dir = dir_.file("run");
  const std::string args =
      "--algo ppo --env cartpole --steps 100000000 --set num_envs=2 --set ac.n_steps=16 --set torch_threads=1 "
      "--set log_interval=64 --set checkpoint_interval=256 --set eval_interval=0 --dist-timeout 10 --run-dir " +
      run_dir;
  const std::string port = std::to_string(free_local_port());
  const pid_t zero = spawn(words(args), {{"RANK", "0"}, {"WORLD_SIZE", "2"}, {"MASTER_PORT", port}}, dir_.file("e0"));
  const pid_t one = spawn(words(args), {{"RANK", "1"}, {"WORLD_SIZE", "2"}, {"MASTER_PORT", port}}, dir_.file("e1"));
  wait_for_rows(run_dir);
  for (int i = 0; i < 600 && !fs::exists(run_dir + "/checkpoints/latest"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto start = Clock::now();
  kill(one, SIGKILL);
  EXPECT_EQ(wait_exit(one), -SIGKILL);
  EXPECT_EQ(wait_exit(zero), 1);
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(25));
  const std::string err = slurp(dir_.file("e0"));
  EXPECT_NE(err.find("error: rank 0 of 2: the "), std::string::npos) << err;
  EXPECT_EQ(agents::verify_checkpoint(run_dir + "/checkpoints/latest").world_size, 2);
}

TEST_F(IvrlTrainWorld, ARendezvousThatNeverCompletesEndsWithinTheTimeoutNamingTheRank) {
  const std::string port = std::to_string(free_local_port());
  const auto start = Clock::now();
  const CommandResult r =
      run_command("WORLD_SIZE=2 RANK=1 MASTER_PORT=" + port + " " + binary_ +
                      " --algo ppo --env cartpole --steps 64 --dist-timeout 2 --run-dir " + dir_.file("run"),
                  dir_);
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(20));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("rank 1 of 2: the rendezvous at 127.0.0.1:" + port + " did not complete within 2 s"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_.file("run")));
}

TEST_F(IvrlTrainWorld, BadWorldFlagsAreOneLineErrors) {
  const std::string common = "--algo ppo --env cartpole --steps 64 --run-dir " + dir_.file("run");
  expect_bad_input(common + " --nproc 0", "--nproc 0");
  expect_bad_input(common + " --nproc two", "--nproc two");
  expect_bad_input(common + " --dist-backend mpi", "--dist-backend 'mpi': expected gloo, nccl or auto");
  expect_bad_input(common + " --dist-timeout 0", "--dist-timeout 0");
  if (!torch::cuda::is_available()) expect_bad_input(common + " --dist-backend nccl", "--dist-backend nccl");
  EXPECT_FALSE(fs::exists(dir_.file("run")));
  const CommandResult r = run_command("WORLD_SIZE=2 RANK=0 " + binary_ + " " + common + " --nproc 2", dir_);
  testing::expect_bad_input(r, "--nproc 2", "already rank 0 of a world of 2");
  const CommandResult bad = run_command("WORLD_SIZE=2 RANK=5 " + binary_ + " " + common, dir_);
  testing::expect_bad_input(bad, "RANK=5", "RANK='5' is not an integer in [0, 1]");
}

}  // namespace
}  // namespace ivrl::testing
