#pragma once

#include <optional>
#include <string>
#include <vector>

#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/geometry/polyline.hpp"

namespace p2p::world {

using geometry::Vec2;

/// `forward` lanes are driven along the centerline's direction, `backward` lanes against it.
enum class LaneDirection { forward, backward };

const char* toString(LaneDirection direction);

/// One lane as an offset band along the centerline.
struct Lane {
  std::string id;
  double offset = 0.0;  ///< lane centre, metres left (> 0) or right (< 0) of the centerline
  double width = 0.0;
  LaneDirection direction = LaneDirection::forward;

  double leftEdge() const { return offset + 0.5 * width; }
  double rightEdge() const { return offset - 0.5 * width; }
};

/// Which lane a point is in and how far it is from that lane's centre.
struct LaneMatch {
  std::size_t index = 0;  ///< into Road::lanes()
  const Lane* lane = nullptr;
  LaneDirection direction = LaneDirection::forward;
  double station_m = 0.0;
  /// Signed lateral offset from the lane centre (> 0 left of the centerline direction).
  double offset_from_center_m = 0.0;
  /// The direction a car legally travels in this lane at this station.
  double travel_heading_rad = 0.0;
};

/// What the surface is at a point.
enum class Surface { lane, shoulder, off_road };

/// One rounded vertex of the given centerline: a circular arc tangent to both segments.
struct Bend {
  std::size_t vertex = 0;  ///< index into the given centerline's points
  Vec2 center;
  double radius_m = 0.0;
  double turn_rad = 0.0;         ///< signed heading change, > 0 to the left
  double start_station_m = 0.0;  ///< where the arc leaves and rejoins the straights,
  double end_station_m = 0.0;    ///< as stations of the rounded centerline
};

/// A road: a centerline, lanes as lateral bands along it, and a shoulder of `shoulder_width`
/// beyond the outermost lane edge on both sides. Lanes are assumed not to overlap; the
/// carriageway spans from the lowest right edge to the highest left edge.
///
/// The given centerline is a polyline; every vertex where it turns is rounded by a circular
/// arc (bends()), sampled finely enough that its heading changes by at most 1 degree per
/// segment. The arc passes at most 2 m inside the vertex, or wider where that would leave a
/// lane's centre under a 12 m radius (a sharp vertex, 60 to 90 degrees), and takes at most
/// half of each adjacent segment. Every geometric query (stations, offsets, lanes, surfaces, edges)
/// answers on the rounded centerline().
class Road {
 public:
  Road() = default;
  /// Throws std::invalid_argument when a vertex leaves no room for an arc wider than the
  /// road's half width (its inner edge would fold over).
  Road(geometry::Polyline centerline, std::vector<Lane> lanes, double shoulder_width);

  /// The rounded centerline: the one to take geometry from.
  const geometry::Polyline& centerline() const { return centerline_; }
  /// The polyline as given (a scenario file's points), before its vertices were rounded.
  const geometry::Polyline& givenCenterline() const { return given_centerline_; }
  const std::vector<Bend>& bends() const { return bends_; }
  const std::vector<Lane>& lanes() const { return lanes_; }
  double shoulderWidth() const { return shoulder_width_; }
  double length() const { return centerline_.length(); }

  /// Lateral extent of the lanes (carriageway), metres from the centerline.
  double carriagewayLeft() const { return carriageway_left_; }
  double carriagewayRight() const { return carriageway_right_; }
  /// Lateral extent including the shoulders: the physical road edges.
  double edgeLeft() const { return carriageway_left_ + shoulder_width_; }
  double edgeRight() const { return carriageway_right_ - shoulder_width_; }

  const Lane* findLane(const std::string& id) const;

  /// Station / lateral offset of `point` against the rounded centerline.
  geometry::PolylineProjection locate(const Vec2& point) const {
    return centerline_.project(point);
  }
  /// The lane containing `point`; nullopt on the shoulder, off the road, or beyond the
  /// road's ends.
  std::optional<LaneMatch> laneAt(const Vec2& point) const;
  Surface surfaceAt(const Vec2& point) const;
  /// On a lane, or also on the shoulder when `include_shoulder`.
  bool isDrivable(const Vec2& point, bool include_shoulder = false) const;
  /// True when every corner of `box` and its centre lies between the road edges
  /// (shoulders included) and within the road's ends.
  bool containsBox(const geometry::OrientedBox& box) const;

  /// Centre of a lane at a station, and the pose a car following the lane has there.
  Vec2 laneCenterAt(const Lane& lane, double station_m) const;
  geometry::Pose2D lanePoseAt(const Lane& lane, double station_m) const;

  /// The two physical road edges (shoulder outer boundaries) as polylines: LiDAR and
  /// collision geometry.
  const geometry::Polyline& leftEdgeLine() const { return left_edge_; }
  const geometry::Polyline& rightEdgeLine() const { return right_edge_; }

 private:
  /// The lane at a point within the road's ends, from its projection onto the centerline.
  std::optional<LaneMatch> laneFromProjection(const geometry::PolylineProjection& projection) const;

  geometry::Polyline given_centerline_;
  geometry::Polyline centerline_;
  std::vector<Bend> bends_;
  std::vector<Lane> lanes_;
  double shoulder_width_ = 0.0;
  double carriageway_left_ = 0.0;
  double carriageway_right_ = 0.0;
  geometry::Polyline left_edge_;
  geometry::Polyline right_edge_;
};

/// The same road described from its other end: the given centerline drawn the other way,
/// each lane's offset negated and its direction flipped, so every point keeps its lane and
/// every lane the way its traffic drives. Road-frame searches that run along the centerline
/// use it for a car whose lanes run against it.
Road reversed(const Road& road);

}  // namespace p2p::world
