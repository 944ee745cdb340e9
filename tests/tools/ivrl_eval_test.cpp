// ivrl-eval's contract: a run or a checkpoint in, the stored config rebuilds env and network, a table and
// the JSON out, an MP4 with the needs panel on request; bad input is one line and exit 2.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "core/crc32c.h"
#include "core/files.h"
#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

namespace fs = std::filesystem;

class IvrlEval : public ToolTest {
 protected:
  IvrlEval() : ToolTest(IVRL_EVAL_PATH) {}
  std::string train(const std::string& args) {
    const std::string run = dir_.file("run");
    const CommandResult result = run_command(std::string(IVRL_TRAIN_PATH) + " " + args + " --run-dir " + run, dir_);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return run;
  }
};

TEST_F(IvrlEval, EvaluatesARunFromItsStoredConfigAndRecordsTheNeedsPanel) {
  const std::string run = train(
      "--algo iv-a2c --env defend_the_center --steps 1200 --set num_envs=4 --set eval_episodes=0 "
      "--set eval_interval=600 --set eval_periodic_episodes=1");
  ASSERT_TRUE(fs::exists(run + "/checkpoints/best/meta.yaml"));
  const std::string json = dir_.file("eval.json");
  const std::string video = dir_.file("agent.mp4");
  const CommandResult result =
      this->run("--run " + run + " --episodes 2 --seed 3 --json " + json + " --video " + video);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("checkpoints/best"), std::string::npos) << result.err;
  EXPECT_NE(result.out.find("score"), std::string::npos) << result.out;
  const std::string summary = slurp(json);
  for (const char* key :
       {"\"score_mean\"", "\"kills_mean\"", "\"died_std\"", "\"episodes\": 2", "\"algo\": \"iv-a2c\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key << "\n" << summary;
  }
  ASSERT_TRUE(fs::exists(video));
  EXPECT_GT(fs::file_size(video), 10000U);
  EXPECT_NE(result.out.find("x336"), std::string::npos) << result.out;  // the view scaled to 336 rows

  const CommandResult epsilon = this->run("--checkpoint " + run + "/checkpoints/latest --episodes 1 --epsilon 0.5");
  EXPECT_EQ(epsilon.exit_code, 0) << epsilon.err;
  EXPECT_NE(epsilon.out.find("greedy, epsilon 0.5"), std::string::npos) << epsilon.out;

  const CommandResult sampled = this->run("--run " + run + " --episodes 1 --actions sample --json " + json);
  EXPECT_EQ(sampled.exit_code, 0) << sampled.err;
  EXPECT_NE(sampled.out.find("1 episodes, sampled"), std::string::npos) << sampled.out;
  EXPECT_NE(slurp(json).find("\"actions\": \"sample\""), std::string::npos) << slurp(json);
}

