#pragma once
// How many cores this process may use: its CPU affinity, capped by a cgroup CPU quota (a container's
// --cpus), so that thread counts chosen from it do not oversubscribe a container on a large host.

#include <optional>
#include <string>

namespace ivrl {

/// The cores that cgroup v2's cpu.max text ("max 100000", or "150000 100000": quota and period in µs)
/// allows: quota / period; nothing when unlimited or malformed.
std::optional<double> quota_cores(const std::string& cpu_max);

/// The cgroup v2 directory of this process from /proc/self/cgroup's text (its "0::/PATH" line), below
/// `mount` (e.g. /sys/fs/cgroup/PATH); nothing without such a line.
std::optional<std::string> cgroup_directory(const std::string& proc_self_cgroup, const std::string& mount);

/// Where the cgroup CPU quota is read from (the real places by default; tests give a fake tree).
struct CgroupFiles {
  std::string proc_self_cgroup = "/proc/self/cgroup";
  std::string mount = "/sys/fs/cgroup";
};

/// The tightest CPU quota, in cores, of this process's cgroup and the cgroups above it (cgroup v2's cpu.max,
/// else v1's cpu.cfs_quota_us / cpu.cfs_period_us under MOUNT/cpu or MOUNT/cpu,cpuacct); nothing when none.
std::optional<double> cgroup_cpu_quota(const CgroupFiles& files);

/// `cores` capped by `quota` rounded up, at least 1 (a quota above `cores`, however large, leaves them).
int cores_within_quota(int cores, std::optional<double> quota);

/// Cores in this process's affinity mask, capped by cgroup_cpu_quota(CgroupFiles{}); at least 1.
int usable_cores();

}  // namespace ivrl
