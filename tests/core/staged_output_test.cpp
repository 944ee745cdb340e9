#include "core/staged_output.h"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/host_name.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

namespace fs = std::filesystem;
using ivrl::testing::ScratchDir;
using ivrl::testing::slurp;
using ivrl::testing::write_text;

TEST(StagedOutput, PublishesAllFilesTogetherAndLeavesNothingBehind) {
  ScratchDir dir;
  const std::string out = dir.file("out");
  fs::create_directories(out);
  write_text(out + "/report.md", "old");
  std::string staging;
  {
    const StagedOutput staged(out, "report");
    staging = staged.path();
    EXPECT_EQ(staging, out + "/.report.tmp-" + host_name() + "-" + std::to_string(::getpid()));
    write_text(staging + "/a.png", "A");
    write_text(staging + "/report.md", "new");
    staged.publish({"a.png", "report.md"});
  }
  EXPECT_EQ(slurp(out + "/a.png"), "A");
  EXPECT_EQ(slurp(out + "/report.md"), "new");
  EXPECT_FALSE(fs::exists(staging));
}

TEST(StagedOutput, AFailureBeforePublishingLeavesTheOutputAsItWas) {
  ScratchDir dir;
  const std::string out = dir.file("out");
  fs::create_directories(out + "/b.png");  // a directory where a file goes
  write_text(out + "/report.md", "old");
  {
    const StagedOutput staged(out, "report");
    write_text(staged.path() + "/report.md", "new");
    write_text(staged.path() + "/b.png", "B");
    try {
      staged.publish({"report.md", "b.png"});
      ADD_FAILURE() << "published over a directory";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(out + "/b.png: is not a regular file, and the report would write it"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(slurp(out + "/report.md"), "old");  // checked before anything moved
  EXPECT_TRUE(fs::is_directory(out + "/b.png"));
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 2);
}

// A killed process's staging directory is removed by the next one on the same host; one whose process lives,
// or of another host sharing the directory (whose pids mean nothing here), is left alone.
TEST(StagedOutput, OnlyThisHostsDeadProcessesStagingIsRemoved) {
  ScratchDir dir;
  const std::string out = dir.file("out");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // a pid that is gone
  const std::string prefix = out + "/.report.tmp-" + host_name() + "-";
  const std::string dead = prefix + std::to_string(child),
                    alive = prefix + std::to_string(::getppid());  // not our own pid: that name is ours to reuse
  const std::string other_host = out + "/.report.tmp-another-host-" + std::to_string(child);
  const std::string other_tool = out + "/.plot.tmp-" + host_name() + "-" + std::to_string(child);
  const std::string legacy = out + "/.report.tmp-" + std::to_string(child);  // before the host was in the name
  for (const std::string& d : {dead, alive, other_host, other_tool, legacy}) fs::create_directories(d + "/inside");
  { const StagedOutput staged(out, "report"); }
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(legacy));
  EXPECT_TRUE(fs::exists(alive + "/inside"));
  EXPECT_TRUE(fs::exists(other_host + "/inside"));
  EXPECT_TRUE(fs::exists(other_tool + "/inside"));
}

}  // namespace
}  // namespace ivrl
