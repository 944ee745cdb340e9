#include "core/exit_status.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace ivrl {
namespace {

// The waitpid status of a forked child that runs `body`.
template <class Body>
int status_of_child(Body body) {
  const pid_t pid = ::fork();
  if (pid == 0) body();
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(ExitStatus, DecodesAnExitAndASignalFromWaitpid) {
  const ExitStatus exited = exit_status_of(status_of_child([] { ::_exit(3); }));
  EXPECT_TRUE(exited.exited);
  EXPECT_EQ(exited.status, 3);
  EXPECT_EQ(exited.signal, 0);
  EXPECT_FALSE(exited.ok());
  EXPECT_EQ(exited.describe(), "exit 3");
  EXPECT_TRUE(exit_status_of(status_of_child([] { ::_exit(0); })).ok());
  const ExitStatus killed = exit_status_of(status_of_child([] {
    ::signal(SIGTERM, SIG_DFL);
    ::raise(SIGTERM);
    ::_exit(0);
  }));
  EXPECT_FALSE(killed.exited);
  EXPECT_EQ(killed.signal, SIGTERM);
  EXPECT_FALSE(killed.ok());
  EXPECT_EQ(killed.describe(), "signal 15");
}

}  // namespace
}  // namespace ivrl
