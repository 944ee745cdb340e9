#include "core/signals.h"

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

}  // namespace
}  // namespace ivrl
