#pragma once
// How busy the machine's cores are, from /proc/stat: what the tools use to decide, at start, whether their
// threads will share cores with other processes.

#include <cstdint>
#include <optional>
#include <string>

namespace ivrl {

/// The aggregate CPU time counters of /proc/stat's first line, in clock ticks.
struct CpuTimes {
  std::uint64_t busy = 0;  ///< user + nice + system + irq + softirq + steal
  std::uint64_t idle = 0;  ///< idle + iowait
};

/// Parses the "cpu ..." line of /proc/stat text; nothing when it is missing or malformed.
std::optional<CpuTimes> parse_cpu_times(const std::string& proc_stat);

/// Cores kept busy on average between two readings, given `cores` cores (0 when no time passed).
double busy_cores_between(const CpuTimes& before, const CpuTimes& after, int cores);

/// Cores the machine keeps busy over the next `seconds` (this process sleeps meanwhile); nothing when
/// /proc/stat cannot be read.
std::optional<double> measure_busy_cores(double seconds);

}  // namespace ivrl
