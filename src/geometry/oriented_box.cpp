#include "prompts_to_pavement/geometry/oriented_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::geometry {

std::array<Vec2, 4> OrientedBox::corners() const {
  const Vec2 along = headingVector(yaw) * (0.5 * length);
  const Vec2 across = Vec2(-std::sin(yaw), std::cos(yaw)) * (0.5 * width);
  return {center + along + across, center - along + across, center - along - across,
          center + along - across};
}

bool OrientedBox::contains(const Vec2& point) const {
  const Vec2 local = toLocal(Pose2D{center.x(), center.y(), yaw}, point);
  constexpr double kTolerance = 1e-9;
  return std::abs(local.x()) <= 0.5 * length + kTolerance &&
         std::abs(local.y()) <= 0.5 * width + kTolerance;
}

double OrientedBox::boundingRadius() const {
  return 0.5 * std::hypot(length, width);
}

namespace {

// Projections of the box's corners onto `axis`, as an interval.
std::pair<double, double> projectOnAxis(const std::array<Vec2, 4>& corners, const Vec2& axis) {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const Vec2& corner : corners) {
    const double p = corner.dot(axis);
    low = std::min(low, p);
    high = std::max(high, p);
  }
  return {low, high};
}

}  // namespace

bool overlaps(const OrientedBox& a, const OrientedBox& b) {
  if ((a.center - b.center).norm() > a.boundingRadius() + b.boundingRadius()) return false;
  const std::array<Vec2, 4> corners_a = a.corners();
  const std::array<Vec2, 4> corners_b = b.corners();
  const std::array<Vec2, 4> axes = {headingVector(a.yaw), headingVector(a.yaw + 0.5 * kPi),
                                    headingVector(b.yaw), headingVector(b.yaw + 0.5 * kPi)};
  for (const Vec2& axis : axes) {
    const auto [low_a, high_a] = projectOnAxis(corners_a, axis);
    const auto [low_b, high_b] = projectOnAxis(corners_b, axis);
    if (high_a < low_b || high_b < low_a) return false;
  }
  return true;
}

std::optional<double> intersectRay(const OrientedBox& box, const Vec2& origin,
                                   const Vec2& direction, double max_t) {
  // Slab method in the box frame.
  const Pose2D frame{box.center.x(), box.center.y(), box.yaw};
  const Vec2 o = toLocal(frame, origin);
  const double c = std::cos(box.yaw);
  const double s = std::sin(box.yaw);
  const Vec2 d(c * direction.x() + s * direction.y(), -s * direction.x() + c * direction.y());
  const double half[2] = {0.5 * box.length, 0.5 * box.width};
  double t_enter = 0.0;
  double t_exit = max_t;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-12) {
      if (std::abs(o[axis]) > half[axis]) return std::nullopt;
      continue;
    }
    double t0 = (-half[axis] - o[axis]) / d[axis];
    double t1 = (half[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
    if (t_enter > t_exit) return std::nullopt;
  }
  return t_enter;
}

std::optional<double> intersectRaySegment(const Vec2& origin, const Vec2& direction, const Vec2& a,
                                          const Vec2& b, double max_t) {
  const Vec2 edge = b - a;
  const double denominator = cross(direction, edge);
  if (std::abs(denominator) < 1e-12) return std::nullopt;  // parallel
  const Vec2 to_a = a - origin;
  const double t = cross(to_a, edge) / denominator;
  const double u = cross(to_a, direction) / denominator;
  if (t < 0.0 || t > max_t || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

}  // namespace p2p::geometry
