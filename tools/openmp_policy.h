#pragma once
// OpenMP's wait policy for the training tools. LibTorch's intra-op threads are libgomp's, whose default
// policy spins at every barrier; beside another busy process a spinning thread takes the core the thread it
// waits for needs. Measured (`ivrl-bench train --algo ppo --env defend_the_center`, 2 torch threads):
// beside `yes > /dev/null` 359 agent steps/s spinning vs 828 passive; two trainings at once 241 each vs
// 851-867 each. On an idle machine spinning is faster (PPO 1,242 vs 1,047, IV-A2C 2,816 vs 2,220, medians
// of 3 interleaved runs), so the policy follows the load: libgomp reads OMP_WAIT_POLICY once, when it is
// loaded (before main), so when other processes keep at least half a core busy over 0.1 s the tool
// re-executes itself once with OMP_WAIT_POLICY=PASSIVE. It asks once its input is checked and before any side
// effect (bad input is refused without a second LibTorch start, ~1 s: ivrl-train's bad-input tests beside a
// busy machine 59 -> 34 s and 64 -> 37 s). A policy the environment sets is kept, either value
// (ivrl-sweep-style launchers that share the cores by design should set PASSIVE).

#include <strings.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "core/cpu_load.h"
#include "core/error.h"
#include "core/text.h"

namespace ivrl::tools {

/// Other processes' load, in cores, above which the training tools wait passively.
inline constexpr double kPassiveOpenMpBusyCores = 0.5;

/// Throws UsageError when OMP_WAIT_POLICY is set to something libgomp does not take (it would warn, use its
/// default, and the load-chosen policy would be skipped as if the user had chosen one).
inline void check_openmp_wait_policy() {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  if (policy == nullptr) return;
  std::string value = policy;  // libgomp skips blanks around the word
  value.erase(0, value.find_first_not_of(" \t"));
  value.erase(value.find_last_not_of(" \t") + 1);
  if (strcasecmp(value.c_str(), "ACTIVE") == 0 || strcasecmp(value.c_str(), "PASSIVE") == 0) return;
  throw UsageError(
      fmt::format("environment variable OMP_WAIT_POLICY='{}': expected ACTIVE or PASSIVE; set one "
                  "or unset it (then the load at start chooses)",
                  printable(policy)));
}

/// Re-executes this program with OMP_WAIT_POLICY=PASSIVE when the environment sets no policy and the
/// machine is busy; returns otherwise (also when /proc/self/exe cannot be executed).
inline void choose_openmp_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  const std::optional<double> busy = measure_busy_cores(0.1);
  if (!busy || *busy < kPassiveOpenMpBusyCores) return;
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 1) != 0) return;
  execv("/proc/self/exe", argv);
}

}  // namespace ivrl::tools
