#pragma once

#include "prompts_to_pavement/control/samples.hpp"
#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::control {

/// The kinematic bicycle in (v, omega) form, vectorised over a batch. Applies the car's
/// limits to the samples in place (speed range, acceleration from the current speed, yaw
/// rate at most |v| tan(max_steering) / wheelbase), then integrates with the mid-step
/// heading.
class BicycleMotionModel {
 public:
  explicit BicycleMotionModel(const world::VehicleParams& vehicle) : vehicle_(vehicle) {}

  void applyLimits(ControlSamples& controls, double current_speed_m_s, double dt_s) const;
  void rollout(const ControlSamples& controls, const geometry::Pose2D& start, double dt_s,
               Trajectories& trajectories) const;

  /// Largest yaw rate the steering allows at `speed_m_s`.
  double maxYawRate(double speed_m_s) const;

 private:
  world::VehicleParams vehicle_;
};

}  // namespace p2p::control
