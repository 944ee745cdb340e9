#include "agents/world_row.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace ivrl::agents {

namespace {

constexpr std::size_t kHeader = 8;  // steps, frames, episodes, ended, 3 weighted means, rate

}  // namespace

std::vector<double> row_sums(const ProgressRow& row) {
  const double ended = row.episodes > 0 ? 1.0 : 0.0;
  std::vector<double> sums = {static_cast<double>(row.env_steps),
                              static_cast<double>(row.frames),
                              static_cast<double>(row.episodes),
                              ended,
                              ended * row.score_mean,
                              ended * row.innate_return_mean,
                              ended * row.episode_tics_mean,
                              row.agent_steps_per_s};
  sums.insert(sums.end(), row.metrics.begin(), row.metrics.end());
  sums.insert(sums.end(), row.needs.begin(), row.needs.end());
  return sums;
}

ProgressRow world_row(const std::vector<double>& sums, int world_size, std::size_t metrics, std::size_t needs) {
  if (sums.size() != kHeader + metrics + needs || world_size < 1) {
    throw std::invalid_argument("world_row: sums do not match the row's layout");
  }
  ProgressRow row;
  row.env_steps = std::llround(sums[0]);
  row.frames = std::llround(sums[1]);
  row.episodes = std::llround(sums[2]);
  const double ended = sums[3];
  if (ended > 0) {
    row.score_mean = sums[4] / ended;
    row.innate_return_mean = sums[5] / ended;
    row.episode_tics_mean = sums[6] / ended;
  }
  row.agent_steps_per_s = sums[7];
  for (std::size_t i = 0; i < metrics; ++i) row.metrics.push_back(sums[kHeader + i] / world_size);
  for (std::size_t i = 0; i < needs; ++i) row.needs.push_back(sums[kHeader + metrics + i] / world_size);
  return row;
}

}  // namespace ivrl::agents
