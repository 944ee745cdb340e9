// A container's CPU quota from cgroup files, and the cores that come of it.

#include "core/usable_cores.h"

#include <sched.h>

#include <gtest/gtest.h>

namespace ivrl {
namespace {

TEST(UsableCores, QuotaCoresReadsCpuMax) {
  EXPECT_EQ(quota_cores("max 100000"), std::nullopt);
  EXPECT_EQ(quota_cores("150000 100000"), 1.5);
  EXPECT_EQ(quota_cores("50000 100000\n"), 0.5);
  EXPECT_EQ(quota_cores("-1 100000"), std::nullopt);  // cgroup v1's "no quota"
  EXPECT_EQ(quota_cores(""), std::nullopt);
  EXPECT_EQ(quota_cores("abc 100000"), std::nullopt);
  EXPECT_EQ(quota_cores("100000 0"), std::nullopt);
  EXPECT_EQ(quota_cores("1e400 100000"), std::nullopt);
}

TEST(UsableCores, CgroupDirectoryIsTheUnifiedHierarchysLine) {
  EXPECT_EQ(cgroup_directory("12:cpu:/x\n0::/user.slice/job\n", "/sys/fs/cgroup"),
            std::optional<std::string>("/sys/fs/cgroup/user.slice/job"));
  EXPECT_EQ(cgroup_directory("0::/\n", "/sys/fs/cgroup"), std::optional<std::string>("/sys/fs/cgroup/"));
  EXPECT_EQ(cgroup_directory("4:memory:/a\n", "/sys/fs/cgroup"), std::nullopt);  // v1 only
  EXPECT_EQ(cgroup_directory("0::/../../etc\n", "/sys/fs/cgroup"), std::nullopt);
}

// Never more than the affinity mask allows, never less than one.
TEST(UsableCores, AtMostTheAffinityMaskAndAtLeastOne) {
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(::sched_getaffinity(0, sizeof(set), &set), 0);
  EXPECT_GE(usable_cores(), 1);
  EXPECT_LE(usable_cores(), CPU_COUNT(&set));
}

}  // namespace
}  // namespace ivrl
