#include "core/cpu_load.h"

#include <gtest/gtest.h>

#include <thread>

namespace ivrl {
namespace {

TEST(CpuLoad, ParsesTheAggregateLineOfProcStat) {
  // user nice system idle iowait irq softirq steal guest guest_nice
  const auto times = parse_cpu_times("cpu  100 5 20 800 30 1 2 3 0 0\ncpu0 50 2 10 400 15 0 1 1 0 0\n");
  ASSERT_TRUE(times.has_value());
  EXPECT_EQ(times->busy, 100U + 5 + 20 + 1 + 2 + 3);
  EXPECT_EQ(times->idle, 800U + 30);
  const auto old_kernel = parse_cpu_times("cpu 1 2 3 4\n");  // only the first four fields
  ASSERT_TRUE(old_kernel.has_value());
  EXPECT_EQ(old_kernel->busy, 6U);
  EXPECT_EQ(old_kernel->idle, 4U);
}

TEST(CpuLoad, RejectsWhatIsNotACpuLine) {
  EXPECT_FALSE(parse_cpu_times("").has_value());
  EXPECT_FALSE(parse_cpu_times("cpu0 1 2 3 4\n").has_value());
  EXPECT_FALSE(parse_cpu_times("cpu 1 2\n").has_value());
  EXPECT_FALSE(parse_cpu_times("intr 1 2 3 4 5\n").has_value());
}

TEST(CpuLoad, BusyCoresAreTheBusyShareOfTheTimeTimesTheCores) {
  const CpuTimes before{1000, 1000};
  EXPECT_DOUBLE_EQ(busy_cores_between(before, CpuTimes{1100, 1100}, 2), 1.0);  // half of 2 cores
  EXPECT_DOUBLE_EQ(busy_cores_between(before, CpuTimes{1000, 1200}, 2), 0.0);
  EXPECT_DOUBLE_EQ(busy_cores_between(before, CpuTimes{1200, 1000}, 2), 2.0);
  EXPECT_DOUBLE_EQ(busy_cores_between(before, before, 2), 0.0);                  // no time passed
  EXPECT_DOUBLE_EQ(busy_cores_between(CpuTimes{5, 5}, CpuTimes{4, 6}, 2), 0.0);  // counters went back
}

TEST(CpuLoad, MeasuresThisMachine) {
  const auto busy = measure_busy_cores(0.02);
  ASSERT_TRUE(busy.has_value());  // Linux: /proc/stat is there
  EXPECT_GE(*busy, 0.0);
  EXPECT_LE(*busy, static_cast<double>(std::thread::hardware_concurrency()) + 1e-9);
}

}  // namespace
}  // namespace ivrl
