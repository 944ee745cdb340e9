#pragma once
// A diagnostic env for the needs: one of its two utilities is harmful. Each step the agent may work (native
// reward 1, utility "work" 1) or take the lure (native reward 0, utility "lure" 1, and the episode ends); an
// episode lasts at most 20 steps. Following the lure utility loses the native return (at best 20), so an
// innate-values agent that learns its needs correctly puts a low weight on "lure" and works every step; a
// sign or weighting error in the needs makes it chase the lure. Observation [steps left / 20, 1].

#include "envs/env.h"

namespace ivrl::envs {

class Lure final : public Env {
 public:
  static constexpr int kSteps = 20;

  Lure();

  const EnvSpec& spec() const override { return spec_; }
  void reset(std::uint64_t seed, ObsSlot obs) override;
  StepResult step(int action, ObsSlot obs) override;

 private:
  void write_obs(ObsSlot obs) const;

  EnvSpec spec_;
  int steps_ = 0;
  double score_ = 0;
};

}  // namespace ivrl::envs
