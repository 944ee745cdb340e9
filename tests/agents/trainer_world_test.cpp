// Trainers of a data-parallel world (forked ranks on 127.0.0.1, agents/trainer.h): one run directory written
// by rank 0 with all-ranks progress, every rank's state in checkpoints/latest with bit-identical networks and
// optimizers, an exact resume of a stopped world, and refusals of another world size or config.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <map>
#include <string>

#include "agents/archive.h"
#include "agents/checkpoint.h"
#include "agents/distributed.h"
#include "agents/trainer.h"
#include "core/config.h"
#include "core/csv_reader.h"
#include "core/error.h"
#include "core/files.h"
#include "core/json_reader.h"
#include "core/rank_launcher.h"
#include "envs/registry.h"
#include "networks/device.h"
#include "tests/agents/ranks.h"
#include "tests/test_support.h"

namespace ivrl::agents {
namespace {

namespace fs = std::filesystem;
using ivrl::testing::place_of;
using ivrl::testing::run_ranks;
using ivrl::testing::ScratchDir;

// A 256-step session of `algo` on CartPole (per rank) logging every 64 steps, into `path`.
TrainSession session(const std::string& algo, const std::string& path, double lr = 0.001) {
  networks::configure_torch(1);
  TrainSession s;
  TrainConfig& c = s.config;
  ConfigSchema schema;
  c.describe(schema);
  c.algo = algo;
  c.env.name = "cartpole";
  c.num_envs = 2;
  c.steps = 256;
  c.log_interval = 64;
  c.checkpoint_interval = 128;
  c.eval_interval = 0;
  c.eval_episodes = 2;
  c.ac.n_steps = 16;
  c.ac.mlp_hidden = {8};
  c.ac.hidden = 0;
  c.ac.lr = lr;
  c.dqn.mlp_hidden = {8};
  c.dqn.hidden = 0;
  c.dqn.learning_starts = 32;
  c.dqn.buffer_size = 512;
  c.dqn.target_update_interval = 64;
  c.dqn.lr = lr;
  c.apply_algorithm();
  s.config_yaml = to_yaml(schema);
  s.spec = envs::make_env_factory(c.env)(0)->spec();
  s.run_path = path;
  return s;
}

// Trains `s` as rank `rank` of a world of 2 on `port`; returns 0 for `expected`, else 10 + the outcome.
int train_rank(TrainSession s, int rank, int port, TrainOutcome expected = TrainOutcome::kFinished) {
  ProcessGroupOptions options;
  options.timeout = std::chrono::seconds(30);
  ProcessGroup group(ivrl::testing::place_of(rank, 2, port), options);
  s.group = &group;
  const TrainOutcome outcome = Trainer(std::move(s)).run();
  return outcome == expected ? 0 : 10 + static_cast<int>(outcome);
}

Archive state_of(const std::string& path) {
  return Archive::from_bytes(read_file(path));
}

// True when `a` and `b` hold the same keys with bit-identical tensors, recursively.
bool same_tensors(const Archive& a, const Archive& b) {
  if (a.keys() != b.keys()) return false;
  for (const std::string& key : a.keys()) {
    if (a.has_child(key)) {
      if (!b.has_child(key) || !same_tensors(a.child(key), b.child(key))) return false;
    } else if (!torch::equal(a.tensor(key), b.tensor(key))) {
      return false;
    }
  }
  return true;
}

std::vector<double> logged_steps(const std::string& run) {
  const CsvTable table = parse_csv_numbers(read_file(run + "/progress.csv"), "progress.csv");
  std::vector<double> steps;
  for (const auto& row : table.rows) steps.push_back(row[0]);
  return steps;
}

TEST(TrainerWorld, TwoRanksWriteOneRunWithBitIdenticalNetworksAndEveryRanksState) {
  for (const std::string algo : {"a2c", "dqn"}) {
    ScratchDir scratch;
    const std::string run = scratch.file("run");
    const int port = free_local_port();
    const std::vector<int> codes = run_ranks(2, [&](int rank) { return train_rank(session(algo, run), rank, port); });
    ASSERT_EQ(codes, (std::vector<int>{0, 0})) << algo;
    // progress.csv counts both ranks' steps; rank 1 wrote nothing of its own.
    EXPECT_EQ(logged_steps(run), (std::vector<double>{128, 256, 384, 512})) << algo;
    const std::string latest = run + "/checkpoints/latest";
    const CheckpointMeta meta = verify_checkpoint(latest);
    EXPECT_EQ(meta.world_size, 2);
    EXPECT_EQ(meta.steps, 256);
    const Archive zero = state_of(latest + "/state.pt");
    const Archive one = Archive::from_bytes(read_rank_states(latest, meta).at(0));
    EXPECT_TRUE(same_tensors(zero.child("agent").child("network"), one.child("agent").child("network"))) << algo;
    EXPECT_TRUE(same_tensors(zero.child("agent").child("optimizer"), one.child("agent").child("optimizer"))) << algo;
    // ... while each rank stepped envs of its own seed.
    EXPECT_FALSE(same_tensors(zero, one)) << algo;
    const std::map<std::string, double> eval = read_json_numbers(run + "/eval.json");
    EXPECT_EQ(eval.at("world_size"), 2);
    EXPECT_EQ(eval.at("steps"), 512);
    EXPECT_GT(eval.at("gradient_allreduce_seconds"), 0);
    EXPECT_LE(eval.at("gradient_allreduce_seconds"), eval.at("update_seconds"));
    EXPECT_FALSE(fs::exists(run + "/checkpoints/latest/state-rank2.pt"));
  }
}

// The exploration bonus is part of what a world trains as one: its random target starts alike on every rank
// (rank 0's) and its predictor steps on gradients averaged over the ranks (each normalises its own inputs).
TEST(TrainerWorld, TheNoveltyBonusNetworksAreAlikeOnEveryRank) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  const int port = free_local_port();
  const std::vector<int> codes = run_ranks(2, [&](int rank) {
    TrainSession s = session("ppo", run);
    s.config.ac.novelty = 0.02;
    return train_rank(std::move(s), rank, port);
  });
  ASSERT_EQ(codes, (std::vector<int>{0, 0}));
  const std::string latest = run + "/checkpoints/latest";
  const CheckpointMeta meta = verify_checkpoint(latest);
  const Archive zero = state_of(latest + "/state.pt");
  const Archive one = Archive::from_bytes(read_rank_states(latest, meta).at(0));
  ASSERT_TRUE(zero.has_child("novelty")) << "no bonus in the checkpoint";
  const Archive& a = zero.child("novelty");
  const Archive& b = one.child("novelty");
  EXPECT_TRUE(same_tensors(a.child("networks"), b.child("networks")));
  EXPECT_TRUE(same_tensors(a.child("optimizer"), b.child("optimizer")));
  EXPECT_FALSE(same_tensors(a.child("obs_moments"), b.child("obs_moments")));  // each rank's own inputs
}

TEST(TrainerWorld, ADamagedOrMissingRankStateIsACheckpointErrorNamingTheFile) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  const int port = free_local_port();
  ASSERT_EQ(run_ranks(2, [&](int rank) { return train_rank(session("a2c", run), rank, port); }),
            (std::vector<int>{0, 0}));
  const std::string rank1 = run + "/checkpoints/latest/state-rank1.pt";
  std::string bytes = read_file(rank1);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 1);
  ivrl::testing::write_text(rank1, bytes);
  try {
    verify_checkpoint(run + "/checkpoints/latest");
    ADD_FAILURE() << "a flipped bit passed";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("state-rank1.pt: checksum mismatch"), std::string::npos) << e.what();
  }
  // meta.yaml claiming more ranks than it lists states for (an edited or hostile file).
  const std::string meta_path = run + "/checkpoints/latest/meta.yaml";
  const std::string meta = read_file(meta_path);
  std::string edited = meta;
  edited.replace(edited.find("world_size: 2"), 13, "world_size: 3");
  ivrl::testing::write_text(meta_path, edited);
  try {
    verify_checkpoint(run + "/checkpoints/latest");
    ADD_FAILURE() << "a world size without its rank states passed";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("world_size 3 but 1 rank_state_bytes"), std::string::npos) << e.what();
  }
  ivrl::testing::write_text(meta_path, meta);
  fs::remove(rank1);
  try {
    verify_checkpoint(run + "/checkpoints/latest");
    ADD_FAILURE() << "a missing rank state passed";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("state-rank1.pt: missing"), std::string::npos) << e.what();
  }
}

