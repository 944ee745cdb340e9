// ivrl-train and ivrl-eval against hostile or careless use (issue 11): run directories that are not ivrl's,
// two processes on one run, a damaged run, scenario names that escape, a scenario edited after training,
// hand-edited or transplanted checkpoints, utilities that collide with metrics, and unbounded inputs. Each
// is one line and exit 2, and nothing outside the run directory is created or changed.

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/crc32c.h"
#include "core/files.h"
#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

namespace fs = std::filesystem;

class IvrlTrainSafety : public ToolTest {
 protected:
  IvrlTrainSafety() : ToolTest(IVRL_TRAIN_PATH) {}

  // Defend the Center's scenario file with `from` replaced by `to`, written to `name` in the scratch dir.
  std::string scenario(const std::string& name, const std::string& from = "", const std::string& to = "") {
    std::string text = read_file(std::string(IVRL_SOURCE_DIR) + "/envs/scenarios/defend_the_center.yaml");
    if (!from.empty()) {
      const std::size_t at = text.find(from);
      if (at == std::string::npos) throw std::runtime_error("the scenario has no '" + from + "'");
      text.replace(at, from.size(), to);
    }
    const std::string path = dir_.file(name);
    write_text(path, text);
    return path;
  }
  // A short A2C run on `env` into `run` (one update of 16 envs x 5 steps, then another).
  CommandResult train_a2c(const std::string& env, const std::string& run, int steps = 160) {
    return this->run("--algo a2c --env " + env + " --steps " + std::to_string(steps) +
                     " --set eval_episodes=0 --set eval_interval=0 --run-dir " + run);
  }
  // Puts `state` into checkpoint `dir` as an attacker would: meta.yaml's size and checksum made to match.
  static void forge_state(const std::string& dir, const std::string& state) {
    write_text(dir + "/state.pt", state);
    std::string meta = slurp(dir + "/meta.yaml");
    const auto set_line = [&](const std::string& key, const std::string& value) {
      const std::size_t at = meta.find(key + ": ");
      meta.replace(at, meta.find("  #", at) - at, key + ": " + value);
    };
    set_line("state_bytes", std::to_string(state.size()));
    set_line("state_crc32c", std::to_string(crc32c(state)));
    write_text(dir + "/meta.yaml", meta);
  }
  CommandResult eval(const std::string& args) { return run_command(std::string(IVRL_EVAL_PATH) + " " + args, dir_); }
};

// Item 3: the scenario's name becomes a directory name, so it may not climb out of runs/.
// The environment is input too: a wait policy libgomp would not take, or a rendezvous port that is not one,
// is one line and exit 2 before a run directory exists.
TEST_F(IvrlTrainSafety, MalformedEnvironmentVariablesAreRefusedBeforeTheRunDirectory) {
  const std::string run_dir = dir_.file("run");
  const std::string args = " --algo ppo --env cartpole --steps 100 --run-dir " + run_dir;
  // libgomp reads the variable before main and warns on its own ("libgomp: Invalid value ..."); ivrl-train's
  // refusal is the one line of its own.
  const CommandResult omp = run_command("OMP_WAIT_POLICY=bogus " + binary_ + args, dir_);
  EXPECT_EQ(omp.exit_code, 2) << omp.err;
  std::istringstream lines(omp.err);
  int own = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("libgomp: ", 0) == 0 || line.empty()) continue;
    ++own;
    EXPECT_NE(line.find("environment variable OMP_WAIT_POLICY='bogus': expected ACTIVE or PASSIVE"), std::string::npos)
        << line;
  }
  EXPECT_EQ(own, 1) << omp.err;
  testing::expect_bad_input(run_command("MASTER_PORT=abc " + binary_ + args + " --nproc 2", dir_), "MASTER_PORT",
                            "environment variable MASTER_PORT='abc' is not an integer in [1, 65535]");
  EXPECT_FALSE(fs::exists(run_dir));
}

