#include "agents/trainer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <string>

#include "core/config.h"
#include "core/csv_reader.h"
#include "core/error.h"
#include "core/files.h"
#include "envs/cartpole.h"
#include "networks/device.h"
#include "tests/test_support.h"

namespace ivrl::agents {
namespace {

namespace fs = std::filesystem;
using ivrl::testing::ScratchDir;
using ivrl::testing::write_text;

// A 200-step A2C session on CartPole logging every 40 steps, into `path`.
TrainSession session(const std::string& path, double lr = 0.001) {
  networks::configure_torch(1);
  TrainSession s;
  TrainConfig& c = s.config;
  ConfigSchema schema;
  c.describe(schema);
  c.algo = "a2c";
  c.env.name = "cartpole";
  c.num_envs = 2;
  c.steps = 200;
  c.log_interval = 40;
  c.checkpoint_interval = 80;
  c.eval_interval = 0;
  c.eval_episodes = 2;
  c.ac.n_steps = 10;
  c.ac.mlp_hidden = {8};
  c.ac.hidden = 0;
  c.ac.lr = lr;
  c.apply_algorithm();
  s.config_yaml = to_yaml(schema);
  s.spec = envs::CartPole().spec();
  s.run_path = path;
  return s;
}

std::vector<double> logged_steps(const std::string& run) {
  const CsvTable table = parse_csv_numbers(read_file(run + "/progress.csv"), "progress.csv");
  std::vector<double> steps;
  for (const auto& row : table.rows) steps.push_back(row[0]);
  return steps;
}

// Trains a session into `run` that stops at step 100 (a checkpoint there, no model.pt).
void stop_at_step_100(const std::string& run) {
  TrainSession first = session(run);
  first.stop_at = 100;
  EXPECT_EQ(Trainer(std::move(first)).run(), TrainOutcome::kStopped);
}

TEST(Trainer, ASessionWritesTheWholeRunDirectory) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  Trainer trainer(session(run));
  EXPECT_EQ(trainer.run(), TrainOutcome::kFinished);
  for (const char* file : {".ivrl-run", "config.yaml", "progress.csv", "model.pt", "eval.json",
                           "checkpoints/latest/state.pt", "checkpoints/latest/meta.yaml"}) {
    EXPECT_TRUE(fs::exists(run + "/" + file)) << file;
  }
  EXPECT_EQ(logged_steps(run), (std::vector<double>{40, 80, 120, 160, 200}));
}

TEST(Trainer, AStoppedSessionResumesWhereItStoppedWithoutRepeatingRows) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  stop_at_step_100(run);
  EXPECT_FALSE(fs::exists(run + "/model.pt"));
  EXPECT_EQ(Trainer(session(run)).run(), TrainOutcome::kFinished);
  // The stopped session logged its last step too; the resumed one goes on from there.
  EXPECT_EQ(logged_steps(run), (std::vector<double>{40, 80, 100, 120, 160, 200}));
  EXPECT_TRUE(fs::exists(run + "/model.pt"));
}

// A run whose checkpoints/latest went missing after it trained past its first checkpoint is refused, not
// silently started again from step 0 (which dropped its progress.csv rows and would replace model.pt).
TEST(Trainer, ALostLatestIsRefusedNotARestartFromZero) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  stop_at_step_100(run);  // latest at 100, progress to 100 (checkpoints every 80 steps)
  fs::remove_all(run + "/checkpoints/latest");
  const std::string progress = read_file(run + "/progress.csv");
  try {
    Trainer again(session(run));
    ADD_FAILURE() << "restarted without latest";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), run +
                                         "/checkpoints/latest: missing, yet the run trained past its first "
                                         "checkpoint (progress.csv logs it to step 100); put latest back to "
                                         "resume, or choose a new --run-dir");
  }
  EXPECT_EQ(read_file(run + "/progress.csv"), progress);
  const std::string finished = scratch.file("finished");
  EXPECT_EQ(Trainer(session(finished)).run(), TrainOutcome::kFinished);
  fs::remove_all(finished + "/checkpoints/latest");
  EXPECT_THROW(Trainer(session(finished)), UsageError);
}

TEST(Trainer, AnotherConfigIsRefusedNamingTheSettingAndTheRunIsKept) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  EXPECT_EQ(Trainer(session(run)).run(), TrainOutcome::kFinished);
  try {
    Trainer again(session(run, 0.002));
    ADD_FAILURE() << "resumed with another lr";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("lr: 0.002'"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(run + "/model.pt"));
}

// A checkpoints/ that links elsewhere is refused before anything is read, written or removed through it;
// a resume removes only its own staging leftovers (NAME.tmp-PID), never other names with ".tmp-" in them.
TEST(Trainer, CheckpointsAreKeptOnlyInADirectoryOfTheRunsOwn) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  stop_at_step_100(run);
  const std::string shared = scratch.file("shared");
  fs::rename(run + "/checkpoints", shared);
  fs::create_directories(shared + "/cache.tmp-42");
  write_text(shared + "/report.tmp-2024.txt", "keep");
  fs::create_directory_symlink(shared, run + "/checkpoints");
  try {
    Trainer again(session(run));
    ADD_FAILURE() << "resumed through a link";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), run +
                                         "/checkpoints: is a symbolic link; a run keeps its checkpoints in a "
                                         "directory of its own: put a directory there (move what it holds "
                                         "into it) or choose a new --run-dir");
  }
  EXPECT_TRUE(fs::exists(shared + "/cache.tmp-42"));
  EXPECT_TRUE(fs::exists(shared + "/report.tmp-2024.txt"));
  // Moved back, with a leftover of a killed writer and two names that are not one: only the leftover goes.
  fs::remove(run + "/checkpoints");
  fs::rename(shared, run + "/checkpoints");
  fs::create_directories(run + "/checkpoints/latest.tmp-12345");
  EXPECT_EQ(Trainer(session(run)).run(), TrainOutcome::kFinished);
  EXPECT_FALSE(fs::exists(run + "/checkpoints/latest.tmp-12345"));
  EXPECT_TRUE(fs::exists(run + "/checkpoints/cache.tmp-42"));
  EXPECT_TRUE(fs::exists(run + "/checkpoints/report.tmp-2024.txt"));
}

TEST(Trainer, AFailedFirstSessionLeavesNoDirectory) {
  ScratchDir scratch;
  const std::string run = scratch.file("never");
  TrainSession s = session(run);
  s.config.env.name = "no_such_env";  // found once the directory is claimed
  EXPECT_THROW(Trainer(std::move(s)), Error);
  EXPECT_FALSE(fs::exists(run));
}

}  // namespace
}  // namespace ivrl::agents
