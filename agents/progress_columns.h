#pragma once
// The columns of a run's progress.csv (and its TensorBoard scalars): the loop's counters, its metrics, and
// one needs_<utility> column per utility.

#include <string>
#include <vector>

#include "agents/training_log.h"
#include "envs/env_spec.h"

namespace ivrl::agents {

/// The column names for an env with `spec` and a loop logging `metrics`. Throws EnvError when two would share
/// a name (a utility named like a metric), naming the utility and `env`.
std::vector<std::string> progress_columns(const envs::EnvSpec& spec, const std::vector<std::string>& metrics,
                                          const std::string& env, const std::string& algo);

/// The values of `row`, in progress_columns' order.
std::vector<double> progress_values(const ProgressRow& row);

}  // namespace ivrl::agents
