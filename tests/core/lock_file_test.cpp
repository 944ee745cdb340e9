#include "core/lock_file.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "core/error.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;
using ivrl::testing::slurp;

TEST(LockFile, ASecondLockIsRefusedAndNamesTheHolderUntilTheFirstIsReleased) {
  ScratchDir scratch;
  const std::string path = scratch.file("lock");
  {
    std::optional<LockFile> first = LockFile::try_lock(path, "test lock", "test lock");
    ASSERT_TRUE(first.has_value());
    EXPECT_EQ(slurp(path), "test lock\npid " + std::to_string(::getpid()) + "\n");
    EXPECT_TRUE(LockFile::held_by_another(path));  // flock is per open file: another open is another holder
    std::string holder;
    EXPECT_FALSE(LockFile::try_lock(path, "test lock", "test lock", &holder).has_value());
    EXPECT_EQ(holder, std::to_string(::getpid()));
    const LockFile moved = std::move(*first);
    EXPECT_TRUE(LockFile::held_by_another(path));
  }
  EXPECT_FALSE(LockFile::held_by_another(path));
  EXPECT_TRUE(LockFile::try_lock(path, "test lock", "test lock").has_value());
}

TEST(LockFile, AMissingFileIsNotHeldAndASymlinkIsRefused) {
  ScratchDir scratch;
  EXPECT_FALSE(LockFile::held_by_another(scratch.file("none")));
  std::filesystem::create_symlink(scratch.file("target"), scratch.file("link"));
  try {
    LockFile::try_lock(scratch.file("link"), "t", "thing's marker");
    FAIL() << "a symlink was opened";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the thing's marker"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(scratch.file("target")));
}

// A marker that is a hard link to another file is refused: writing the holder would rewrite that file.
TEST(LockFile, AHardLinkIsRefusedAndTheOtherFileKept) {
  ScratchDir scratch;
  ivrl::testing::write_text(scratch.file("notes.txt"), "mine");
  std::filesystem::create_hard_link(scratch.file("notes.txt"), scratch.file("marker"));
  try {
    LockFile::try_lock(scratch.file("marker"), "t", "thing's marker");
    FAIL() << "a hard link was locked";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), scratch.file("marker") +
                                         ": the thing's marker is a hard link to another file "
                                         "(2 names); remove it");
  }
  EXPECT_EQ(slurp(scratch.file("notes.txt")), "mine");
}

}  // namespace
}  // namespace ivrl
