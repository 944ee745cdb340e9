// Directories reached without following links, and atomic writes through their descriptors.

#include "core/open_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

namespace fs = std::filesystem;
using ivrl::testing::ScratchDir;

// The message of the IoError that `make` throws ("" if none).
template <class Make>
std::string io_error_of(Make&& make) {
  return ivrl::testing::error_of<IoError>(make);
}

TEST(OpenDirectory, CreatesTheComponentsAndReplacesFilesAtomically) {
  ScratchDir dir;
  const OpenDirectory cell(dir.file("export"), "env/algo/seed1", /*create=*/true);
  EXPECT_EQ(cell.path(), dir.file("export/env/algo/seed1"));
  cell.write_file_atomic("eval.json", "{}\n");
  cell.write_file_atomic("eval.json", "{\"steps\": 3}\n");
  EXPECT_EQ(read_file(dir.file("export/env/algo/seed1/eval.json")), "{\"steps\": 3}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.file("export/env/algo/seed1")), fs::directory_iterator()), 1);
}

TEST(OpenDirectory, ALinkBelowTheBaseIsRefusedAndNothingIsWrittenThroughIt) {
  ScratchDir dir;
  fs::create_directories(dir.file("victim"));
  fs::create_directories(dir.file("export"));
  fs::create_directory_symlink(dir.file("victim"), dir.file("export/env"));
  EXPECT_EQ(io_error_of([&] { OpenDirectory(dir.file("export"), "env/algo", true); }),
            dir.file("export/env") +
                ": is a symbolic link; nothing is written through a link below the directory given: remove it, or "
                "give its target itself");
  EXPECT_TRUE(fs::is_empty(dir.file("victim")));
}

TEST(OpenDirectory, TheBaseItselfMayBeALink) {
  ScratchDir dir;
  fs::create_directories(dir.file("real"));
  fs::create_directory_symlink(dir.file("real"), dir.file("base"));
  OpenDirectory(dir.file("base"), "a", true).write_file_atomic("f", "x");
  EXPECT_EQ(read_file(dir.file("real/a/f")), "x");
}

// The descriptor holds the directory itself: a link swapped in for it after the open redirects nothing.
TEST(OpenDirectory, ALinkSwappedInAfterTheOpenRedirectsNothing) {
  ScratchDir dir;
  fs::create_directories(dir.file("victim"));
  const OpenDirectory cell(dir.file("export"), "env/algo", true);
  fs::rename(dir.file("export/env/algo"), dir.file("export/env/moved"));
  fs::create_directory_symlink(dir.file("victim"), dir.file("export/env/algo"));
  cell.write_file_atomic("config.yaml", "a: 1\n");
  EXPECT_TRUE(fs::is_empty(dir.file("victim")));
  EXPECT_EQ(read_file(dir.file("export/env/moved/config.yaml")), "a: 1\n");
}

TEST(OpenDirectory, AFileWhereADirectoryBelongsOrAMissingOneIsOneLine) {
  ScratchDir dir;
  fs::create_directories(dir.file("export"));
  ivrl::testing::write_text(dir.file("export/env"), "not a directory\n");
  EXPECT_EQ(io_error_of([&] { OpenDirectory(dir.file("export"), "env/algo", true); }),
            dir.file("export/env") + ": is not a directory; remove it or choose another directory");
  EXPECT_EQ(io_error_of([&] { OpenDirectory(dir.file("export"), "other", false); }),
            dir.file("export/other") + ": cannot open the directory: No such file or directory");
  EXPECT_EQ(io_error_of([&] { OpenDirectory(dir.file("export"), "../x", true); }),
            "../x: '..' leaves the directory; give a path below it");
  EXPECT_FALSE(fs::exists(dir.file("x")));
}

TEST(OpenDirectory, AFileNameWithASlashOrADirectoryInTheWayIsRefused) {
  ScratchDir dir;
  const OpenDirectory cell(dir.file("d"), "", true);
  fs::create_directories(dir.file("d/sub"));
  EXPECT_EQ(io_error_of([&] { cell.write_file_atomic("sub/f", "x"); }), dir.file("d") + ": 'sub/f' is not a file name");
  EXPECT_EQ(io_error_of([&] { cell.write_file_atomic("sub", "x"); }),
            dir.file("d/sub") + ": is a directory, not a regular file; give a file name");
  fs::create_symlink(dir.file("d/sub"), dir.file("d/link"));
  cell.write_file_atomic("link", "x");  // a link is replaced, its target left alone
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir.file("d/link"))));
  EXPECT_TRUE(fs::is_empty(dir.file("d/sub")));
}

