#include "core/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "core/error.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;
using ivrl::testing::slurp;

ExitStatus wait_for(ChildProcess& child) {
  for (int i = 0; i < 500; ++i) {
    if (const auto exit = child.poll()) return *exit;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << "the child did not end within 5 s";
  return child.wait();
}

TEST(ChildProcess, RunsWithoutAShellAppendsItsOutputAndReportsItsExitStatus) {
  ScratchDir scratch;
  const std::string log = scratch.file("log");
  ivrl::testing::write_text(log, "before\n");
  ChildProcess child =
      ChildProcess::start({"/bin/sh", "-c", "echo out; echo err >&2; read x || echo no-input; exit 3", "$HOME"}, log);
  const ExitStatus exit = wait_for(child);
  EXPECT_TRUE(exit.exited);
  EXPECT_EQ(exit.status, 3);
  EXPECT_FALSE(exit.ok());
  EXPECT_EQ(exit.describe(), "exit 3");
  EXPECT_EQ(slurp(log), "before\nout\nerr\nno-input\n");
  EXPECT_FALSE(child.poll().has_value());  // reported once
}

// A process started with SIGCHLD ignored has its children reaped by the kernel: waiting saw ECHILD and
// reported "exit 0" for a child that exited 3 (and a sweep waited for ever).
TEST(ChildProcess, AnIgnoredSigchldIsRestoredSoTheExitStatusIsSeen) {
  ScratchDir scratch;
  struct sigaction before {};
  ASSERT_EQ(::sigaction(SIGCHLD, nullptr, &before), 0);
  ::signal(SIGCHLD, SIG_IGN);
  ChildProcess child = ChildProcess::start({"/bin/sh", "-c", "exit 3"}, scratch.file("log"));
  const ExitStatus exit = wait_for(child);
  ::sigaction(SIGCHLD, &before, nullptr);
  EXPECT_TRUE(exit.exited);
  EXPECT_EQ(exit.status, 3);
}

TEST(ChildProcess, AChildReapedElsewhereIsAnUnknownEndNotASuccess) {
  ScratchDir scratch;
  ChildProcess child = ChildProcess::start({"/bin/sh", "-c", "exit 0"}, scratch.file("log"));
  ASSERT_EQ(::waitpid(child.pid(), nullptr, 0), child.pid());
  const ExitStatus exit = wait_for(child);
  EXPECT_TRUE(exit.lost);
  EXPECT_FALSE(exit.ok());
  EXPECT_EQ(exit.describe(), "an unknown end (reaped elsewhere)");
  ChildProcess waited = ChildProcess::start({"/bin/sh", "-c", "exit 0"}, scratch.file("log"));
  ASSERT_EQ(::waitpid(waited.pid(), nullptr, 0), waited.pid());
  EXPECT_TRUE(waited.wait().lost);
}

// With this process's fd 0 closed, /dev/null opened there kept close-on-exec: the program ran without stdin.
TEST(ChildProcess, StandardInputIsDevNullEvenWhenThisProcessHasNone) {
  ScratchDir scratch;
  const int saved = ::fcntl(STDIN_FILENO, F_DUPFD_CLOEXEC, 10);
  ASSERT_GE(saved, 0);
  ::close(STDIN_FILENO);
  ChildProcess child = ChildProcess::start({"/bin/readlink", "/proc/self/fd/0"}, scratch.file("log"));
  const ExitStatus exit = wait_for(child);
  ::dup2(saved, STDIN_FILENO);
  ::close(saved);
  EXPECT_TRUE(exit.ok()) << exit.describe();
  EXPECT_EQ(slurp(scratch.file("log")), "/dev/null\n");
}

TEST(ChildProcess, AProgramThatCannotBeExecutedIsAnErrorNamingIt) {
  ScratchDir scratch;
  try {
    ChildProcess::start({scratch.file("no-such-program")}, scratch.file("log"));
    FAIL() << "started a missing program";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot run " + scratch.file("no-such-program")), std::string::npos)
        << e.what();
    EXPECT_EQ(e.exit_code(), 1);
  }
}

TEST(ChildProcess, ASignalEndsItAndTheDestructorStopsOneStillRunning) {
  ScratchDir scratch;
  ChildProcess child = ChildProcess::start({"/bin/sleep", "30"}, scratch.file("log"));
  child.signal(SIGTERM);
  const ExitStatus exit = wait_for(child);
  EXPECT_FALSE(exit.exited);
  EXPECT_EQ(exit.signal, SIGTERM);
  EXPECT_EQ(exit.describe(), "signal 15");

  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  {
    const ChildProcess running = ChildProcess::start({"/bin/sleep", "30"}, scratch.file("log"));
    pid = running.pid();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_NE(::kill(pid, 0), 0);  // gone and reaped
}

TEST(ChildProcess, AChildGetsSigtermWhenItsParentIsKilled) {
  ScratchDir scratch;
  // The orphan is re-parented to this test process, which then reaps it and sees how it ended.
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const std::string pid_file = scratch.file("pid");
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    ChildProcess child = ChildProcess::start({"/bin/sleep", "30"}, scratch.file("log"));
    ivrl::testing::write_text(pid_file, std::to_string(child.pid()));
    ::kill(::getpid(), SIGKILL);  // dies without running any destructor
  }
  int status = 0;
  ASSERT_EQ(::waitpid(parent, &status, 0), parent);
  ASSERT_TRUE(WIFSIGNALED(status));
  const pid_t orphan = std::stoi(slurp(pid_file));
  int orphan_status = 0;
  ASSERT_EQ(::waitpid(orphan, &orphan_status, 0), orphan);
  EXPECT_TRUE(WIFSIGNALED(orphan_status));
  EXPECT_EQ(WTERMSIG(orphan_status), SIGTERM);
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
}

}  // namespace
}  // namespace ivrl
