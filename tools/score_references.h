#pragma once
// Fixed references that put the paper's four scenarios on one scale for ivrl-report's aggregates: a greedy
// score s becomes (s − random) / (target − random), so 0 is random play and 1 is issue 14's target. Fixed
// numbers (not the sweep's own worst and best runs) keep an aggregate unchanged when runs are added.

#include <optional>
#include <string>

namespace ivrl::tools {

struct ScoreReference {
  double random = 0;  ///< random play's mean score (docs/results/random-play/ENV.json: 100 episodes, seed 1)
  double target = 1;  ///< the score that meets issue 14's target for the scenario
};

/// The reference of a built-in scenario of the paper, or nothing (other scenarios stay out of aggregates).
inline std::optional<ScoreReference> score_reference(const std::string& env) {
  if (env == "defend_the_center") return ScoreReference{0.61, 18.0};  // target: >= 18
  if (env == "defend_the_line") return ScoreReference{13.05, 22.0};   // target: >= 22 (5 buttons)
  // Target: the vest in >= 50% of episodes; the tuned runs' greedy scores against their vest share (26% 1034,
  // 56% 1614, 88% 2065 / 2089, 90% 2118, 92% 2155: docs/results.md) fit 1034 + 1698 (p − 0.26), 1440 at 50%.
  if (env == "deadly_corridor") return ScoreReference{104.94, 1440.0};
  if (env == "arena") return ScoreReference{3.84, 19.2};  // target: 5 x random play
  return std::nullopt;
}

}  // namespace ivrl::tools
