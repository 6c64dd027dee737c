#pragma once

#include <cmath>

#include <Eigen/Core>

#include "prompts_to_pavement/geometry/pose2d.hpp"

namespace p2p::geometry {

/// A planar point or direction in metres (world frame unless a name says otherwise).
using Vec2 = Eigen::Vector2d;

inline Vec2 position(const Pose2D& pose) {
  return {pose.x, pose.y};
}

/// The unit vector pointing along `yaw_rad`.
inline Vec2 headingVector(double yaw_rad) {
  return {std::cos(yaw_rad), std::sin(yaw_rad)};
}

/// The z component of the cross product a x b (positive when b is left of a).
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Maps a point given in the frame of `frame` (x forward, y left) to the world frame.
inline Vec2 toWorld(const Pose2D& frame, const Vec2& local) {
  const double c = std::cos(frame.yaw);
  const double s = std::sin(frame.yaw);
  return {frame.x + c * local.x() - s * local.y(), frame.y + s * local.x() + c * local.y()};
}

/// Maps a world point into the frame of `frame` (x forward, y left).
inline Vec2 toLocal(const Pose2D& frame, const Vec2& world) {
  const double c = std::cos(frame.yaw);
  const double s = std::sin(frame.yaw);
  const double dx = world.x() - frame.x;
  const double dy = world.y() - frame.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

/// The pose `forward_m` ahead of and `left_m` to the left of `pose`, same yaw.
inline Pose2D offsetPose(const Pose2D& pose, double forward_m, double left_m = 0.0) {
  const Vec2 p = toWorld(pose, Vec2(forward_m, left_m));
  return {p.x(), p.y(), pose.yaw};
}

}  // namespace p2p::geometry
