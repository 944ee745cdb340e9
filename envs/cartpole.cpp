#include "envs/cartpole.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/config.h"

namespace ivrl::envs {

void CartPoleConfig::describe(ConfigSchema& schema) {
  schema.add("max_steps", &max_steps, "truncation after this many steps (CartPole-v1: 500)").min(1);
}

CartPoleState cartpole_dynamics(const CartPoleState& s, int action) {
  using P = CartPolePhysics;
  const double force = action == 1 ? P::kForce : -P::kForce;
  const double cos_theta = std::cos(s.theta);
  const double sin_theta = std::sin(s.theta);
  const double temp = (force + P::kPoleMassLength * s.theta_dot * s.theta_dot * sin_theta) / P::kTotalMass;
  const double theta_acc = (P::kGravity * sin_theta - cos_theta * temp) /
                           (P::kHalfLength * (4.0 / 3.0 - P::kPoleMass * cos_theta * cos_theta / P::kTotalMass));
  const double x_acc = temp - P::kPoleMassLength * theta_acc * cos_theta / P::kTotalMass;
  // Gymnasium's default "euler" integrator: positions use the old velocities.
  return CartPoleState{s.x + P::kTau * s.x_dot, s.x_dot + P::kTau * x_acc, s.theta + P::kTau * s.theta_dot,
                       s.theta_dot + P::kTau * theta_acc};
}

CartPole::CartPole(const CartPoleConfig& config) : max_steps_(config.max_steps) {
  spec_.name = "cartpole";
  spec_.obs_type = ObsType::kVector;
  spec_.obs_shape = {4};
  spec_.num_actions = 2;
  spec_.action_names = {"push_left", "push_right"};
  spec_.utilities = {{"alive", 1.F, "1 for every step the pole stays up (the native reward)"},
                     {"centered", 1.F, "1 - |x| / 2.4: 1 at the track's centre, 0 at its edge"},
                     {"upright", 1.F, "1 - |theta| / 12 deg: 1 when vertical, 0 at the failure angle"}};
  spec_.frame_skip = 1;
  spec_.max_episode_tics = config.max_steps;
}

void CartPole::write_obs(ObsSlot obs) const {
  assert(obs.size() == spec_.obs_bytes());
  float* values = obs_values(obs);
  values[0] = static_cast<float>(state_.x);
  values[1] = static_cast<float>(state_.x_dot);
  values[2] = static_cast<float>(state_.theta);
  values[3] = static_cast<float>(state_.theta_dot);
}

void CartPole::reset(std::uint64_t seed, ObsSlot obs) {
  rng_.reseed(seed);
  state_ = CartPoleState{rng_.uniform(-0.05, 0.05), rng_.uniform(-0.05, 0.05), rng_.uniform(-0.05, 0.05),
                         rng_.uniform(-0.05, 0.05)};
  steps_ = 0;
  score_ = 0;
  write_obs(obs);
}

StepResult CartPole::step(int action, ObsSlot obs) {
  using P = CartPolePhysics;
  assert(action == 0 || action == 1);
  state_ = cartpole_dynamics(state_, action);
  ++steps_;
  StepResult result;
  result.reward = 1.F;  // CartPole-v1 also rewards the step that ends the episode
  result.terminated = state_.x < -P::kXThreshold || state_.x > P::kXThreshold || state_.theta < -P::kThetaThreshold ||
                      state_.theta > P::kThetaThreshold;
  result.truncated = !result.terminated && steps_ >= max_steps_;
  result.utilities[0] = 1.F;
  result.utilities[1] = static_cast<float>(1.0 - std::min(std::abs(state_.x) / P::kXThreshold, 1.0));
  result.utilities[2] = static_cast<float>(1.0 - std::min(std::abs(state_.theta) / P::kThetaThreshold, 1.0));
  score_ += result.reward;
  if (result.done()) {
    result.episode.score = score_;
    result.episode.length_steps = steps_;
    result.episode.length_tics = steps_;
  }
  write_obs(obs);
  return result;
}

}  // namespace ivrl::envs
