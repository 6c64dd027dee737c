#pragma once

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::sim {

/// State of the car at its rear axle.
struct VehicleState {
  geometry::Pose2D pose;
  double speed_m_s = 0.0;
  double steering_rad = 0.0;
};

/// A `/cmd_vel`-style command: forward speed and yaw rate.
struct VelocityCommand {
  double v_m_s = 0.0;
  double omega_rad_s = 0.0;
};

/// Kinematic bicycle model, rear-axle reference. Each step the speed moves toward the
/// commanded v within the acceleration limits and the speed range, the steering moves toward
/// delta = atan(omega * L / v) within the rate limit and the angle limit, and the pose is
/// integrated exactly along the resulting arc. Deterministic: no randomness.
class BicycleModel {
 public:
  explicit BicycleModel(const world::VehicleParams& params) : params_(params) {}

  const world::VehicleParams& params() const { return params_; }

  /// The steering angle that realises (v, omega), clamped to the steering limit. At
  /// |v| < 1e-3 m/s omega carries no steering information and `current_steering_rad` is
  /// kept.
  double steeringFor(const VelocityCommand& command, double current_steering_rad) const;

  /// Advances `state` by `dt_s` under `command`.
  VehicleState step(const VehicleState& state, const VelocityCommand& command, double dt_s) const;

 private:
  world::VehicleParams params_;
};

}  // namespace p2p::sim