TEST_F(IvrlTrainSafety, ScenarioNamesCannotChooseWhereTheRunIsWritten) {
  const std::string cwd = dir_.file("cwd");
  fs::create_directories(cwd);
  fs::remove_all("/tmp/ivrl-absolute-escape");  // a kept machine's earlier run must not fail this one
  for (const std::string name : {"\"../../../escaped\"", "\"/tmp/ivrl-absolute-escape\"", "\"a/b\"", "\"..\""}) {
    const std::string file = scenario("bad.yaml", "name: defend_the_center", "name: " + name);
    const CommandResult result =
        run_command("cd " + cwd + " && " + binary_ + " --algo a2c --env " + file + " --steps 160", dir_);
    testing::expect_bad_input(result, name, "name '");
  }
  EXPECT_TRUE(fs::is_empty(cwd));
  EXPECT_FALSE(fs::exists(dir_.file("escaped")));
  EXPECT_FALSE(fs::exists("/tmp/ivrl-absolute-escape"));
}

// Item 6: a directory that is not ivrl's (not empty, no marker) is refused and left as it was.
TEST_F(IvrlTrainSafety, ADirectoryThatIsNotARunIsRefusedAndUntouched) {
  const std::string other = dir_.file("photos");
  fs::create_directories(other);
  write_text(other + "/model.pt", "my own model");
  write_text(other + "/eval.json", "{}");
  expect_bad_input("--algo dqn --env cartpole --steps 100 --run-dir " + other, "is not an ivrl run directory");
  EXPECT_EQ(slurp(other + "/model.pt"), "my own model");
  EXPECT_FALSE(fs::exists(other + "/.ivrl-run"));
  EXPECT_FALSE(fs::exists(other + "/config.yaml"));
  expect_bad_input("--algo dqn --env cartpole --steps 100 --run-dir /", "/: is not empty and is not an ivrl run");
  EXPECT_FALSE(fs::exists("/config.yaml"));
  // An empty directory is a new run.
  fs::create_directories(dir_.file("empty"));
  EXPECT_EQ(train_a2c("cartpole", dir_.file("empty")).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir_.file("empty/.ivrl-run")));
}

