#pragma once

#include <cmath>

#include "prompts_to_pavement/geometry/vec2.hpp"

namespace p2p::control {

/// A tracked road user as the controller sees it: an oriented box moving at constant speed
/// and turn rate. `position` and `velocity` are in the map frame and hold at the time the
/// controller computes its next command; the box is `length_m` along `yaw_rad` and
/// `width_m` across it. A road user on a bend turns with the road (`yaw_rate_rad_s`, its
/// speed along the road times the road's curvature), so its predicted box follows the bend
/// instead of leaving it along the tangent: an oncoming car cutting into our lane on a bend
/// is seen to sweep our lane, not to drive off outward.
struct MovingObstacle {
  geometry::Vec2 position = geometry::Vec2::Zero();
  geometry::Vec2 velocity = geometry::Vec2::Zero();  ///< m/s
  double length_m = 0.0;
  double width_m = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_rad_s = 0.0;  ///< the velocity's and the box's turn rate
  int track_id = 0;  ///< the obstacle tracker's id; 0 when it does not come from a tracker

  /// Where the box's centre is `time_s` from now: along a circular arc at constant speed and
  /// turn rate (a straight line without turning).
  geometry::Vec2 predictedPosition(double time_s) const {
    const double turned = yaw_rate_rad_s * time_s;
    if (std::abs(turned) < 1e-6) return position + velocity * time_s;
    // The chord of the arc: the velocity turned by half the angle, times 2 sin(a/2) / rate.
    const double half = 0.5 * turned;
    const double chord = std::sin(half) / (0.5 * yaw_rate_rad_s);
    const double c = std::cos(half), s = std::sin(half);
    return position + chord * geometry::Vec2(c * velocity.x() - s * velocity.y(),
                                             s * velocity.x() + c * velocity.y());
  }
  /// The box's heading `time_s` from now.
  double predictedYaw(double time_s) const { return yaw_rad + yaw_rate_rad_s * time_s; }
};

}  // namespace p2p::control
