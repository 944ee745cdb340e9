#pragma once
// Measures how fast a VectorEnv steps under uniformly random actions (what `ivrl-bench env` reports).

#include <cstdint>
#include <vector>

#include "envs/vector_env.h"

namespace ivrl::envs {

struct ThroughputOptions {
  std::int64_t steps = 1'000'000;  ///< agent steps per timed repetition (all envs together)
  int repeats = 5;                 ///< timed repetitions; the median is reported
  std::uint64_t seed = 0;          ///< seed of the random actions
};

struct ThroughputResult {
  double agent_steps_per_s = 0;       ///< median over repetitions
  double frames_per_s = 0;            ///< median agent steps/s × frame skip
  double min_agent_steps_per_s = 0;   ///< slowest repetition
  double max_agent_steps_per_s = 0;   ///< fastest repetition
  std::int64_t episodes = 0;          ///< episodes finished while timing
  std::int64_t steps_per_repeat = 0;  ///< agent steps each repetition timed: whole vector steps, at least one
  std::vector<double> samples;        ///< agent steps/s of each repetition
};

/// Resets `env`, runs one untimed warm-up of steps/10, then `repeats` timed runs of `steps` agent steps
/// (rounded down to whole vector steps of num_envs, at least one).
ThroughputResult measure_throughput(VectorEnv& env, const ThroughputOptions& options);

}  // namespace ivrl::envs