TEST(TrainerWorld, AStoppedWorldResumesToTheParametersOfAnUninterruptedOne) {
  ScratchDir scratch;
  const std::string whole = scratch.file("whole");
  const std::string halves = scratch.file("halves");
  int port = free_local_port();
  ASSERT_EQ(run_ranks(2, [&](int rank) { return train_rank(session("a2c", whole), rank, port); }),
            (std::vector<int>{0, 0}));
  port = free_local_port();
  ASSERT_EQ(run_ranks(2,
                      [&](int rank) {
                        TrainSession s = session("a2c", halves);
                        s.stop_at = 96;
                        return train_rank(std::move(s), rank, port, TrainOutcome::kStopped);
                      }),
            (std::vector<int>{0, 0}));
  EXPECT_FALSE(fs::exists(halves + "/model.pt"));
  EXPECT_EQ(read_checkpoint_meta(halves + "/checkpoints/latest").steps, 96);

  // Another world size is refused, naming both, and the run is kept.
  try {
    Trainer alone(session("a2c", halves));
    ADD_FAILURE() << "a lone process resumed a 2-rank run";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("holds the states of 2 rank(s) and this run has 1; resume with the same "
                                         "world size (--nproc 2"),
              std::string::npos)
        << e.what();
  }
  port = free_local_port();
  ASSERT_EQ(run_ranks(2, [&](int rank) { return train_rank(session("a2c", halves), rank, port); }),
            (std::vector<int>{0, 0}));
  for (const std::string file : {"state.pt", "state-rank1.pt"}) {
    const Archive a = state_of(whole + "/checkpoints/latest/" + file);
    const Archive b = state_of(halves + "/checkpoints/latest/" + file);
    EXPECT_TRUE(same_tensors(a.child("agent"), b.child("agent"))) << file;
  }
  EXPECT_EQ(logged_steps(halves), (std::vector<double>{128, 192, 256, 384, 512}));
}

