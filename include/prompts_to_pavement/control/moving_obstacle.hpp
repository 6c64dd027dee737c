#pragma once

#include "prompts_to_pavement/geometry/vec2.hpp"

namespace p2p::control {

/// A tracked road user as the controller sees it: an oriented box moving at constant
/// velocity. `position` and `velocity` are in the map frame and hold at the time the
/// controller computes its next command; the box is `length_m` along `yaw_rad` and
/// `width_m` across it.
struct MovingObstacle {
  geometry::Vec2 position = geometry::Vec2::Zero();
  geometry::Vec2 velocity = geometry::Vec2::Zero();  ///< m/s
  double length_m = 0.0;
  double width_m = 0.0;
  double yaw_rad = 0.0;
  int track_id = 0;  ///< the obstacle tracker's id; 0 when it does not come from a tracker

  /// Where the box's centre is `time_s` from now under constant velocity.
  geometry::Vec2 predictedPosition(double time_s) const { return position + velocity * time_s; }
};

}  // namespace p2p::control
