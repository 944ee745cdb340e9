#include "core/run_dir.h"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;
using ivrl::testing::write_text;

std::string claim_error(const std::string& path) {
  try {
    RunDir::claim(path);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(RunDir, CreatesNestedDirectoriesMarksThemAndNamesContractFiles) {
  ScratchDir scratch;
  const std::string path = scratch.file("runs/dqn/seed0");
  const RunDir run = RunDir::claim(path);
  EXPECT_TRUE(std::filesystem::is_directory(path));
  EXPECT_TRUE(std::filesystem::exists(path + "/.ivrl-run"));
  EXPECT_EQ(run.config_path(), path + "/config.yaml");
  EXPECT_EQ(run.progress_path(), path + "/progress.csv");
  EXPECT_EQ(run.checkpoints_path(), path + "/checkpoints");
  EXPECT_EQ(run.scenario_path(), path + "/scenario.yaml");
  EXPECT_FALSE(run.has("config.yaml"));
  EXPECT_TRUE(run.contents().empty());
  write_text(run.config_path(), "x: 1\n");
  EXPECT_TRUE(run.has("config.yaml"));
  EXPECT_EQ(run.contents(), std::vector<std::string>{"config.yaml"});
}

// A trainer checks this before it writes: a directory removed, moved or replaced under it is not recreated.
TEST(RunDir, KnowsWhenItsDirectoryWasRemovedMovedOrReplaced) {
  namespace fs = std::filesystem;
  ScratchDir scratch;
  const std::string path = scratch.file("run");
  {
    const RunDir run = RunDir::claim(path);
    EXPECT_TRUE(run.intact());
    write_text(run.config_path(), "x: 1\n");
    EXPECT_TRUE(run.intact());
    fs::remove_all(path);
    EXPECT_FALSE(run.intact());
    fs::create_directories(path);  // a new directory of the same name, with a marker of its own
    write_text(path + "/.ivrl-run", "");
    EXPECT_FALSE(run.intact());
  }
  {
    const RunDir run = RunDir::claim(scratch.file("other"));
    fs::rename(scratch.file("other"), scratch.file("moved"));
    EXPECT_FALSE(run.intact());
    fs::rename(scratch.file("moved"), scratch.file("other"));  // moved back: the same directory again
    EXPECT_TRUE(run.intact());
  }
}

TEST(RunDir, ReclaimingAfterTheHolderEndedWorks) {
  ScratchDir scratch;
  { RunDir::claim(scratch.file("run")); }
  EXPECT_NO_THROW(RunDir::claim(scratch.file("run")));
}

TEST(RunDir, AnEmptyExistingDirectoryIsAdopted) {
  ScratchDir scratch;
  std::filesystem::create_directories(scratch.file("empty"));
  EXPECT_NO_THROW(RunDir::claim(scratch.file("empty")));
}

TEST(RunDir, AFileInTheWayOrAnEmptyPathIsAnIoError) {
  ScratchDir scratch;
  write_text(scratch.file("taken"), "");
  EXPECT_NE(claim_error(scratch.file("taken")).find("exists and is not a directory"), std::string::npos);
  EXPECT_THROW(RunDir::claim(""), IoError);
}

// `--run-dir /` once wrote into / : a directory that is not ivrl's is refused and left untouched.
TEST(RunDir, SomeoneElsesDirectoryIsRefusedAndUntouched) {
  ScratchDir scratch;
  write_text(scratch.file("model.pt"), "not ours");
  const std::string message = claim_error(scratch.path().string());
  EXPECT_NE(message.find("is not empty and is not an ivrl run directory"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(scratch.file(".ivrl-run")));
  EXPECT_EQ(ivrl::testing::slurp(scratch.file("model.pt")), "not ours");
  EXPECT_NE(claim_error("/").find("is not an ivrl run directory"), std::string::npos);
}

TEST(RunDir, AMarkerThatIsASymlinkIsNotFollowed) {
  ScratchDir scratch;
  std::filesystem::create_directories(scratch.file("run"));
  write_text(scratch.file("elsewhere"), "keep");
  std::filesystem::create_symlink(scratch.file("elsewhere"), scratch.file("run/.ivrl-run"));
  EXPECT_NE(claim_error(scratch.file("run")).find("cannot open the run directory's marker"), std::string::npos);
  EXPECT_EQ(ivrl::testing::slurp(scratch.file("elsewhere")), "keep");
}

// Two processes on one run directory: the second is refused with the first's pid while the first holds it.
TEST(RunDir, ASecondProcessIsRefusedWhileTheFirstHoldsTheLock) {
  ScratchDir scratch;
  const std::string path = scratch.file("run");
  const RunDir held = RunDir::claim(path);
  const pid_t child = ::fork();
  if (child == 0) {
    try {
      RunDir::claim(path);
      ::_exit(0);
    } catch (const IoError& e) {
      const std::string message = e.what();
      const bool named =
          message.find("another ivrl-train (pid " + std::to_string(::getppid()) + ")") != std::string::npos;
      ::_exit(named && e.exit_code() == 2 ? 3 : 4);
    }
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
}

}  // namespace
}  // namespace ivrl