// Item 4: while one ivrl-train trains in a run directory, a second one on it is refused, naming the first.
TEST_F(IvrlTrainSafety, ASecondProcessOnTheSameRunIsRefused) {
  const std::string run = dir_.file("run");
  const pid_t first = ::fork();
  if (first == 0) {
    ::execl(IVRL_TRAIN_PATH, IVRL_TRAIN_PATH, "--algo", "ppo", "--env", "cartpole", "--steps", "100000000", "--run-dir",
            run.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the first holds the lock (its config.yaml is written right after).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(run + "/config.yaml") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(fs::exists(run + "/config.yaml"));
  const std::string config_before = slurp(run + "/config.yaml");
  expect_bad_input("--algo ppo --env cartpole --steps 100000000 --run-dir " + run,
                   "another ivrl-train (pid " + std::to_string(first) + ") is training in this run directory");
  EXPECT_EQ(slurp(run + "/config.yaml"), config_before);
  ::kill(first, SIGINT);
  int status = 0;
  ::waitpid(first, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  // Once the first has ended, the run resumes.
  const CommandResult resumed = this->run("--algo ppo --env cartpole --steps 100000000 --stop-at 1 --run-dir " + run);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming at step"), std::string::npos) << resumed.err;
}

// A run directory removed under a training process is not recreated half-made (no config.yaml, no
// progress.csv: nothing a rerun could resume) nor reported a success: the trainer stops, exit 1, one line.
TEST_F(IvrlTrainSafety, ARunDirectoryRemovedWhileTrainingIsNotRecreated) {
  const std::string run = dir_.file("run");
  const std::string err = dir_.file("removed.err");
  const pid_t trainer = ::fork();
  if (trainer == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::dup2(::open("/dev/null", O_WRONLY), 1);  // ctest waits on the test's stdout
    // No checkpoint or evaluation writes: the removal below does not race with files being created.
    ::execl(IVRL_TRAIN_PATH, IVRL_TRAIN_PATH, "--algo", "ppo", "--env", "cartpole", "--steps", "100000000", "--set",
            "log_interval=2048", "--set", "checkpoint_interval=1000000000", "--set", "eval_interval=0", "--run-dir",
            run.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait for the first progress row: training is under way.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto lines = [&] {
    const std::string text = fs::exists(run + "/progress.csv") ? slurp(run + "/progress.csv") : std::string();
    return std::count(text.begin(), text.end(), '\n');
  };
  while (lines() < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const bool training = lines() >= 2;
  std::error_code removed;
  if (training) fs::remove_all(run, removed);
  EXPECT_FALSE(removed) << removed.message();
  // It stops at its next progress row (a fraction of a second); a minute means it never noticed.
  int status = 0;
  const auto end_by = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (::waitpid(trainer, &status, WNOHANG) == 0) {
    if (!training || std::chrono::steady_clock::now() > end_by) {
      ::kill(trainer, SIGKILL);
      ::waitpid(trainer, &status, 0);
      FAIL() << (training ? "still training a minute after its run directory was removed" : "no progress rows");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(slurp(err).find(run + ": the run directory was removed or replaced while training in it"),
            std::string::npos)
      << slurp(err);
  EXPECT_FALSE(fs::exists(run));
}

// Item 5: a run whose config.yaml is gone is damaged; it is refused instead of restarting over its files.
TEST_F(IvrlTrainSafety, ARunWithoutItsConfigIsRefusedNotRestarted) {
  const std::string run = dir_.file("run");
  ASSERT_EQ(train_a2c("cartpole", run).exit_code, 0);
  fs::remove(run + "/config.yaml");
  const std::string progress = slurp(run + "/progress.csv");
  const std::string meta = slurp(run + "/checkpoints/latest/meta.yaml");
  expect_bad_input("--algo a2c --env cartpole --steps 160 --set eval_episodes=0 --set eval_interval=0 --run-dir " + run,
                   "but no config.yaml, so the run is damaged");
  EXPECT_EQ(slurp(run + "/progress.csv"), progress);
  EXPECT_EQ(slurp(run + "/checkpoints/latest/meta.yaml"), meta);
}

// Item 7: the scenario's text is part of the run; editing or moving the file afterwards changes nothing.
TEST_F(IvrlTrainSafety, TheRunKeepsTheScenarioItWasTrainedOn) {
  const std::string file = scenario("mine.yaml");
  const std::string run = dir_.file("run");
  ASSERT_EQ(train_a2c(file, run).exit_code, 0);
  EXPECT_EQ(slurp(run + "/scenario.yaml"), slurp(file));
  EXPECT_EQ(slurp(run + "/checkpoints/latest/scenario.yaml"), slurp(file));
  // Five buttons instead of three: 32 actions where the agent has 8.
  scenario("mine.yaml", "buttons: [TURN_LEFT, TURN_RIGHT, ATTACK]",
           "buttons: [TURN_LEFT, TURN_RIGHT, ATTACK, MOVE_LEFT, MOVE_RIGHT]");
  const std::string elsewhere = dir_.file("elsewhere");
  fs::create_directories(elsewhere);
  const CommandResult evaluated =
      run_command("cd " + elsewhere + " && " + IVRL_EVAL_PATH + " --run " + run + " --episodes 1", dir_);
  EXPECT_EQ(evaluated.exit_code, 0) << evaluated.err;
  fs::remove(file);  // moved away: eval and resume do not need it
  const CommandResult moved = eval("--run " + run + " --episodes 1");
  EXPECT_EQ(moved.exit_code, 0) << moved.err;
  scenario("mine.yaml", "health: 1,", "health: 2,");
  const CommandResult resumed = train_a2c(file, run, 240);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("differs from the run's copy; resuming with"), std::string::npos) << resumed.err;
  EXPECT_EQ(slurp(run + "/checkpoints/latest/scenario.yaml"), slurp(run + "/scenario.yaml"));
}

// Item 8: config.yaml and scenario.yaml are covered by the checkpoint's checksums, and a state of another
// shape (here: 32 actions into an 8-action network, its meta made to match) is refused, not evaluated.
TEST_F(IvrlTrainSafety, EditedOrTransplantedCheckpointsAreRefused) {
  const std::string run = dir_.file("run");
  ASSERT_EQ(train_a2c("defend_the_center", run).exit_code, 0);
  const std::string latest = run + "/checkpoints/latest";
  const std::string config = slurp(latest + "/config.yaml");
  std::string edited = config;
  edited.replace(edited.find("frame_skip: 4"), 13, "frame_skip: 2");
  write_text(latest + "/config.yaml", edited);
  testing::expect_bad_input(eval("--run " + run), "", "config.yaml: checksum mismatch");
  write_text(latest + "/config.yaml", config);
  ASSERT_EQ(eval("--run " + run + " --episodes 1").exit_code, 0);

  const std::string wide_run = dir_.file("wide");
  const std::string wide = scenario("wide.yaml", "buttons: [TURN_LEFT, TURN_RIGHT, ATTACK]",
                                    "buttons: [TURN_LEFT, TURN_RIGHT, ATTACK, MOVE_LEFT, MOVE_RIGHT]");
  ASSERT_EQ(train_a2c(wide, wide_run).exit_code, 0);
  const std::string state = slurp(wide_run + "/checkpoints/latest/state.pt");
  forge_state(latest, state);
  testing::expect_bad_input(eval("--run " + run), "", "in the checkpoint where this run has [");

  fs::remove(latest + "/state.pt");
  fs::create_directories(latest + "/state.pt");
  testing::expect_bad_input(eval("--run " + run), "", "state.pt: is not a regular file");
}

// Found by fuzz_checkpoint when state.pt was LibTorch's archive format (a TorchScript module): one file made
// torch throw a jit::ErrorReport that escaped as an internal error, two crashed its importer with SIGSEGV. The
// state is now ivrl's own format (agents/archive.h), and each of them, made to match meta.yaml, is a one-line
// error with exit code 2 from both ivrl-eval and a resuming ivrl-train.
TEST_F(IvrlTrainSafety, StateFilesInAnotherFormatAreOneLineErrors) {
  const std::string run = dir_.file("run");
  ASSERT_EQ(train_a2c("cartpole", run).exit_code, 0);
  const std::string latest = run + "/checkpoints/latest";
  const std::string fuzz = std::string(IVRL_SOURCE_DIR) + "/tests/fuzz/";
  for (const std::string file :
       {"known_torch_crashes/jit_error_report.pt", "known_torch_crashes/jit_parse_class_constant_segv.pt",
        "known_torch_crashes/second_segv.pt"}) {
    SCOPED_TRACE(file);
    const std::string state = read_file(fuzz + file).substr(1);  // the harness's first byte picks the loop
    forge_state(latest, state);
    testing::expect_bad_input(eval("--run " + run), "", "state.pt: not an ivrl state file (no IVRLSTAT header");
    expect_bad_input(
        "--algo a2c --env cartpole --steps 320 --set eval_episodes=0 --set eval_interval=0 --run-dir " + run,
        "state.pt: not an ivrl state file (no IVRLSTAT header");
  }
}

// A novelty run's checkpoint whose state (checksums made to match) was written without the bonus: resuming is
// one line naming the missing part and the fix, exit 2, and the run's files stay as they were.
TEST_F(IvrlTrainSafety, ANoveltyRunsStateWithoutTheBonusIsRefusedOnResume) {
  const std::string common = " --algo ppo --env cartpole --set eval_episodes=0 --set eval_interval=0 --run-dir ";
  const std::string plain = dir_.file("plain");
  const std::string novelty = dir_.file("novelty");
  ASSERT_EQ(this->run("--steps 2048" + common + plain).exit_code, 0);
  ASSERT_EQ(this->run("--steps 2048 --set ac.novelty=0.5" + common + novelty).exit_code, 0);
  const std::string latest = novelty + "/checkpoints/latest";
  forge_state(latest, slurp(plain + "/checkpoints/latest/state.pt"));
  const std::string progress = slurp(novelty + "/progress.csv");
  const std::string meta = slurp(latest + "/meta.yaml");
  expect_bad_input("--steps 4096 --set ac.novelty=0.5" + common + novelty,
                   "state.pt: does not fit this run (checkpoint has no 'novelty'); use a new --run-dir");
  EXPECT_EQ(slurp(novelty + "/progress.csv"), progress);
  EXPECT_EQ(slurp(latest + "/meta.yaml"), meta);
}

// Item 11: a utility named like a metric would make two columns of one name.
TEST_F(IvrlTrainSafety, UtilitiesThatCollideWithMetricsOrAreNotNamesAreRefused) {
  const std::string loss = scenario("loss.yaml", "{name: kills,", "{name: loss,");
  expect_bad_input("--algo a2c --env " + loss + " --steps 160 --run-dir " + dir_.file("r1"),
                   "its utility 'loss' makes the progress.csv column 'needs_loss'");
  for (const std::string name : {"\"a,b\"", "'a\"b'", "\"a\\nb\""}) {
    const std::string bad = scenario("bad.yaml", "{name: kills,", "{name: " + name + ",");
    expect_bad_input("--algo a2c --env " + bad + " --steps 160 --run-dir " + dir_.file("r2"), "utilities[3]: name '");
  }
  EXPECT_FALSE(fs::exists(dir_.file("r1")));
  EXPECT_FALSE(fs::exists(dir_.file("r2")));
}

// Item 9: sizes are bounded before anything is allocated or written.
TEST_F(IvrlTrainSafety, SizesAreBoundedBeforeAnythingIsWritten) {
  const std::string run = dir_.file("never");
  expect_bad_input("--algo ppo --env defend_the_center --num-envs 4096 --run-dir " + run,
                   "this run would allocate about");
  expect_bad_input("--algo dqn --env defend_the_center --set dqn.buffer_size=100000000 --run-dir " + run,
                   "lower dqn.buffer_size (now 100000000)");
  expect_bad_input("--algo ppo --env cartpole --set ac.mlp_hidden=[65536,65536,65536] --run-dir " + run,
                   "lower the network");
  expect_bad_input("--algo ppo --env cartpole --config /dev/zero --run-dir " + run, "/dev/zero: is not a regular file");
  expect_bad_input("--algo ppo --env cartpole --config " + dir_.path().string() + " --run-dir " + run,
                   "is not a regular file (a directory)");
  const std::string huge = scenario("huge.yaml", "polygon: {center: [0, 0], radius: 800, sides: 16}",
                                    "loop: [[-1000000, -1000000], [1000000, -1000000], [1000000, 1000000], "
                                    "[-1000000, 1000000]]");
  expect_bad_input("--algo a2c --env " + huge + " --steps 160 --run-dir " + run, "is outside the map range");
  expect_bad_input("--algo ppo --env cartpole --run-dir " + std::string(300, 'x'), "a name of 300 bytes");
  EXPECT_FALSE(fs::exists(run));
}

// Item 10: empty values, directories as configs, duplicate keys, second documents and settings the run would
// ignore are refused instead of silently meaning something else.
TEST_F(IvrlTrainSafety, EmptyDuplicateAndIgnoredSettingsAreRefused) {
  const std::string run = dir_.file("never");
  for (const char* flag : {"--steps", "--seed", "--config", "--device", "--preset", "--num-envs", "--set"}) {
    expect_bad_input("--algo ppo --env cartpole --run-dir " + run + " " + flag + " ''",
                     std::string(flag) + ": the value is empty");
  }
  expect_bad_input("--algo '' --env cartpole --run-dir " + run, "--algo: the value is empty");
  expect_bad_input("--algo ppo --env '' --run-dir " + run, "--env: the value is empty");
  expect_bad_input("--algo ppo --env cartpole --run-dir ''", "--run-dir: the value is empty");
  write_text(dir_.file("dup.yaml"), "steps: 10\nsteps: 20\n");
  expect_bad_input("--algo ppo --env cartpole --config " + dir_.file("dup.yaml") + " --run-dir " + run,
                   "key 'steps' appears twice");
  write_text(dir_.file("two.yaml"), "steps: 10\n---\nsteps: 20\n");
  expect_bad_input("--algo ppo --env cartpole --config " + dir_.file("two.yaml") + " --run-dir " + run,
                   "a second YAML document");
  expect_bad_input("--algo ppo --env cartpole --set dqn.lr=0.1 --run-dir " + run, "dqn.lr is a DQN-family setting");
  expect_bad_input("--algo dqn --env cartpole --set ac.lr=0.1 --run-dir " + run, "ac.lr is an actor-critic setting");
  expect_bad_input("--algo ppo --env cartpole --set env.game.frame_skip=2 --run-dir " + run, "the env is cartpole");
  expect_bad_input("--algo ppo --env cartpole --set \"$(printf 'ac.optimizer=ad\\033[2Jam')\" --run-dir " + run,
                   "'ad\\x1b[2Jam': contains a control character");
  EXPECT_FALSE(fs::exists(run));
}

// A full disk is the machine's failure, not bad input: exit 1, with the previous checkpoints/latest intact.
// The disk is a 1 MiB tmpfs in a private mount namespace (root only; skipped elsewhere), filled up to its last
// 64 kB after a first session wrote latest.
TEST_F(IvrlTrainSafety, AFullDiskExitsOneAndKeepsLatest) {
  if (::geteuid() != 0 || run_command("unshare -m true", dir_).exit_code != 0) {
    GTEST_SKIP() << "needs root and mount namespaces to mount a small tmpfs";
  }
  const std::string disk = dir_.file("disk");
  fs::create_directories(disk);
  const std::string train = std::string(IVRL_TRAIN_PATH) +
                            " --algo dqn --env cartpole --set eval_episodes=0 --set eval_interval=0 "
                            "--set dqn.learning_starts=100000 --set checkpoint_interval=500 --run-dir " +
                            disk + "/run --steps ";
  const CommandResult result =
      run_command("unshare -m sh -c 'mount -t tmpfs -o size=1m tmpfs " + disk + " && " + train +
                      "500 2>/dev/null && cp -r " + disk + "/run " + dir_.file("before") + " && (yes > " + disk +
                      "/filler 2>/dev/null; truncate -s -64K " + disk + "/filler) && " + train +
                      "5000; status=$?; cp -r " + disk + "/run " + dir_.file("after") + "; exit $status'",
                  dir_);
  ASSERT_TRUE(fs::exists(dir_.file("before/checkpoints/latest/meta.yaml"))) << result.err;
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("No space left on device"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("error:"), std::string::npos) << result.err;
  EXPECT_EQ(slurp(dir_.file("after/checkpoints/latest/meta.yaml")),
            slurp(dir_.file("before/checkpoints/latest/meta.yaml")));
  EXPECT_EQ(slurp(dir_.file("after/checkpoints/latest/state.pt")),
            slurp(dir_.file("before/checkpoints/latest/state.pt")));
}

// The file size limit (ulimit -f) reached while a checkpoint is written, with SIGXFSZ's default action (which
// would kill the process mid-write): exit 1, one line naming the limit, latest intact, no temporary left
// anywhere in the run, and a rerun without the limit resumes from latest to the end.
TEST_F(IvrlTrainSafety, TheFileSizeLimitExitsOneAndTheRunResumes) {
  const std::string run = dir_.file("run");
  const std::string train = std::string(IVRL_TRAIN_PATH) +
                            " --algo dqn --env cartpole --set eval_episodes=0 --set eval_interval=0 "
                            "--set checkpoint_interval=500 --set dqn.learning_starts=100000 --run-dir " +
                            run + " --steps ";
  ASSERT_EQ(run_command(train + "500", dir_).exit_code, 0);
  const std::string latest = slurp(run + "/checkpoints/latest/state.pt");
  // Past the first checkpoint's state (the replay it holds grows with the steps) and below the next one's.
  const std::size_t limit_kib = latest.size() / 1024 + 8;
  const CommandResult limited =
      run_command("ulimit -f " + std::to_string(limit_kib) + "; exec " + train + "20000", dir_);
  EXPECT_EQ(limited.exit_code, 1) << limited.err;
  EXPECT_NE(limited.err.find("File too large (the file size limit, ulimit -f, was reached: raise it"),
            std::string::npos)
      << limited.err;
  const std::string error = limited.err.substr(limited.err.find("ivrl-train: error:"));  // after the banner
  EXPECT_EQ(std::count(error.begin(), error.end(), '\n'), 1) << limited.err;
  EXPECT_EQ(slurp(run + "/checkpoints/latest/state.pt"), latest);
  for (const auto& entry : fs::recursive_directory_iterator(run)) {
    EXPECT_EQ(entry.path().filename().string().find("tmp"), std::string::npos) << entry.path();
  }
  // A progress row cut short by the limit (this run's fell elsewhere) is dropped on resume, not misread.
  std::ofstream(run + "/progress.csv", std::ios::app) << "999999,0.5";
  const CommandResult resumed = run_command(train + "20000", dir_);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(slurp(run + "/checkpoints/latest/meta.yaml").find("\nsteps: 20000 "), std::string::npos);
  EXPECT_EQ(slurp(run + "/progress.csv").find("999999"), std::string::npos);
}

// A progress.csv whose header was cut short (a full disk or the file size limit before its first newline), or
// that is empty, is started again on resume, not refused as malformed.
TEST_F(IvrlTrainSafety, AProgressHeaderCutShortIsWrittenAgainOnResume) {
  const std::string run = dir_.file("run");
  const std::string train =
      "--algo dqn --env cartpole --set eval_episodes=0 --set eval_interval=0 "
      "--set checkpoint_interval=500 --set log_interval=100 --run-dir " +
      run + " --steps ";
  ASSERT_EQ(this->run(train + "500").exit_code, 0);
  const std::string progress = slurp(run + "/progress.csv");
  const std::string header = progress.substr(0, progress.find('\n') + 1);
  int steps = 500;
  for (const std::string& cut : {header.substr(0, 6), std::string()}) {
    write_text(run + "/progress.csv", cut);
    steps += 500;
    const CommandResult resumed = this->run(train + std::to_string(steps));
    EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
    const std::string after = slurp(run + "/progress.csv");
    EXPECT_EQ(after.substr(0, header.size()), header) << after;
  }
}

// Item 12: a DQN checkpoint holds the replay slots written so far, not the whole preallocated buffer.
TEST_F(IvrlTrainSafety, DqnCheckpointsHoldOnlyTheFilledReplay) {
  const std::string run = dir_.file("run");
  const CommandResult result = this->run(
      "--algo dqn --env defend_the_center --steps 2000 --set eval_episodes=0 --set eval_interval=0 "
      "--set dqn.buffer_size=100000 --set dqn.learning_starts=1000 --run-dir " +
      run);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // 2001 frames of 4x84x84 / 4 = 7056 bytes each (plus the network) where the whole buffer holds 100000.
  const auto bytes = fs::file_size(run + "/checkpoints/latest/state.pt");
  EXPECT_LT(bytes, 60'000'000U);
  EXPECT_GT(bytes, 2000U * 7056U);
}

}  // namespace
}  // namespace ivrl::testing
