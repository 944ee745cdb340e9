#include "core/cpu_load.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace ivrl {

std::optional<CpuTimes> parse_cpu_times(const std::string& proc_stat) {
  std::istringstream in(proc_stat.substr(0, proc_stat.find('\n')));
  std::string label;
  in >> label;
  if (label != "cpu") return std::nullopt;
  std::vector<std::uint64_t> fields;
  for (std::uint64_t value = 0; fields.size() < 8 && in >> value;) fields.push_back(value);
  if (fields.size() < 4) return std::nullopt;  // user nice system idle [iowait irq softirq steal]
  fields.resize(8, 0);
  CpuTimes times;
  times.busy = fields[0] + fields[1] + fields[2] + fields[5] + fields[6] + fields[7];
  times.idle = fields[3] + fields[4];
  return times;
}

double busy_cores_between(const CpuTimes& before, const CpuTimes& after, int cores) {
  if (after.busy < before.busy || after.idle < before.idle) return 0;
  const double busy = static_cast<double>(after.busy - before.busy);
  const double total = busy + static_cast<double>(after.idle - before.idle);
  return total > 0 ? cores * busy / total : 0;
}

namespace {
std::optional<CpuTimes> read_cpu_times() {
  std::ifstream file("/proc/stat");
  std::string line;
  if (!std::getline(file, line)) return std::nullopt;
  return parse_cpu_times(line);
}
}  // namespace

std::optional<double> measure_busy_cores(double seconds) {
  const std::optional<CpuTimes> before = read_cpu_times();
  if (!before) return std::nullopt;
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const std::optional<CpuTimes> after = read_cpu_times();
  if (!after) return std::nullopt;
  const auto cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  return busy_cores_between(*before, *after, cores);
}

}  // namespace ivrl
