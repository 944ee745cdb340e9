#include "core/run_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;
using ivrl::testing::write_text;

TEST(RunDir, CreatesNestedDirectoriesAndNamesContractFiles) {
  ScratchDir scratch;
  const std::string path = scratch.file("runs/dqn/seed0");
  const RunDir run = RunDir::open(path);
  EXPECT_TRUE(std::filesystem::is_directory(path));
  EXPECT_EQ(run.config_path(), path + "/config.yaml");
  EXPECT_EQ(run.progress_path(), path + "/progress.csv");
  EXPECT_EQ(run.checkpoints_path(), path + "/checkpoints");
  EXPECT_FALSE(run.has("config.yaml"));
  write_text(run.config_path(), "x: 1\n");
  EXPECT_TRUE(run.has("config.yaml"));
}

TEST(RunDir, ReopeningAnExistingDirectoryWorks) {
  ScratchDir scratch;
  RunDir::open(scratch.file("run"));
  EXPECT_NO_THROW(RunDir::open(scratch.file("run")));
}

TEST(RunDir, AFileInTheWayIsAnIoError) {
  ScratchDir scratch;
  write_text(scratch.file("taken"), "");
  EXPECT_THROW(RunDir::open(scratch.file("taken")), IoError);
  EXPECT_THROW(RunDir::open(""), IoError);
}

}  // namespace
}  // namespace ivrl
