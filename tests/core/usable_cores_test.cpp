// A container's CPU quota from cgroup files, and the cores that come of it.

#include "core/usable_cores.h"

#include <sched.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "core/files.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;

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

TEST(UsableCores, TheTightestQuotaOfTheCgroupAndItsParentsCounts) {
  ScratchDir dir;
  const std::string mount = dir.file("cgroup");
  std::filesystem::create_directories(mount + "/user.slice/job");
  write_file_atomic(dir.file("proc-cgroup"), "0::/user.slice/job\n");
  write_file_atomic(mount + "/user.slice/job/cpu.max", "max 100000\n");
  write_file_atomic(mount + "/user.slice/cpu.max", "150000 100000\n");
  write_file_atomic(mount + "/cpu.max", "400000 100000\n");
  EXPECT_EQ(cgroup_cpu_quota({dir.file("proc-cgroup"), mount}), 1.5);
  write_file_atomic(mount + "/cpu.max", "50000 100000\n");
  EXPECT_EQ(cgroup_cpu_quota({dir.file("proc-cgroup"), mount}), 0.5);
}

TEST(UsableCores, CgroupV1sQuotaCountsWithoutAUnifiedLine) {
  ScratchDir dir;
  const std::string mount = dir.file("cgroup");
  std::filesystem::create_directories(mount + "/cpu,cpuacct");
  write_file_atomic(dir.file("proc-cgroup"), "4:cpu,cpuacct:/docker/abc\n");
  EXPECT_EQ(cgroup_cpu_quota({dir.file("proc-cgroup"), mount}), std::nullopt);
  write_file_atomic(mount + "/cpu,cpuacct/cpu.cfs_quota_us", "250000\n");
  write_file_atomic(mount + "/cpu,cpuacct/cpu.cfs_period_us", "100000\n");
  EXPECT_EQ(cgroup_cpu_quota({dir.file("proc-cgroup"), mount}), 2.5);
  EXPECT_EQ(cgroup_cpu_quota({dir.file("missing"), dir.file("missing-mount")}), std::nullopt);
}

TEST(UsableCores, AQuotaCapsTheCoresRoundedUpAndAHugeOneLeavesThem) {
  EXPECT_EQ(cores_within_quota(64, 1.5), 2);
  EXPECT_EQ(cores_within_quota(64, 2.0), 2);
  EXPECT_EQ(cores_within_quota(2, 0.1), 1);
  EXPECT_EQ(cores_within_quota(64, std::nullopt), 64);
  EXPECT_EQ(cores_within_quota(64, 17592186044415.0 / 1000), 64);  // the kernel's largest v1 quota, period 1 ms
  EXPECT_EQ(cores_within_quota(0, std::nullopt), 1);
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
