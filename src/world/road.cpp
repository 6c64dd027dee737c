#include "prompts_to_pavement/world/road.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::world {
namespace {

// The arc at a vertex may take up to half of each adjacent segment, so that the arcs of
// neighbouring vertices never overlap, and passes at most this far inside the vertex, so
// that obstacles and goals written against the polyline stay in their lane ...
constexpr double kMaxVertexDeviation_m = 2.0;
// ... unless that leaves a lane's centre a radius below this: a sharp vertex (60 to 90
// degrees) is rounded as widely as a car needs to drive it (a turning radius of about 4 m,
// and the front of its body swinging out by its length squared over twice the radius).
constexpr double kMinLaneCenterRadius_m = 12.0;
// Arcs are sampled so that the heading turns by at most a degree per segment and no chord
// is longer than a metre: lane offsets then project back within a few centimetres.
constexpr double kMaxArcStep_rad = geometry::kPi / 180.0;
constexpr double kMaxArcChord_m = 1.0;
// Vertices that turn less than this are kept as they are.
constexpr double kMinTurn_rad = 1e-6;

struct RoundedCenterline {
  geometry::Polyline line;
  std::vector<Bend> bends;
};

std::string describeVertex(std::size_t index, const Vec2& vertex) {
  char text[64];
  std::snprintf(text, sizeof(text), "vertex %zu (%.2f, %.2f)", index, vertex.x(), vertex.y());
  return text;
}

// Replaces every turning vertex of `given` by the arc tangent to both of its segments.
RoundedCenterline roundVertices(const geometry::Polyline& given, double half_width_m,
                                double outermost_lane_center_m) {
  const std::vector<Vec2>& points = given.points();
  RoundedCenterline rounded;
  std::vector<Vec2> samples = {points.front()};
  double station_m = 0.0;  // of the last sample along the rounded centerline
  const auto add = [&](const Vec2& sample) {
    station_m += (sample - samples.back()).norm();
    samples.push_back(sample);
  };
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Vec2 incoming = points[i] - points[i - 1];
    const Vec2 outgoing = points[i + 1] - points[i];
    const Vec2 in_direction = incoming.normalized();
    const Vec2 out_direction = outgoing.normalized();
    const double turn =
        std::atan2(geometry::cross(in_direction, out_direction), in_direction.dot(out_direction));
    if (std::abs(turn) < kMinTurn_rad) continue;
    const double half_turn = 0.5 * std::abs(turn);
    const double room_m = 0.5 * std::min(incoming.norm(), outgoing.norm());
    const double radius =
        std::min(room_m / std::tan(half_turn),
                 std::max(kMaxVertexDeviation_m / (1.0 / std::cos(half_turn) - 1.0),
                          kMinLaneCenterRadius_m + outermost_lane_center_m));
    if (radius <= half_width_m) {
      char text[256];
      std::snprintf(text, sizeof(text),
                    ": turns by %.1f degrees with %.1f m and %.1f m segments, which leaves room "
                    "for an arc of %.2f m radius, but the road's edges lie %.2f m from the "
                    "centerline (lengthen the segments or soften the bend)",
                    std::abs(turn) * 180.0 / geometry::kPi, incoming.norm(), outgoing.norm(),
                    radius, half_width_m);
      throw std::invalid_argument(describeVertex(i, points[i]) + text);
    }
    const double tangent_m = radius * std::tan(half_turn);
    const double side = turn > 0.0 ? 1.0 : -1.0;
    const Vec2 start = points[i] - tangent_m * in_direction;
    const Vec2 end = points[i] + tangent_m * out_direction;
    Bend bend;
    bend.vertex = i;
    bend.center = start + side * radius * Vec2(-in_direction.y(), in_direction.x());
    bend.radius_m = radius;
    bend.turn_rad = turn;
    const int steps = static_cast<int>(std::ceil(
        std::max(std::abs(turn) / kMaxArcStep_rad, radius * std::abs(turn) / kMaxArcChord_m)));
    const double start_heading = std::atan2(in_direction.y(), in_direction.x());
    add(start);
    bend.start_station_m = station_m;
    for (int k = 1; k < steps; ++k) {
      const double heading = start_heading + turn * k / steps;
      add(bend.center + side * radius * Vec2(std::sin(heading), -std::cos(heading)));
    }
    add(end);
    bend.end_station_m = station_m;
    rounded.bends.push_back(bend);
  }
  add(points.back());
  // Where two arcs meet halfway along a segment, the Polyline drops the repeated point.
  rounded.line = geometry::Polyline(std::move(samples));
  return rounded;
}

}  // namespace

const char* toString(LaneDirection direction) {
  return direction == LaneDirection::forward ? "forward" : "backward";
}

Road::Road(geometry::Polyline centerline, std::vector<Lane> lanes, double shoulder_width)
    : given_centerline_(std::move(centerline)),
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
  if (!given_centerline_.empty()) {
    double outermost_lane_center_m = 0.0;
    for (const Lane& lane : lanes_) {
      outermost_lane_center_m = std::max(outermost_lane_center_m, std::abs(lane.offset));
    }
    RoundedCenterline rounded =
        roundVertices(given_centerline_, std::max(std::abs(edgeLeft()), std::abs(edgeRight())),
                      outermost_lane_center_m);
    centerline_ = std::move(rounded.line);
    bends_ = std::move(rounded.bends);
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
  return laneFromProjection(centerline_.project(point));
}

std::optional<LaneMatch> Road::laneFromProjection(
    const geometry::PolylineProjection& projection) const {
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
  if (centerline_.empty() || !isWithinEnds(centerline_, point)) return Surface::off_road;
  const geometry::PolylineProjection projection = centerline_.project(point);
  if (laneFromProjection(projection)) return Surface::lane;
  return projection.lateral_m >= edgeRight() && projection.lateral_m <= edgeLeft()
             ? Surface::shoulder
             : Surface::off_road;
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

Road reversed(const Road& road) {
  std::vector<Vec2> points = road.givenCenterline().points();
  std::reverse(points.begin(), points.end());
  std::vector<Lane> lanes = road.lanes();
  for (Lane& lane : lanes) {
    lane.offset = -lane.offset;
    lane.direction =
        lane.direction == LaneDirection::forward ? LaneDirection::backward : LaneDirection::forward;
  }
  return Road(geometry::Polyline(std::move(points)), std::move(lanes), road.shoulderWidth());
}

}  // namespace p2p::world
