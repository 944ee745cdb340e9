// The local launcher of `ivrl-train --nproc N`, with /bin/sh scripts as ranks: every rank gets torchrun's
// variables, a failing rank ends the others (SIGTERM, then SIGKILL after the grace), forwarded signals stop
// the world with 130, and the world's exit code names the cause.

#include "core/rank_launcher.h"

#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "core/signals.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;
using ivrl::testing::slurp;
using Clock = std::chrono::steady_clock;

RankLaunch script(const std::string& body, int nproc) {
  RankLaunch launch;
  launch.argv = {"/bin/sh", "-c", body};
  launch.nproc = nproc;
  launch.grace = std::chrono::milliseconds(500);
  return launch;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(RankLauncher, EveryRankGetsTorchrunsVariablesAndTheWorldSucceedsWhenAllDo) {
  ScratchDir dir;
  RankLaunch launch =
      script("echo $RANK $LOCAL_RANK $WORLD_SIZE $MASTER_ADDR $MASTER_PORT $EXTRA > " + dir.file("rank") + "$RANK", 3);
  launch.master_port = 29877;
  launch.env = {{"EXTRA", "x"}};
  EXPECT_EQ(launch_ranks(launch), 0);
  for (int r = 0; r < 3; ++r) {
    const std::string n = std::to_string(r);
    EXPECT_EQ(slurp(dir.file("rank" + n)), n + " " + n + " 3 127.0.0.1 29877 x\n");
  }
}

TEST(RankLauncher, AFreePortIsChosenWhenNoneIsGiven) {
  ScratchDir dir;
  EXPECT_EQ(launch_ranks(script("echo $MASTER_PORT > " + dir.file("port"), 1)), 0);
  const int port = std::stoi(slurp(dir.file("port")));
  EXPECT_GT(port, 0);
  EXPECT_LT(port, 65536);
}

TEST(RankLauncher, AFailingRankEndsTheOthersAndItsCodeIsTheWorlds) {
  const auto start = Clock::now();
  // Rank 1 fails with bad input; rank 0 would sleep for a minute (sh runs the loop, so SIGTERM ends it).
  EXPECT_EQ(launch_ranks(script("if [ $RANK = 1 ]; then exit 2; fi; i=0; while [ $i -lt 600 ]; do sleep 0.1; "
                                "i=$((i+1)); done",
                                2)),
            2);
  EXPECT_LT(seconds_since(start), 10.0);
}

TEST(RankLauncher, ARankIgnoringSigtermIsKilledAfterTheGrace) {
  const auto start = Clock::now();
  // Rank 1 is killed by a signal (exit 1 for the world); rank 0 ignores SIGTERM and is killed 0.5 s later.
  EXPECT_EQ(launch_ranks(script("if [ $RANK = 1 ]; then kill -9 $$; fi; trap '' TERM; i=0; "
                                "while [ $i -lt 600 ]; do sleep 0.1; i=$((i+1)); done",
                                2)),
            1);
  EXPECT_LT(seconds_since(start), 10.0);
}

TEST(RankLauncher, AForwardedSigintStopsEveryRankWith130) {
  ScratchDir dir;
  std::thread interrupter([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ::kill(::getpid(), SIGINT);
  });
  const auto start = Clock::now();
  const int code = launch_ranks(script("trap 'echo stopped > " + dir.file("r") +
                                           "$RANK; exit 130' INT; i=0; while [ $i -lt 600 ]; do sleep 0.1; "
                                           "i=$((i+1)); done",
                                       2));
  interrupter.join();
  StopSignals::clear();
  EXPECT_EQ(code, 130);
  EXPECT_LT(seconds_since(start), 10.0);
  EXPECT_EQ(slurp(dir.file("r0")), "stopped\n");
  EXPECT_EQ(slurp(dir.file("r1")), "stopped\n");
}

// A rank still starting (LibTorch loading, the rendezvous) has no handler yet and dies of the forwarded
// signal itself: that is the stop the user asked for (130), not a failed rank (it was reported as exit 1).
TEST(RankLauncher, ARankKilledByAForwardedStopSignalIsAStop) {
  std::thread interrupter([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ::kill(::getpid(), SIGINT);
  });
  const auto start = Clock::now();
  const int code = launch_ranks(script("exec sleep 30", 2));
  interrupter.join();
  StopSignals::clear();
  EXPECT_EQ(code, 130);
  EXPECT_LT(seconds_since(start), 10.0);
}

// A signal sent to one rank (not through the launcher) stops the world too: the ranks agree, each exits 130,
// and the launcher reports a stop (130), not a failure that needs the others killed.
TEST(RankLauncher, ARankStoppedByItsOwnSignalIsAStopNotAFailure) {
  ScratchDir dir;
  const auto start = Clock::now();
  const int code = launch_ranks(script(
      "if [ $RANK = 1 ]; then sleep 0.3; exit 130; fi; sleep 0.6; echo on > " + dir.file("r0") + "; exit 130", 2));
  EXPECT_EQ(code, 130);
  EXPECT_EQ(slurp(dir.file("r0")), "on\n");  // not stopped by the launcher: it finished its own way
  EXPECT_LT(seconds_since(start), 10.0);
}

}  // namespace
}  // namespace ivrl