TEST(TrainerWorld, ARankWithAnotherConfigIsRefusedAndRank0LeavesNoRun) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  const int port = free_local_port();
  const std::vector<int> codes =
      run_ranks(2, [&](int rank) { return train_rank(session("a2c", run, rank == 0 ? 0.001 : 0.002), rank, port); });
  EXPECT_EQ(codes, (std::vector<int>{kExitFailure, kExitBadInput}));
  EXPECT_FALSE(fs::exists(run + "/config.yaml"));
}

// Ranks that drift apart (here rank 1 steps with another learning rate, set past the config the ranks
// compare) are caught before checkpoints/latest is written: its resume would have given other parameters
// on every rank than those trained.
TEST(TrainerWorld, RanksWhoseParametersDifferStopBeforeACheckpoint) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  const int port = free_local_port();
  const std::vector<int> codes = run_ranks(2, [&](int rank) {
    TrainSession s = session("a2c", run);
    if (rank == 1) s.config.ac.lr = 0.01;  // the config text stays the shared one
    return train_rank(std::move(s), rank, port);
  });
  EXPECT_EQ(codes, (std::vector<int>{kExitFailure, kExitFailure}));
  EXPECT_FALSE(fs::exists(run + "/checkpoints/latest"));
  EXPECT_FALSE(fs::exists(run + "/model.pt"));
}

// --stop-at is not part of the config, yet a rank that stopped alone would leave the others in a collective
// it never joins (Gloo then aborted the process): it is compared like the config.
TEST(TrainerWorld, RanksWithAnotherStopAtAreRefused) {
  ScratchDir scratch;
  const std::string run = scratch.file("run");
  const int port = free_local_port();
  const std::vector<int> codes = run_ranks(2, [&](int rank) {
    TrainSession s = session("a2c", run);
    if (rank == 1) s.stop_at = 96;
    return train_rank(std::move(s), rank, port);
  });
  EXPECT_EQ(codes, (std::vector<int>{kExitFailure, kExitBadInput}));
  EXPECT_FALSE(fs::exists(run + "/config.yaml"));
}

}  // namespace
}  // namespace ivrl::agents
