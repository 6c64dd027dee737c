#include "prompts_to_pavement/sim/bicycle_model.hpp"

#include <algorithm>
#include <cmath>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::sim {

namespace {
constexpr double kStandstillSpeed = 1e-3;
}

double BicycleModel::steeringFor(const VelocityCommand& command,
                                 double current_steering_rad) const {
  if (std::abs(command.v_m_s) < kStandstillSpeed) return current_steering_rad;
  const double steering = std::atan(command.omega_rad_s * params_.wheelbase_m / command.v_m_s);
  return std::clamp(steering, -params_.max_steering_rad, params_.max_steering_rad);
}

VehicleState BicycleModel::step(const VehicleState& state, const VelocityCommand& command,
                                double dt_s) const {
  VehicleState next = state;

  const double target_speed =
      std::clamp(command.v_m_s, params_.min_speed_m_s, params_.max_speed_m_s);
  const double speed_change = target_speed - state.speed_m_s;
  // Moving away from standstill is acceleration; toward it, braking.
  const bool is_braking = state.speed_m_s * speed_change < 0.0;
  const double max_change = (is_braking ? params_.max_decel_m_s2 : params_.max_accel_m_s2) * dt_s;
  next.speed_m_s = state.speed_m_s + std::clamp(speed_change, -max_change, max_change);

  const double target_steering = steeringFor(command, state.steering_rad);
  const double max_steer_change = params_.max_steering_rate_rad_s * dt_s;
  next.steering_rad =
      std::clamp(state.steering_rad + std::clamp(target_steering - state.steering_rad,
                                                 -max_steer_change, max_steer_change),
                 -params_.max_steering_rad, params_.max_steering_rad);

  // Exact integration along the arc of the step's mean speed and new steering angle.
  const double distance = 0.5 * (state.speed_m_s + next.speed_m_s) * dt_s;
  const double curvature = std::tan(next.steering_rad) / params_.wheelbase_m;
  const double heading_change = curvature * distance;
  const double yaw = state.pose.yaw;
  if (std::abs(heading_change) < 1e-9) {
    next.pose.x += distance * std::cos(yaw);
    next.pose.y += distance * std::sin(yaw);
  } else {
    next.pose.x += (std::sin(yaw + heading_change) - std::sin(yaw)) / curvature;
    next.pose.y += (std::cos(yaw) - std::cos(yaw + heading_change)) / curvature;
  }
  next.pose.yaw = geometry::normalizeAngle(yaw + heading_change);
  return next;
}

}  // namespace p2p::sim
