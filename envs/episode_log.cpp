#include "envs/episode_log.h"

#include <cmath>
#include <functional>

namespace ivrl::envs {

std::vector<MetricSummary> EpisodeLog::summarize() const {
  const std::vector<std::pair<const char*, std::function<double(const EpisodeStats&)>>> metrics = {
      {"score", [](const EpisodeStats& e) { return e.score; }},
      {"episode_tics", [](const EpisodeStats& e) { return static_cast<double>(e.length_tics); }},
      {"kills", [](const EpisodeStats& e) { return static_cast<double>(e.kills); }},
      {"final_health", [](const EpisodeStats& e) { return static_cast<double>(e.final_health); }},
      {"final_ammo", [](const EpisodeStats& e) { return static_cast<double>(e.final_ammo); }},
      {"died", [](const EpisodeStats& e) { return e.died ? 1.0 : 0.0; }},
      {"goal", [](const EpisodeStats& e) { return e.goal ? 1.0 : 0.0; }},
  };
  std::vector<MetricSummary> out;
  for (const auto& [name, value] : metrics) {
    MetricSummary summary{name, 0, 0};
    if (!episodes_.empty()) {
      double sum = 0;
      for (const EpisodeStats& e : episodes_) sum += value(e);
      summary.mean = sum / static_cast<double>(episodes_.size());
      double squares = 0;
      for (const EpisodeStats& e : episodes_) squares += (value(e) - summary.mean) * (value(e) - summary.mean);
      summary.std = std::sqrt(squares / static_cast<double>(episodes_.size()));
    }
    out.push_back(summary);
  }
  return out;
}

}  // namespace ivrl::envs
