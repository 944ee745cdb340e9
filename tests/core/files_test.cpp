#include "core/files.h"

#include <sys/stat.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;
using ivrl::testing::write_text;

TEST(Files, AtomicWriteReplacesAndLeavesNoTemporary) {
  ScratchDir dir;
  const std::string path = dir.file("config.yaml");
  write_file_atomic(path, "old");
  write_file_atomic(path, "new contents\n");
  EXPECT_EQ(read_file(path), "new contents\n");
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    ++entries;
    EXPECT_EQ(entry.path().filename(), "config.yaml");
  }
  EXPECT_EQ(entries, 1);
}

TEST(Files, AtomicWriteIntoMissingDirectoryIsAnIoErrorNamingThePath) {
  try {
    write_file_atomic("/nonexistent-dir/x.json", "{}");
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent-dir/x.json: cannot write: No such file or directory");
  }
}

TEST(Files, ReadingAMissingFileIsAnIoError) {
  EXPECT_THROW(read_file("/nonexistent-dir/x"), IoError);
}

TEST(Files, AFullDiskIsAnEnvironmentFailureNotBadInput) {
  // The tool-level test (IvrlTrainSafety.AFullDiskExitsOneAndKeepsLatest) fills a real small tmpfs.
  EXPECT_EQ(exit_code_for_errno(ENOSPC), kExitFailure);
  EXPECT_EQ(exit_code_for_errno(EDQUOT), kExitFailure);
  EXPECT_EQ(exit_code_for_errno(EIO), kExitFailure);
  EXPECT_EQ(exit_code_for_errno(ENOENT), kExitBadInput);
  EXPECT_EQ(exit_code_for_errno(EACCES), kExitBadInput);
  EXPECT_EQ(exit_code_for_errno(EFBIG), kExitFailure);
}

TEST(Files, AFailedWriteSaysWhatToFreeOrRaise) {
  EXPECT_EQ(write_failure_fix(ENOSPC, false), " (free some disk space and rerun)");
  EXPECT_EQ(write_failure_fix(EDQUOT, true), " (free some disk space; the run can resume)");
  EXPECT_EQ(write_failure_fix(EFBIG, false), " (the file size limit, ulimit -f, was reached: raise it and rerun)");
  EXPECT_EQ(write_failure_fix(EFBIG, true),
            " (the file size limit, ulimit -f, was reached: raise it; the run can resume)");
  EXPECT_EQ(write_failure_fix(EACCES, false), "");
  EXPECT_EQ(write_failure_fix(EIO, true), "");
}

TEST(Files, ReadsRefuseWhatIsNotARegularFileOrTooBig) {
  ScratchDir dir;
  write_file_atomic(dir.file("big"), std::string(100, 'x'));
  EXPECT_EQ(read_file(dir.file("big"), 100).size(), 100U);
  try {
    read_file(dir.file("big"), 99);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), dir.file("big") + ": is 100 bytes, more than the 99 allowed for this file");
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
  EXPECT_THROW(read_file("/dev/zero"), IoError);
  EXPECT_THROW(read_file(dir.path().string()), IoError);
}

TEST(Files, KernelFilesThatReportNoSizeAreReadToTheirEnd) {
  // /proc and cgroupfs files report st_size 0: read by size they came back empty (the cgroup CPU quota was
  // never seen).
  const std::string status = read_file("/proc/self/status");
  EXPECT_EQ(status.rfind("Name:", 0), 0U);
  EXPECT_NE(status.find("\nPid:"), std::string::npos);
  EXPECT_FALSE(read_file("/proc/self/cgroup").empty());
  try {
    read_file("/proc/self/status", 16);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "/proc/self/status: holds more than the 16 bytes allowed for this file");
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
}

TEST(Files, OutputPathsAreCheckedBeforeWork) {
  ScratchDir dir;
  EXPECT_NO_THROW(check_output_path(dir.file("out.json"), "--json"));
  EXPECT_THROW(check_output_path(dir.path().string(), "--json"), IoError);
  EXPECT_THROW(check_output_path(dir.file("missing/out.json"), "--json"), IoError);
  EXPECT_THROW(check_output_path(dir.file("a\nb"), "--json"), IoError);
  // A name whose temporary would not fit NAME_MAX is refused before the work, not after it.
  EXPECT_NO_THROW(check_output_path(dir.file(std::string(kMaxOutputNameBytes, 'x')), "--json"));
  EXPECT_THROW(check_output_path(dir.file(std::string(kMaxOutputNameBytes + 1, 'x')), "--json"), IoError);
  write_file_atomic(dir.file(std::string(kMaxOutputNameBytes, 'x')), "{}");  // and the longest one works
}

