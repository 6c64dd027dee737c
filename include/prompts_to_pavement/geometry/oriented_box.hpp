#pragma once

#include <array>
#include <optional>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/geometry/vec2.hpp"

namespace p2p::geometry {

/// A rectangle in the plane: centre, yaw of its length axis, full length and width.
struct OrientedBox {
  Vec2 center = Vec2::Zero();
  double yaw = 0.0;
  double length = 0.0;
  double width = 0.0;

  /// Corners counter-clockwise starting at front-left: FL, RL, RR, FR.
  std::array<Vec2, 4> corners() const;
  /// True when `point` lies inside or on the boundary.
  bool contains(const Vec2& point) const;
  /// The radius of the circle around the centre that encloses the box.
  double boundingRadius() const;
};

/// Separating-axis test; touching boxes count as overlapping.
bool overlaps(const OrientedBox& a, const OrientedBox& b);

/// Distance along the ray origin + t * direction (direction need not be unit; t is in
/// units of |direction|) to the first boundary crossing of the box, if any with t in
/// [0, max_t]. A ray starting inside the box hits at t = 0.
std::optional<double> intersectRay(const OrientedBox& box, const Vec2& origin,
                                   const Vec2& direction, double max_t);

/// Ray vs segment [a, b]: the ray parameter t in [0, max_t] of the crossing, if any.
std::optional<double> intersectRaySegment(const Vec2& origin, const Vec2& direction, const Vec2& a,
                                          const Vec2& b, double max_t);

/// A rectangular footprint fixed to a reference point (e.g. a rear axle): the box centre is
/// `center_forward_m` ahead of the reference along its yaw.
struct BoxFootprint {
  double length = 0.0;
  double width = 0.0;
  double center_forward_m = 0.0;

  OrientedBox at(const Pose2D& reference) const {
    return {toWorld(reference, Vec2(center_forward_m, 0.0)), reference.yaw, length, width};
  }
  /// Distance from the reference point to the front edge.
  double frontOffset() const { return center_forward_m + 0.5 * length; }
  /// Distance from the reference point back to the rear edge (positive behind it).
  double rearOffset() const { return 0.5 * length - center_forward_m; }
};

}  // namespace p2p::geometry
