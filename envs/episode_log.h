#pragma once
// Per-episode statistics gathered over many episodes, summarised as mean and standard deviation per metric
// (what ivrl-rollout and ivrl-eval print and write as <metric>_mean / <metric>_std).

#include <string>
#include <vector>

#include "envs/env.h"

namespace ivrl::envs {

struct MetricSummary {
  std::string name;  ///< score, episode_tics, kills, final_health, final_ammo, died, goal (0/1)
  double mean = 0;
  double std = 0;  ///< population standard deviation
};

class EpisodeLog {
 public:
  void add(const EpisodeStats& episode) { episodes_.push_back(episode); }
  std::size_t size() const { return episodes_.size(); }
  const std::vector<EpisodeStats>& episodes() const { return episodes_; }
  /// One summary per contract metric, in the contract's order.
  std::vector<MetricSummary> summarize() const;

 private:
  std::vector<EpisodeStats> episodes_;
};

}  // namespace ivrl::envs
