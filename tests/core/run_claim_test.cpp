#include "core/run_claim.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/test_support.h"

namespace ivrl {
namespace {

namespace fs = std::filesystem;
using ivrl::testing::ScratchDir;
using ivrl::testing::write_text;

TEST(RunClaim, AnUncommittedClaimRemovesTheDirectoryItCreated) {
  ScratchDir scratch;
  const std::string path = scratch.file("runs/new");
  {
    const RunClaim claim(path);
    EXPECT_TRUE(fs::exists(path + "/.ivrl-run"));
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(RunClaim, AnUncommittedClaimOfAnEmptyDirectoryRemovesOnlyItsMarker) {
  ScratchDir scratch;
  const std::string path = scratch.file("empty");
  fs::create_directories(path);
  { const RunClaim claim(path); }
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_FALSE(fs::exists(path + "/.ivrl-run"));
}

TEST(RunClaim, AnExistingRunKeepsItsMarkerAndACommittedClaimKeepsEverything) {
  ScratchDir scratch;
  const std::string path = scratch.file("run");
  {
    RunClaim claim(path);
    write_text(claim.run().config_path(), "algo: dqn\n");
    claim.commit();
  }
  EXPECT_TRUE(fs::exists(path + "/config.yaml"));
  { const RunClaim again(path); }  // a resume that failed: the run stays a run
  EXPECT_TRUE(fs::exists(path + "/.ivrl-run"));
  EXPECT_TRUE(fs::exists(path + "/config.yaml"));
}

}  // namespace
}  // namespace ivrl