// Ctrl-C during the episodes ends them at once: exit 130, one line, and nothing left behind (the staged
// video's temporary was left at tens of MB when the signal killed the process).
TEST_F(IvrlEval, AnInterruptedEvaluationWritesNothing) {
  const std::string run = train(
      "--algo ppo --env defend_the_center --steps 256 --num-envs 2 --set ac.n_steps=128 "
      "--set eval_interval=0 --set eval_episodes=0");
  fs::create_directories(dir_.file("out"));
  const pid_t pid = spawn_program(
      IVRL_EVAL_PATH,
      {"--run", run, "--episodes", "100000", "--json", dir_.file("out/e.json"), "--video", dir_.file("out/e.mp4")},
      dir_.file("err.txt"));
  // The staged video appears once the episodes are about to start (the stop handler is installed there).
  const auto staged = [&] {
    for (const auto& entry : fs::directory_iterator(dir_.file("out"))) {
      if (entry.path().filename().string().find(".tmp-") != std::string::npos) return true;
    }
    return false;
  };
  for (int i = 0; i < 1200 && !staged(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!staged()) {
    ::kill(pid, SIGKILL);
    wait_exit(pid);
    FAIL() << "no staged video within 60 s: " << slurp(dir_.file("err.txt"));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  const std::string err = slurp(dir_.file("err.txt"));
  EXPECT_NE(err.find("ivrl-eval: error: interrupted by signal 2 after "), std::string::npos) << err;
  EXPECT_NE(err.find(" of 100000 episodes; nothing was written"), std::string::npos) << err;
  EXPECT_TRUE(fs::is_empty(dir_.file("out")));
}

TEST_F(IvrlEval, BadInputIsOneLine) {
  expect_bad_input("--episodes 2", "give --run DIR or --checkpoint PATH");
  expect_bad_input("--run " + dir_.file("nothing"), "no such run directory");
  fs::create_directories(dir_.file("empty"));
  expect_bad_input("--run " + dir_.file("empty"), "holds no checkpoints/best or checkpoints/latest");
  const std::string run = train("--algo dqn --env cartpole --steps 300 --set eval_interval=0 --set eval_episodes=0");
  expect_bad_input("--run " + run + " --epsilon 2", "--epsilon 2");
  expect_bad_input("--run " + run + " --actions best", "--actions best");
  expect_bad_input("--run " + run + " --actions sample", "--actions sample: dqn has no action distribution");
  // A bad output path is reported before any episode is played.
  expect_bad_input("--run " + run + " --episodes 1000000 --json /nonexistent/x.json",
                   "--json /nonexistent/x.json: directory /nonexistent does not exist");
  expect_bad_input("--run " + run + " --json " + dir_.path().string(), "is a directory");
  // A video named for another container (the encoder would write it whole as that) is refused up front.
  expect_bad_input("--run " + run + " --episodes 1000000 --video " + dir_.file("v.avi"),
                   "--video " + dir_.file("v.avi") + ": the video is written as MP4; give a name ending in .mp4");
  EXPECT_FALSE(fs::exists(dir_.file("v.avi")));
  // Nor over what it reads or the run's own results.
  const std::string meta_before = read_file(run + "/checkpoints/latest/meta.yaml");
  expect_bad_input("--run " + run + " --json " + run + "/checkpoints/latest/meta.yaml", "which this command reads");
  expect_bad_input("--run " + run + " --json " + run + "/eval.json", "which this command reads");
  expect_bad_input("--run " + run + " --video " + run + "/checkpoints/latest/v.mp4", "which this command reads");
  EXPECT_EQ(read_file(run + "/checkpoints/latest/meta.yaml"), meta_before);
  // A checkpoint given by path protects its run's files as --run does (the event file too), and one output
  // never replaces the other.
  const std::string config_before = read_file(run + "/config.yaml");
  const std::string latest = run + "/checkpoints/latest";
  expect_bad_input("--checkpoint " + latest + " --json " + run + "/config.yaml", "which this command reads");
  expect_bad_input("--checkpoint " + latest + " --json " + run + "/.ivrl-run", "which this command reads");
  expect_bad_input("--checkpoint " + latest + "/ --json " + run + "/model.pt", "which this command reads");
  for (const auto& entry : fs::directory_iterator(run)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("events.out.tfevents.", 0) != 0) continue;
    expect_bad_input("--run " + run + " --json " + entry.path().string(), "which this command reads");
    expect_bad_input("--checkpoint " + latest + " --json " + entry.path().string(), "which this command reads");
  }
  EXPECT_EQ(read_file(run + "/config.yaml"), config_before);
  expect_bad_input("--run " + run + " --json " + dir_.file("a.mp4") + " --video " + dir_.file("a.mp4"),
                   "the same file, so one would replace the other");
  const std::string meta_path = run + "/checkpoints/latest/meta.yaml";
  const std::string meta = read_file(meta_path);
  std::string other = meta;
  other.replace(other.find("num_actions: 2"), 14, "num_actions: 3");
  write_file_atomic(meta_path, other);  // as if the env had changed since training
  expect_bad_input("--run " + run, "written for cartpole with observations [4], 3 actions");
  write_file_atomic(meta_path, meta);
  // A config edited to describe huge networks, its size and checksum made to match: refused before the
  // networks are allocated (17 GB here), naming the inconsistency.
  const std::string config_path = run + "/checkpoints/latest/config.yaml";
  const std::string config = read_file(config_path);
  std::string huge = config;
  huge.replace(huge.find("mlp_hidden: [128, 128]"), 22, "mlp_hidden: [65536, 65536]");  // the DQN encoder's
  std::string forged = meta;
  const auto set_line = [&](const std::string& key, const std::string& value) {
    const std::size_t at = forged.find(key + ": ");
    forged.replace(at, forged.find("  #", at) - at, key + ": " + value);
  };
  set_line("config_bytes", std::to_string(huge.size()));
  set_line("config_crc32c", std::to_string(crc32c(huge)));
  write_file_atomic(config_path, huge);
  write_file_atomic(meta_path, forged);
  expect_bad_input("--run " + run, "config.yaml: describes networks of about");
  write_file_atomic(config_path, config);
  write_file_atomic(meta_path, meta);
  const std::string state = run + "/checkpoints/latest/state.pt";
  std::string bytes = read_file(state);
  bytes[bytes.size() / 3] = static_cast<char>(bytes[bytes.size() / 3] ^ 1);
  write_file_atomic(state, bytes);
  expect_bad_input("--run " + run, "checksum mismatch");
}

}  // namespace
}  // namespace ivrl::testing
