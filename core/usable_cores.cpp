#include "core/usable_cores.h"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/files.h"

namespace ivrl {
namespace {

// The first line of a small kernel file ("" when unreadable).
std::string first_line(const std::string& path) {
  try {
    const std::string text = read_file(path, 4096);
    return text.substr(0, text.find('\n'));
  } catch (const std::exception&) {  // missing: no such controller here
    return "";
  }
}

// The tightest quota of cgroup v2 directory `dir` and its parents up to `mount`.
std::optional<double> tightest_v2_quota(std::filesystem::path dir, const std::filesystem::path& mount) {
  std::optional<double> tightest;
  for (int depth = 0; depth < 64; ++depth) {
    if (const std::optional<double> q = quota_cores(first_line((dir / "cpu.max").string()))) {
      tightest = tightest ? std::min(*tightest, *q) : *q;
    }
    if (dir == mount || !dir.has_parent_path() || dir.parent_path() == dir) break;
    dir = dir.parent_path();
  }
  return tightest;
}

// cgroup v1's quota at the cpu controller's mount below `mount` (a container sees its own cgroup there).
std::optional<double> v1_quota(const std::string& mount) {
  for (const char* controller : {"/cpu", "/cpu,cpuacct"}) {
    const std::string base = mount + controller;
    const std::string quota = first_line(base + "/cpu.cfs_quota_us");
    const std::string period = first_line(base + "/cpu.cfs_period_us");
    if (quota.empty() || period.empty()) continue;
    if (const std::optional<double> q = quota_cores(quota + " " + period)) return q;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> quota_cores(const std::string& cpu_max) {
  std::istringstream in(cpu_max);
  std::string quota;
  double period = 0;
  if (!(in >> quota >> period) || quota == "max" || !(period > 0)) return std::nullopt;
  char* end = nullptr;
  const double q = std::strtod(quota.c_str(), &end);
  if (end == quota.c_str() || *end != '\0' || !(q > 0) || !std::isfinite(q)) return std::nullopt;  // v1: −1
  return q / period;
}

std::optional<std::string> cgroup_directory(const std::string& proc_self_cgroup, const std::string& mount) {
  std::istringstream in(proc_self_cgroup);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("0::/", 0) != 0) continue;
    const std::string path = line.substr(4);
    if (path.find("..") != std::string::npos) return std::nullopt;
    return (std::filesystem::path(mount) / path).lexically_normal().string();
  }
  return std::nullopt;
}

std::optional<double> cgroup_cpu_quota(const CgroupFiles& files) {
  std::string cgroups;
  try {
    cgroups = read_file(files.proc_self_cgroup, 1 << 16);
  } catch (const std::exception&) {
  }
  std::optional<double> quota;
  if (const std::optional<std::string> dir = cgroup_directory(cgroups, files.mount))
    quota = tightest_v2_quota(*dir, files.mount);
  return quota ? quota : v1_quota(files.mount);
}

int cores_within_quota(int cores, std::optional<double> quota) {
  cores = std::max(1, cores);
  if (!quota || !(*quota < cores)) return cores;  // compared before any cast: 1.8e10 cores fit no int
  return std::max(1, static_cast<int>(std::ceil(*quota - 1e-9)));
}

int usable_cores() {
  int cores = std::max(1, static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN)));
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof(set), &set) == 0) cores = std::max(1, CPU_COUNT(&set));
  return cores_within_quota(cores, cgroup_cpu_quota(CgroupFiles{}));
}

}  // namespace ivrl
