#include "core/signals.h"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <csignal>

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

// The first SIGTERM asks for a stop; the second kills, as SIGTERM's default action does (it used to take a
// third: the second only restored the default).
TEST(StopSignals, TheSecondSignalOfAKindKillsAtOnce) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    StopSignals::install();
    std::raise(SIGTERM);
    if (!StopSignals::requested()) ::_exit(3);
    std::raise(SIGTERM);
    ::_exit(4);  // not reached when the second one kills
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
}

}  // namespace
}  // namespace ivrl
