#pragma once
// What the learning tests share: train an algorithm with its shipped CartPole preset and several seeds,
// evaluating greedily every few thousand steps, and count the seeds that reach a return threshold within the
// preset's budget. A run that learns crosses the threshold at some evaluation; when it crosses it depends on
// the floating-point path (BLAS kernel, threads), so the tests ask for k of n seeds, not one exact run.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "agents/training_loop.h"
#include "core/config.h"
#include "envs/cartpole.h"
#include "networks/device.h"
#include "tools/presets.h"

namespace ivrl::agents::testing {

/// What a learning test asks of one algorithm.
struct LearningTarget {
  double threshold = 195;            ///< mean greedy return over eval_episodes
  int eval_episodes = 20;            ///< greedy episodes per evaluation
  std::int64_t eval_every = 5000;    ///< agent steps between evaluations
  std::vector<std::uint64_t> seeds;  ///< the seeds tried, in order
  int required = 2;                  ///< how many of them must reach the threshold
};

/// The learning tests' target: 195 over 20 greedy episodes, evaluated every `eval_every` steps, for at least 2
/// of seeds 1, 2, 3.
inline LearningTarget two_of_three_seeds(std::int64_t eval_every) {
  LearningTarget target;
  target.eval_every = eval_every;
  target.seeds = {1, 2, 3};
  target.required = 2;
  return target;
}

/// One seed's run.
struct SeedOutcome {
  std::uint64_t seed = 0;
  bool reached = false;                         ///< an evaluation reached the threshold
  std::int64_t steps = 0;                       ///< agent steps trained when it stopped
  double best_eval = -1e300;                    ///< the best evaluation seen
  std::vector<double> needs_first, needs_last;  ///< the needs weights of the first and last progress rows
};

/// The shipped tuned CartPole preset of `algo` with `seed`.
inline TrainConfig cartpole_preset(const std::string& algo, std::uint64_t seed) {
  TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  config.algo = algo;
  config.env.name = "cartpole";
  const std::vector<tools::PresetLayer> preset = tools::preset_layers("tuned", algo, "cartpole");
  EXPECT_FALSE(preset.empty()) << algo;
  tools::load_preset(preset, schema);
  config.seed = seed;
  config.apply_algorithm();
  return config;
}

/// Trains `algo` with `seed` for its preset's budget (the schedules unchanged), stopping at the first
/// evaluation that reaches the threshold.
inline SeedOutcome train_until_solved(const std::string& algo, std::uint64_t seed, const LearningTarget& target) {
  networks::configure_torch(1);
  const TrainConfig config = cartpole_preset(algo, seed);
  const envs::CartPole probe;
  const std::unique_ptr<TrainingLoop> loop = make_training_loop(config, probe.spec(), torch::kCPU);
  SeedOutcome outcome;
  outcome.seed = seed;
  std::int64_t next_eval = target.eval_every;
  LoopHooks hooks;
  hooks.log = [&](const ProgressRow& row) {
    if (outcome.needs_first.empty()) outcome.needs_first = row.needs;
    outcome.needs_last = row.needs;
  };
  hooks.at_boundary = [&](std::int64_t steps) {
    if (steps < next_eval) return true;
    next_eval = (steps / target.eval_every + 1) * target.eval_every;
    const double mean = loop->evaluate(target.eval_episodes, seed).summarize()[0].mean;
    outcome.best_eval = std::max(outcome.best_eval, mean);
    std::printf("%s seed %llu step %lld: greedy %.1f\n", algo.c_str(), static_cast<unsigned long long>(seed),
                static_cast<long long>(steps), mean);
    outcome.reached = mean >= target.threshold;
    return !outcome.reached;
  };
  loop->run(hooks);
  outcome.steps = loop->steps();
  if (!outcome.reached) {
    const double mean = loop->evaluate(target.eval_episodes, seed).summarize()[0].mean;
    outcome.best_eval = std::max(outcome.best_eval, mean);
    outcome.reached = mean >= target.threshold;
  }
  return outcome;
}

/// Runs the seeds of `target` until `required` of them reached the threshold (or that became impossible)
/// and returns every run made.
inline std::vector<SeedOutcome> train_seeds(const std::string& algo, const LearningTarget& target) {
  std::vector<SeedOutcome> outcomes;
  int reached = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < target.seeds.size(); ++i) {
    const int left = static_cast<int>(target.seeds.size() - i);
    if (reached >= target.required || reached + left < target.required) break;
    outcomes.push_back(train_until_solved(algo, target.seeds[i], target));
    reached += outcomes.back().reached ? 1 : 0;
    std::printf("%s seed %llu: %s at step %lld (best greedy %.1f)\n", algo.c_str(),
                static_cast<unsigned long long>(outcomes.back().seed), outcomes.back().reached ? "reached" : "missed",
                static_cast<long long>(outcomes.back().steps), outcomes.back().best_eval);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %d of %zu seeds reached %.0f in %.1f s\n", algo.c_str(), reached, outcomes.size(), target.threshold,
              seconds);
  return outcomes;
}

/// How many of `outcomes` reached the threshold.
inline int count_reached(const std::vector<SeedOutcome>& outcomes) {
  int n = 0;
  for (const SeedOutcome& o : outcomes) n += o.reached ? 1 : 0;
  return n;
}

/// The total change of the needs weights between the first and last progress rows of `outcome`.
inline double needs_movement(const SeedOutcome& outcome) {
  double moved = 0;
  for (std::size_t k = 0; k < outcome.needs_first.size() && k < outcome.needs_last.size(); ++k) {
    moved += std::abs(outcome.needs_last[k] - outcome.needs_first[k]);
  }
  return moved;
}

}  // namespace ivrl::agents::testing
