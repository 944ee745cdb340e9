#pragma once
// The classic cart-pole (Barto, Sutton & Anderson 1983) with Gymnasium CartPole-v1's constants, Euler
// integration and termination. Observation [x, ẋ, θ, θ̇] as floats; actions 0 = push left, 1 = push right.
// Utilities: alive (1 per step, the native reward), centered (1 − |x|/2.4) and upright (1 − |θ|/12°).

#include <cstdint>

#include "core/rng.h"
#include "envs/env.h"

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::envs {

struct CartPoleConfig {
  int max_steps = 500;  ///< truncation after this many steps (CartPole-v1: 500)

  void describe(ConfigSchema& schema);
};

/// Physical state of the cart and pole (SI units, radians).
struct CartPoleState {
  double x = 0;          ///< cart position, m
  double x_dot = 0;      ///< cart velocity, m/s
  double theta = 0;      ///< pole angle from vertical, rad
  double theta_dot = 0;  ///< pole angular velocity, rad/s
};

/// Gymnasium CartPole-v1's constants.
struct CartPolePhysics {
  static constexpr double kGravity = 9.8;
  static constexpr double kCartMass = 1.0;
  static constexpr double kPoleMass = 0.1;
  static constexpr double kTotalMass = kCartMass + kPoleMass;
  static constexpr double kHalfLength = 0.5;
  static constexpr double kPoleMassLength = kPoleMass * kHalfLength;
  static constexpr double kForce = 10.0;
  static constexpr double kTau = 0.02;
  static constexpr double kXThreshold = 2.4;
  static constexpr double kThetaThreshold = 12.0 * 2.0 * 3.14159265358979323846 / 360.0;
};

/// One Euler step of the cart-pole equations of motion under `action` (0 left, 1 right).
CartPoleState cartpole_dynamics(const CartPoleState& state, int action);

class CartPole final : public Env {
 public:
  explicit CartPole(const CartPoleConfig& config = {});

  const EnvSpec& spec() const override { return spec_; }
  void reset(std::uint64_t seed, ObsSlot obs) override;
  StepResult step(int action, ObsSlot obs) override;

  const CartPoleState& state() const { return state_; }
  /// Places the cart at `state` mid-episode (tests and hand-made situations).
  void set_state(const CartPoleState& state) { state_ = state; }

 private:
  void write_obs(ObsSlot obs) const;

  EnvSpec spec_;
  int max_steps_;
  Rng rng_;
  CartPoleState state_;
  int steps_ = 0;
  double score_ = 0;
};

}  // namespace ivrl::envs
