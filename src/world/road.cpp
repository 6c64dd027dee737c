#include "prompts_to_pavement/world/road.hpp"

#include <algorithm>
#include <limits>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::world {

const char* toString(LaneDirection direction) {
  return direction == LaneDirection::forward ? "forward" : "backward";
}

Road::Road(geometry::Polyline centerline, std::vector<Lane> lanes, double shoulder_width)
    : centerline_(std::move(centerline)),
      lanes_(std::move(lanes)),
      shoulder_width_(shoulder_width) {
  if (!lanes_.empty()) {
    carriageway_left_ = -std::numeric_limits<double>::infinity();
    carriageway_right_ = std::numeric_limits<double>::infinity();
    for (const Lane& lane : lanes_) {
      carriageway_left_ = std::max(carriageway_left_, lane.leftEdge());
      carriageway_right_ = std::min(carriageway_right_, lane.rightEdge());
    }
  }
  if (!centerline_.empty()) {
    left_edge_ = centerline_.offset(edgeLeft());
    right_edge_ = centerline_.offset(edgeRight());
  }
}

const Lane* Road::findLane(const std::string& id) const {
  const auto it =
      std::find_if(lanes_.begin(), lanes_.end(), [&](const Lane& lane) { return lane.id == id; });
  return it == lanes_.end() ? nullptr : &*it;
}

namespace {

// Points past either end of the centerline project onto an end vertex; they are off the road.
bool isWithinEnds(const geometry::Polyline& centerline, const Vec2& point) {
  const auto& points = centerline.points();
  const Vec2 first_direction = points[1] - points[0];
  const Vec2 last_direction = points.back() - points[points.size() - 2];
  constexpr double kTolerance = 1e-9;
  return (point - points.front()).dot(first_direction) >= -kTolerance &&
         (point - points.back()).dot(last_direction) <= kTolerance;
}

}  // namespace

std::optional<LaneMatch> Road::laneAt(const Vec2& point) const {
  if (centerline_.empty() || !isWithinEnds(centerline_, point)) return std::nullopt;
  const geometry::PolylineProjection projection = centerline_.project(point);
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    const Lane& lane = lanes_[i];
    if (projection.lateral_m < lane.rightEdge() || projection.lateral_m > lane.leftEdge()) continue;
    LaneMatch match;
    match.index = i;
    match.lane = &lane;
    match.direction = lane.direction;
    match.station_m = projection.station_m;
    match.offset_from_center_m = projection.lateral_m - lane.offset;
    match.travel_heading_rad =
        lane.direction == LaneDirection::forward
            ? projection.heading_rad
            : geometry::normalizeAngle(projection.heading_rad + geometry::kPi);
    return match;
  }
  return std::nullopt;
}

Surface Road::surfaceAt(const Vec2& point) const {
  if (laneAt(point)) return Surface::lane;
  if (centerline_.empty() || !isWithinEnds(centerline_, point)) return Surface::off_road;
  const double lateral = centerline_.project(point).lateral_m;
  return lateral >= edgeRight() && lateral <= edgeLeft() ? Surface::shoulder : Surface::off_road;
}

bool Road::isDrivable(const Vec2& point, bool include_shoulder) const {
  const Surface surface = surfaceAt(point);
  return surface == Surface::lane || (include_shoulder && surface == Surface::shoulder);
}

bool Road::containsBox(const geometry::OrientedBox& box) const {
  if (centerline_.empty()) return false;
  const auto corners = box.corners();
  return std::all_of(corners.begin(), corners.end(), [this](const Vec2& corner) {
    if (!isWithinEnds(centerline_, corner)) return false;
    const double lateral = centerline_.project(corner).lateral_m;
    return lateral >= edgeRight() && lateral <= edgeLeft();
  });
}

Vec2 Road::laneCenterAt(const Lane& lane, double station_m) const {
  return centerline_.offsetPoint(station_m, lane.offset);
}

geometry::Pose2D Road::lanePoseAt(const Lane& lane, double station_m) const {
  const Vec2 center = laneCenterAt(lane, station_m);
  double yaw = centerline_.headingAt(station_m);
  if (lane.direction == LaneDirection::backward)
    yaw = geometry::normalizeAngle(yaw + geometry::kPi);
  return {center.x(), center.y(), yaw};
}

}  // namespace p2p::world
