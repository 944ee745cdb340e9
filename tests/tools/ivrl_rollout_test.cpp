// ivrl-rollout's command-line contract: the JSON keys, scripted policies, video, and one-line bad-input errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

const std::string kRollout = IVRL_ROLLOUT_PATH;

class IvrlRollout : public ToolTest {
 protected:
  IvrlRollout() : ToolTest(kRollout) {}
};

TEST_F(IvrlRollout, WritesEveryContractKey) {
  const CommandResult result =
      run("--env defend_the_center --policy random --episodes 5 --seed 1 --json " + dir_.file("r.json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string json = slurp(dir_.file("r.json"));
  for (const char* metric : {"score", "episode_tics", "kills", "final_health", "final_ammo", "died", "goal"}) {
    EXPECT_NE(json.find(std::string("\"") + metric + "_mean\": "), std::string::npos) << metric << "\n" << json;
    EXPECT_NE(json.find(std::string("\"") + metric + "_std\": "), std::string::npos) << metric;
  }
  EXPECT_NE(json.find("\"episodes\": 5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"died_mean\": 1,"), std::string::npos) << json;  // death is inevitable in DTC
  EXPECT_NE(json.find("\"goal_mean\": 0,"), std::string::npos) << json;  // and it has no goal
}

TEST_F(IvrlRollout, SameSeedSameResult) {
  run("--env defend_the_line --episodes 3 --seed 7 --json " + dir_.file("a.json"));
  run("--env defend_the_line --episodes 3 --seed 7 --json " + dir_.file("b.json"));
  EXPECT_EQ(slurp(dir_.file("a.json")), slurp(dir_.file("b.json")));
}

TEST_F(IvrlRollout, ScriptedPolicyHoldsItsButtons) {
  // Holding TURN_LEFT+ATTACK in DTC empties the 26 bullets before death.
  const CommandResult result =
      run("--env defend_the_center --policy buttons:TURN_LEFT+ATTACK --episodes 2 --json " + dir_.file("s.json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(slurp(dir_.file("s.json")).find("\"final_ammo_mean\": 0,"), std::string::npos);
}

TEST_F(IvrlRollout, TheTurretShootsWhatItSees) {
  // Random play kills 0.6 monsters per episode in DTC; turning to each visible one and firing uses the ammo.
  const CommandResult result =
      run("--env defend_the_center --policy turret --episodes 3 --seed 1 --json " + dir_.file("t.json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("policy turret"), std::string::npos) << result.out;
  const std::string json = slurp(dir_.file("t.json"));
  const std::size_t at = json.find("\"kills_mean\": ");
  ASSERT_NE(at, std::string::npos) << json;
  EXPECT_GE(std::stod(json.substr(at + 14)), 10.0) << json;
}

TEST_F(IvrlRollout, ButtonsOverrideAndFrameSkip) {
  const CommandResult result =
      run("--env defend_the_center --buttons TURN_LEFT,TURN_RIGHT,ATTACK,MOVE_FORWARD --frame-skip 2 --episodes 1");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("frame skip 2, 16 actions"), std::string::npos) << result.out;
}

TEST_F(IvrlRollout, WritesAVideo) {
  const CommandResult result =
      run("--env defend_the_center --episodes 1 --format rgb --video " + dir_.file("episode.mp4"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_GT(std::filesystem::file_size(dir_.file("episode.mp4")), 10000U);
  // Stacked frames (2 gray planes read as one frame of 2 channels: the RGB branch read a plane past the
  // observation, found by ASan) and a stack of 4 RGB frames: the newest frame is drawn.
  for (const char* frames : {"--set env.frames.stack=2", "--format rgb --set env.frames.gray=false"}) {
    const CommandResult stacked =
        run(std::string("--env defend_the_center --episodes 1 --set env.frames.enabled=true ") + frames + " --video " +
            dir_.file("stacked.mp4"));
    ASSERT_EQ(stacked.exit_code, 0) << frames << ": " << stacked.err;
    EXPECT_GT(std::filesystem::file_size(dir_.file("stacked.mp4")), 1000U) << frames;
  }
  // A relative name with a colon (a time stamp) is a file, not an FFmpeg protocol ("a-1:" was one).
  const CommandResult stamped = run_command(
      "cd " + dir_.path().string() + " && " + binary_ + " --env basic --episodes 1 --video 'a-1:2.mp4'", dir_);
  ASSERT_EQ(stamped.exit_code, 0) << stamped.err;
  EXPECT_GT(std::filesystem::file_size(dir_.file("a-1:2.mp4")), 1000U);
  // CartPole has no pixels: one line before any work (it was a division by zero, SIGFPE).
  expect_bad_input("--env cartpole --episodes 1 --video " + dir_.file("c.mp4"),
                   "--video: env 'cartpole' has no pixel observation to record");
  EXPECT_FALSE(std::filesystem::exists(dir_.file("c.mp4")));
}

TEST_F(IvrlRollout, BadInputIsOneLineAndExitTwo) {
  expect_bad_input("--env defend_the_center --policy greedy", "--policy greedy: unknown policy");
  expect_bad_input("--env cartpole --policy turret", "--policy turret: 'cartpole' is not a first-person scenario");
  expect_bad_input("--env take_cover --policy turret", "--policy turret: the turret policy needs TURN_LEFT");
  expect_bad_input("--env defend_the_center --policy buttons:JUMP", "button 'JUMP' is not in this env's button list");
  expect_bad_input("--env defend_the_center --policy buttons:", "--policy buttons:: a button name is empty");
  expect_bad_input("--env defend_the_center --policy buttons:ATTACK+", "a button name is empty");
  expect_bad_input("--env defend_the_center --policy buttons:ATTACK+ATTACK", "button 'ATTACK' is listed twice");
  expect_bad_input("--env defend_the_center --buttons TURN_LEFT,JUMP", "--buttons TURN_LEFT,JUMP");
  for (const char* list : {"ATTACK,", ",ATTACK", "ATTACK,,TURN_LEFT", "ATTACK,' ',TURN_LEFT"}) {
    expect_bad_input(std::string("--env defend_the_center --buttons ") + list, "a button name is empty");
  }
  expect_bad_input("--env defend_the_center --frame-skip 0", "--frame-skip 0: env.game.frame_skip = 0");
  expect_bad_input("--env defend_the_center --resolution 160", "--resolution 160: expected WIDTHxHEIGHT");
  expect_bad_input("--env defend_the_center --format bgr", "env.game.format = 'bgr'");
  expect_bad_input("--env defend_the_centre", "did you mean 'defend_the_center'?");
  expect_bad_input("--env " + dir_.file("missing.yaml"), "cannot read the scenario file");
  expect_bad_input("--env cartpole --frame-skip 4",
                   "--frame-skip 4: env.game.frame_skip is a setting of the first-person scenarios");
  expect_bad_input("--env defend_the_center --episodes 1 --video /nonexistent-dir/v.mp4", "/nonexistent-dir/v.mp4");
  expect_bad_input("--env defend_the_center --episodes 1 --video " + dir_.file("v.mkv"),
                   "v.mkv: the video is written as MP4; give a name ending in .mp4");
  expect_bad_input("--env defend_the_center --episodes 1 --video " + dir_.file("v"), "give a name ending in .mp4");
  // A setting the env would ignore, and a policy set by --set or a config file, named where it was set.
  expect_bad_input("--env cartpole --set env.game.width=320",
                   "--set env.game.width=320: env.game.width is a setting of the first-person scenarios, and the "
                   "env is cartpole; it would be ignored, so remove it");
  expect_bad_input("--env defend_the_center --set env.cartpole.max_steps=9",
                   "env.cartpole.max_steps is a CartPole setting, and the env is defend_the_center");
  expect_bad_input("--env cartpole --set policy=turret",
                   "--set policy=turret: 'cartpole' is not a first-person scenario");
  write_text(dir_.file("p.yaml"), "episodes: 2\npolicy: buttons:ATTACK+ATTACK\n");
  expect_bad_input("--env defend_the_center --config " + dir_.file("p.yaml"),
                   "p.yaml:2: button 'ATTACK' is listed twice");
}

// The encoder does not report a failed write; a video cut short (here by a file size limit, with SIGXFSZ's
// default action, which the tool ignores) is an error (exit 1) and nothing is left under its name or as a
// temporary.
TEST_F(IvrlRollout, AVideoCutShortIsAnErrorAndLeavesNothing) {
  namespace fs = std::filesystem;
  const CommandResult result = run_command(
      "ulimit -f 40; " + binary_ + " --env defend_the_center --episodes 3 --video " + dir_.file("v.mp4"), dir_);
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("v.mp4: the video file was cut short while it was written"), std::string::npos)
      << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  for (const auto& entry : fs::directory_iterator(dir_.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".mp4"), std::string::npos) << entry.path();
  }
}

// A scenario in which nothing ends an episode (no timeout, nothing that can kill the player) is named after
// kMaxUntimedEpisodeSteps steps instead of playing forever.
TEST_F(IvrlRollout, AnEpisodeThatNeverEndsIsNamed) {
  write_text(dir_.file("endless.yaml"),
             "name: endless\nbuttons: [ATTACK]\nepisode_timeout: 0\nmap:\n  walls:\n"
             "    - polygon: {center: [0, 0], radius: 300, sides: 8}\n"
             "utilities: [{name: kills, quantity: kills}]\n");
  expect_bad_input("--env " + dir_.file("endless.yaml") + " --episodes 1 --json " + dir_.file("e.json"),
                   "endless: an episode went on for 100000 steps without ending; the scenario has no "
                   "episode_timeout and nothing ended it, so give it one");
  EXPECT_FALSE(std::filesystem::exists(dir_.file("e.json")));
}

// Outputs are never written through a link or over what the command reads; a video appears under its name
// only once complete; output lost on standard output is an error; an echoed value stays one escaped line.
TEST_F(IvrlRollout, OutputsAreNeitherLinksNorInputsAndLostOutputIsAnError) {
  namespace fs = std::filesystem;
  write_text(dir_.file("victim.txt"), "precious");
  fs::create_symlink(dir_.file("victim.txt"), dir_.file("link.mp4"));
  expect_bad_input("--env defend_the_center --episodes 1 --video " + dir_.file("link.mp4"), "is a symbolic link");
  EXPECT_EQ(slurp(dir_.file("victim.txt")), "precious");
  fs::create_symlink("/dev/null", dir_.file("null.json"));
  expect_bad_input("--env cartpole --episodes 1 --json " + dir_.file("null.json"), "is a symbolic link");
  EXPECT_TRUE(fs::is_symlink(dir_.file("null.json")));
  const std::string scenario = dir_.file("mine.yaml");
  fs::copy_file(std::string(IVRL_SOURCE_DIR) + "/envs/scenarios/defend_the_center.yaml", scenario);
  expect_bad_input("--env " + scenario + " --episodes 1 --json " + scenario, "which this command reads");
  // The video's temporary is gone once it is in place.
  ASSERT_EQ(run("--env defend_the_center --episodes 1 --video " + dir_.file("v.mp4")).exit_code, 0);
  EXPECT_GT(fs::file_size(dir_.file("v.mp4")), 1000U);
  for (const auto& entry : fs::directory_iterator(dir_.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
  if (fs::is_character_file("/dev/full")) {  // a root without it (a bare chroot) would get a file there
    const CommandResult full = run_command("{ " + binary_ + " --env cartpole --episodes 1 >/dev/full; }", dir_);
    EXPECT_EQ(full.exit_code, 1) << full.err;
    EXPECT_NE(full.err.find("ivrl-rollout: error: cannot write to standard output: No space left on device (free "
                            "some disk space and rerun)"),
              std::string::npos)
        << full.err;
  }
  // Standard output past the file size limit (1 KiB; the help is longer, the error line that follows on the
  // standard error file is not): one line naming the limit, exit 1, not a kill by SIGXFSZ.
  const CommandResult limited = run_command("ulimit -f 1; " + binary_ + " --help >" + dir_.file("out.txt"), dir_);
  EXPECT_EQ(limited.exit_code, 1) << limited.err;
  EXPECT_NE(limited.err.find("cannot write to standard output: File too large (the file size limit, ulimit -f, "
                             "was reached: raise it and rerun)"),
            std::string::npos)
      << limited.err;
  const CommandResult policy = run_command("OMP_WAIT_POLICY=bogus " + binary_ + " --env cartpole", dir_);
  EXPECT_EQ(policy.exit_code, 2) << policy.err;
  EXPECT_NE(policy.err.find("OMP_WAIT_POLICY='bogus': expected ACTIVE or PASSIVE"), std::string::npos) << policy.err;
  expect_bad_input("--env \"$(printf 'defend\\nx')\"",
                   "--env defend\\nx: env.name = 'defend\\nx': contains a control character");
}

TEST_F(IvrlRollout, ScenarioFilesLoadFromAPath) {
  write_text(dir_.file("tiny.yaml"),
             "name: tiny\nbuttons: [ATTACK]\nepisode_timeout: 40\nmap:\n  walls:\n"
             "    - polygon: {center: [0, 0], radius: 300, sides: 8}\n"
             "utilities: [{name: kills, quantity: kills}]\n");
  const CommandResult result = run("--env " + dir_.file("tiny.yaml") + " --episodes 2 --json " + dir_.file("t.json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(slurp(dir_.file("t.json")).find("\"episode_tics_mean\": 40,"), std::string::npos);
  write_text(dir_.file("broken.yaml"), "name: broken\nbuttons: [ATTACK]\nmap: {walls: []}\nutilities: []\nlight: 3\n");
  expect_bad_input("--env " + dir_.file("broken.yaml"), "broken.yaml:");
}

}  // namespace
}  // namespace ivrl::testing
