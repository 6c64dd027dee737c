#include "prompts_to_pavement/world/goal_rules.hpp"

#include <cmath>
#include <cstdio>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::world {
namespace {

std::string formatPoint(const geometry::Pose2D& pose) {
  char text[64];
  std::snprintf(text, sizeof(text), "(%.2f, %.2f)", pose.x, pose.y);
  return text;
}

}  // namespace

std::optional<std::string> goalRefusal(const geometry::Pose2D& goal, const Road& road,
                                       LaneDirection our_direction) {
  if (!road.isDrivable(geometry::position(goal), /*include_shoulder=*/true)) {
    return "goal " + formatPoint(goal) +
           " is off the road (expected a point on a lane or shoulder)";
  }
  const geometry::PolylineProjection projection = road.locate(geometry::position(goal));
  const Lane* lane = nullptr;
  if (const auto match = road.laneAt(geometry::position(goal))) {
    lane = match->lane;
  } else {
    // On a shoulder: the lane beside it.
    for (const Lane& candidate : road.lanes()) {
      if (!lane || std::abs(candidate.offset - projection.lateral_m) <
                       std::abs(lane->offset - projection.lateral_m)) {
        lane = &candidate;
      }
    }
  }
  if (lane && lane->direction != our_direction) {
    return "goal " + formatPoint(goal) + " lies " +
           (road.laneAt(geometry::position(goal)) ? "in" : "on the shoulder beside") + " lane '" +
           lane->id + "', which runs against our direction (" + toString(our_direction) +
           "); the lane rules never let the car stop there";
  }
  const double travel_heading =
      our_direction == LaneDirection::forward
          ? projection.heading_rad
          : geometry::normalizeAngle(projection.heading_rad + geometry::kPi);
  const double off = std::abs(geometry::normalizeAngle(goal.yaw - travel_heading));
  if (off > 0.5 * geometry::kPi) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "goal %s faces backwards: its heading %.2f rad is %.2f rad off the lane's "
                  "direction of travel (%.2f rad there); the car may not drive against it",
                  formatPoint(goal).c_str(), goal.yaw, off, travel_heading);
    return std::string(text);
  }
  return std::nullopt;
}

}  // namespace p2p::world