// A link at an output path (e.g. /dev/stdout) is refused: renaming over it would replace it, and writing
// through it would change its target.
TEST(Files, AnOutputPathThatIsALinkIsRefused) {
  ScratchDir dir;
  write_text(dir.file("target"), "kept");
  std::filesystem::create_symlink(dir.file("target"), dir.file("link.json"));
  try {
    check_output_path(dir.file("link.json"), "--json");
    ADD_FAILURE() << "accepted a link";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--json " + dir.file("link.json") + ": is a symbolic link; give the path of a regular file");
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
  if (std::filesystem::is_symlink("/dev/stdout")) {
    EXPECT_THROW(check_output_path("/dev/stdout", "--out"), IoError);
  }
}

TEST(Files, AnOutputIsNeverOneOfTheInputsOrInsideThem) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.file("run/checkpoints/latest"));
  write_text(dir.file("run/progress.csv"), "x");
  const std::vector<std::string> inputs = {dir.file("run/checkpoints"), dir.file("run/progress.csv"),
                                           dir.file("missing.csv")};
  EXPECT_NO_THROW(check_not_an_input(dir.file("run/plot.png"), "--out", inputs));
  EXPECT_NO_THROW(check_not_an_input(dir.file("run/checkpoints2.json"), "--out", inputs));
  EXPECT_NO_THROW(check_not_an_input(dir.file("missing.csv"), "--out", inputs));  // an input that is not there
  try {
    check_not_an_input(dir.file("run/../run/progress.csv"), "--out", inputs);
    ADD_FAILURE() << "accepted the input as output";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "--out " + dir.file("run/../run/progress.csv") + ": would overwrite " +
                                         dir.file("run/progress.csv") +
                                         ", which this command reads; choose another file");
  }
  EXPECT_THROW(check_not_an_input(dir.file("run/checkpoints/latest/meta.yaml"), "--json", inputs), IoError);
  EXPECT_THROW(check_not_an_input(dir.file("run/checkpoints/new.mp4"), "--video", inputs), IoError);
}

// A writer that takes a path writes a temporary created exclusively; commit() puts it in place.
TEST(Files, AStagedFileAppearsUnderItsNameOnlyWhenCommitted) {
  ScratchDir dir;
  const std::string path = dir.file("episode.mp4");
  std::string temp;
  {
    StagedFile staged(path);
    temp = staged.temp();
    EXPECT_EQ(std::filesystem::path(temp).parent_path(), std::filesystem::path(path).parent_path());
    EXPECT_EQ(std::filesystem::path(temp).extension(), ".mp4");
    EXPECT_TRUE(std::filesystem::is_regular_file(temp));
    write_text(temp, "frames");
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_FALSE(std::filesystem::exists(temp));  // not committed: removed
  EXPECT_FALSE(std::filesystem::exists(path));
  {
    StagedFile staged(path);
    write_text(staged.temp(), "frames");
    staged.commit();
    EXPECT_FALSE(std::filesystem::exists(staged.temp()));
  }
  EXPECT_EQ(read_file(path), "frames");
}

// A rename over a FIFO (or, as root, a device such as /dev/null) would replace the node itself.
TEST(Files, AFifoOrDeviceIsRefusedNotReplaced) {
  ScratchDir dir;
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  try {
    check_output_path(fifo, "--json");
    ADD_FAILURE() << "accepted a FIFO";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "--json " + fifo +
                                         ": is a device, FIFO or socket, not a regular file; give a "
                                         "file name");
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
  EXPECT_THROW(write_file_atomic(fifo, "{}"), IoError);
  EXPECT_THROW(write_file_atomic("/dev/null", "{}"), IoError);
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  // A new file is created exclusively: a link planted at its name is not written through.
  write_text(dir.file("victim"), "precious");
  std::filesystem::create_symlink(dir.file("victim"), dir.file("planted"));
  EXPECT_THROW(write_file_synced(dir.file("planted"), "x"), IoError);
  EXPECT_EQ(read_file(dir.file("victim")), "precious");
  // A symbolic link is replaced by the file; its target is left alone.
  write_text(dir.file("target"), "mine");
  std::filesystem::create_symlink(dir.file("target"), dir.file("link"));
  write_file_atomic(dir.file("link"), "new");
  EXPECT_EQ(read_file(dir.file("link")), "new");
  EXPECT_EQ(read_file(dir.file("target")), "mine");
}

// The logs a run appends to (progress.csv, the event file) are opened without following a link: a link
// planted in the run directory, dangling or not, is refused and its target neither created nor written.
TEST(Files, AppendingNeverGoesThroughALinkOrIntoAFifo) {
  ScratchDir dir;
  std::FILE* file = open_for_appending(dir.file("log.csv"), false);
  ASSERT_NE(file, nullptr);
  EXPECT_EQ(std::fputs("a\n", file), 1);
  std::fclose(file);
  file = open_for_appending(dir.file("log.csv"), false);
  std::fputs("b\n", file);
  std::fclose(file);
  EXPECT_EQ(read_file(dir.file("log.csv")), "a\nb\n");
  write_text(dir.file("victim"), "precious");
  std::filesystem::create_symlink(dir.file("victim"), dir.file("planted"));
  std::filesystem::create_symlink(dir.file("absent"), dir.file("dangling"));
  for (const char* name : {"planted", "dangling"}) {
    try {
      open_for_appending(dir.file(name), true);
      ADD_FAILURE() << "opened through " << name;
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()), dir.file(name) +
                                           ": is a symbolic link; a run writes only files of its own, never "
                                           "through a link: put the file itself there or choose a new --run-dir");
      EXPECT_EQ(e.exit_code(), kExitBadInput);
    }
  }
  EXPECT_EQ(read_file(dir.file("victim")), "precious");
  EXPECT_FALSE(std::filesystem::exists(dir.file("absent")));
  ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0644), 0);  // no reader: opening it must not block
  EXPECT_THROW(open_for_appending(dir.file("fifo"), false), IoError);
  std::filesystem::create_directory(dir.file("folder"));
  EXPECT_THROW(open_for_appending(dir.file("folder"), false), IoError);
}

TEST(Files, BinaryContentSurvives) {
  ScratchDir dir;
  const std::string bytes("a\0b\xff", 4);
  write_file_atomic(dir.file("blob"), bytes);
  EXPECT_EQ(read_file(dir.file("blob")), bytes);
}

}  // namespace
}  // namespace ivrl
