#include "agents/progress_columns.h"

#include <fmt/format.h>

#include <set>

#include "core/error.h"

namespace ivrl::agents {

std::vector<std::string> progress_columns(const envs::EnvSpec& spec, const std::vector<std::string>& metrics,
                                          const std::string& env, const std::string& algo) {
  std::vector<std::string> columns = {
      "env_steps", "frames", "episodes", "score_mean", "innate_return_mean", "episode_tics_mean", "agent_steps_per_s"};
  columns.insert(columns.end(), metrics.begin(), metrics.end());
  for (const std::string& name : spec.utility_names()) columns.push_back("needs_" + name);
  std::set<std::string> seen;
  for (const std::string& column : columns) {
    if (!seen.insert(column).second) {
      throw EnvError(
          fmt::format("env {}: its utility '{}' makes the progress.csv column '{}', which {} also logs; "
                      "rename the utility in the scenario file",
                      env, column.substr(6), column, algo));
    }
  }
  return columns;
}

std::vector<double> progress_values(const ProgressRow& row) {
  std::vector<double> values = {static_cast<double>(row.env_steps),
                                static_cast<double>(row.frames),
                                static_cast<double>(row.episodes),
                                row.score_mean,
                                row.innate_return_mean,
                                row.episode_tics_mean,
                                row.agent_steps_per_s};
  values.insert(values.end(), row.metrics.begin(), row.metrics.end());
  values.insert(values.end(), row.needs.begin(), row.needs.end());
  return values;
}

}  // namespace ivrl::agents