// What a checkpoint write does: stage a new directory, fill it, swap it in for the old one, remove the old.
TEST(OpenDirectory, AStagedChildReplacesTheOldOneInOneStep) {
  ScratchDir dir;
  const OpenDirectory folder(dir.file("run/checkpoints"), "", true);
  const auto stage = [&](const std::string& text) {
    const OpenDirectory staged = folder.create_child("latest.tmp-1");
    staged.write_new_file("meta.yaml", text);
    EXPECT_NE(io_error_of([&] { staged.write_new_file("meta.yaml", "again"); }).find("exists already"),
              std::string::npos);
    folder.replace_child("latest.tmp-1", "latest");
  };
  stage("first\n");  // renamed: nothing to exchange with
  EXPECT_EQ(read_file(dir.file("run/checkpoints/latest/meta.yaml")), "first\n");
  stage("second\n");  // exchanged, the old contents removed
  EXPECT_EQ(read_file(dir.file("run/checkpoints/latest/meta.yaml")), "second\n");
  EXPECT_FALSE(fs::exists(dir.file("run/checkpoints/latest.tmp-1")));
  EXPECT_NE(io_error_of([&] { folder.replace_child("missing", "latest"); }).find("cannot replace with missing"),
            std::string::npos);
  EXPECT_EQ(read_file(dir.file("run/checkpoints/latest/meta.yaml")), "second\n");
  fs::create_directories(dir.file("run/checkpoints/latest.tmp-1"));
  EXPECT_EQ(
      io_error_of([&] { folder.create_child("latest.tmp-1"); }),
      dir.file("run/checkpoints/latest.tmp-1") + ": appeared while it was being made; another process is writing here");
}

// Two sweeps exporting one cell take turns: the directory itself is locked (no lock file is left in it).
TEST(OpenDirectory, AnExclusiveLockIsHeldUntilTheHolderCloses) {
  ScratchDir dir;
  std::optional<OpenDirectory> first(std::in_place, dir.file("cell"), "", true);
  const OpenDirectory second(dir.file("cell"), "", false);
  first->lock_exclusive();
  EXPECT_FALSE(second.try_lock_exclusive());
  first.reset();
  EXPECT_TRUE(second.try_lock_exclusive());
  EXPECT_TRUE(fs::is_empty(dir.file("cell")));
}

TEST(OpenDirectory, RemovingATreeNeverFollowsALink) {
  ScratchDir dir;
  fs::create_directories(dir.file("victim"));
  ivrl::testing::write_text(dir.file("victim/keep"), "x");
  fs::create_directories(dir.file("d/tree/sub"));
  ivrl::testing::write_text(dir.file("d/tree/sub/f"), "x");
  fs::create_directory_symlink(dir.file("victim"), dir.file("d/tree/link"));
  fs::create_directory_symlink(dir.file("victim"), dir.file("d/top-link"));
  const OpenDirectory d(dir.file("d"), "", false);
  d.remove_tree("tree");
  d.remove_tree("top-link");
  d.remove_tree("missing");
  EXPECT_TRUE(fs::is_empty(dir.file("d")));
  EXPECT_EQ(read_file(dir.file("victim/keep")), "x");
}

}  // namespace
}  // namespace ivrl
