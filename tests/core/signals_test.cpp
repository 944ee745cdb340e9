#include "core/signals.h"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

namespace ivrl {
namespace {

TEST(StopSignals, SigintAndSigtermSetTheFlagInsteadOfKilling) {
  StopSignals::install();
  StopSignals::clear();
  EXPECT_FALSE(StopSignals::requested());
  std::raise(SIGINT);
  EXPECT_TRUE(StopSignals::requested());
  EXPECT_EQ(StopSignals::signal(), SIGINT);
  StopSignals::clear();
  std::raise(SIGTERM);
  EXPECT_EQ(StopSignals::signal(), SIGTERM);
  StopSignals::clear();
  StopSignals::install();  // re-arm: a second signal of the same kind would restore the default action
  EXPECT_FALSE(StopSignals::requested());
  EXPECT_EQ(kExitInterrupted, 130);
}

// A terminal's hangup stops a run like SIGTERM; a process started to ignore it (nohup) keeps ignoring it.
TEST(StopSignals, AHangupStopsUnlessTheProcessWasStartedIgnoringIt) {
  for (const bool nohup : {false, true}) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      std::signal(SIGHUP, nohup ? SIG_IGN : SIG_DFL);
      StopSignals::clear();
      StopSignals::install();
      std::raise(SIGHUP);
      if (nohup) ::_exit(StopSignals::requested() ? 5 : 0);
      ::_exit(StopSignals::signal() == SIGHUP ? 0 : 6);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "nohup " << nohup << ": killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 0) << "nohup " << nohup;
  }
}

// The first SIGTERM asks for a stop; the same kind again within the window is the same request (a process
// group's signal that ivrl-sweep also forwards) and changes nothing; one later kills, as SIGTERM's default
// action does (it used to take a third: the second only restored the default).
TEST(StopSignals, ASecondSignalOfAKindLaterThanTheWindowKillsAtOnce) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    StopSignals::install();
    std::raise(SIGTERM);
    std::raise(SIGTERM);  // at once: a duplicate
    if (!StopSignals::requested()) ::_exit(3);
    std::this_thread::sleep_for(std::chrono::milliseconds(StopSignals::kDuplicateWindowMs + 200));
    std::raise(SIGTERM);
    ::_exit(4);  // not reached when that one kills
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
}

// Under ivrl-sweep a run gets the terminal's SIGINT and the sweep's forwarded SIGTERM (one request), then the
// user's second Ctrl-C: that one must kill, though it is not of the last kind seen (it re-armed instead, and
// the stuck run outlived its sweep).
TEST(StopSignals, ALaterStopSignalOfAnyKindKillsButAHangupLetsTheStopFinish) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    StopSignals::install();
    std::raise(SIGINT);
    std::raise(SIGTERM);  // at once: the same request
    if (StopSignals::signal() != SIGINT) ::_exit(3);
    std::this_thread::sleep_for(std::chrono::milliseconds(StopSignals::kDuplicateWindowMs + 200));
    std::raise(SIGHUP);  // the terminal closed: the stop goes on
    if (StopSignals::signal() != SIGINT) ::_exit(5);
    std::raise(SIGINT);
    ::_exit(4);  // not reached when that one kills
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), SIGINT);
}

// take() reads and forgets in one step (a launcher forwarding every signal loses none between the two).
TEST(StopSignals, TakeReturnsTheSignalAndForgetsIt) {
  StopSignals::install();
  StopSignals::clear();
  EXPECT_EQ(StopSignals::take(), 0);
  std::raise(SIGTERM);
  EXPECT_EQ(StopSignals::take(), SIGTERM);
  EXPECT_FALSE(StopSignals::requested());
  std::raise(SIGTERM);  // a first again, not a second within the window
  EXPECT_EQ(StopSignals::take(), SIGTERM);
  StopSignals::install();
}

}  // namespace
}  // namespace ivrl
