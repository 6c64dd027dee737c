#pragma once

#include <string>

#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/world/result.hpp"

namespace p2p::world {

/// The car: kinematic-bicycle geometry and limits, rear-axle reference
/// (`config/vehicle.yaml`). Defaults equal the shipped file.
struct VehicleParams {
  double wheelbase_m = 2.9;
  double length_m = 4.7;
  double width_m = 1.9;
  double rear_overhang_m = 0.9;  ///< rear axle to rear bumper; front overhang is the rest
  double height_m = 1.5;
  double max_steering_rad = 0.6;         ///< |delta| limit
  double max_steering_rate_rad_s = 1.0;  ///< |d delta / dt| limit
  double min_speed_m_s = -3.0;
  double max_speed_m_s = 12.0;
  double max_accel_m_s2 = 3.0;
  double max_decel_m_s2 = 3.0;  ///< magnitude of the strongest braking

  /// The footprint relative to the rear axle.
  geometry::BoxFootprint footprint() const {
    return {length_m, width_m, 0.5 * length_m - rear_overhang_m};
  }
  double frontOverhang() const { return length_m - wheelbase_m - rear_overhang_m; }
  double minTurningRadius() const;
};

/// Loads `path`; errors name file:line: field and what was expected; unknown keys are errors.
Result<VehicleParams> loadVehicleParams(const std::string& path);

}  // namespace p2p::world
