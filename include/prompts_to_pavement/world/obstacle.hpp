#pragma once

#include <optional>
#include <string>
#include <vector>

#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/geometry/pose2d.hpp"

namespace p2p::world {

enum class ObstacleType { fire_truck, car, truck, bus, pedestrian, cyclist, cone, barrier };

/// The scenario-file spelling ("fire_truck", ...).
const char* toString(ObstacleType type);
std::optional<ObstacleType> parseObstacleType(const std::string& text);
/// All types, in declaration order (for messages and iteration).
const std::vector<ObstacleType>& allObstacleTypes();

/// A waypoint of a timed path: position at sim time t.
struct TimedWaypoint {
  double x = 0.0;
  double y = 0.0;
  double t = 0.0;
};

/// A box obstacle. `pose` is the centre of its footprint at t = 0. Motion: static when
/// speed == 0 and the path is empty; constant `speed` along `pose.yaw` otherwise; with a
/// non-empty `path` (times strictly increasing) it moves linearly between waypoints, facing
/// its direction of travel, and holds the first/last waypoint before/after the path.
struct Obstacle {
  ObstacleType type = ObstacleType::car;
  geometry::Pose2D pose;
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
  double speed = 0.0;  ///< m/s along pose.yaw; negative drives backwards
  std::vector<TimedWaypoint> path;

  bool isMoving() const { return speed != 0.0 || path.size() >= 2; }
  geometry::Pose2D poseAt(double t) const;
  geometry::OrientedBox footprintAt(double t) const;
};

}  // namespace p2p::world
