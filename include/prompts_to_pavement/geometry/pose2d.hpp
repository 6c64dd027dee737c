#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace p2p::geometry {

/// A planar pose in metres and radians (yaw counter-clockwise from +x). The behavior-tree
/// string form is "x;y;yaw", as Nav2's BehaviorTree.CPP plugins write it.
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// The distance between the positions of two poses, metres.
inline double planarDistance(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

/// "(x, y, yaw θ)" to the centimetre and the hundredth of a radian, for messages.
inline std::string describe(const Pose2D& pose) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.2f, %.2f, yaw %.2f)", pose.x, pose.y, pose.yaw);
  return text;
}

}  // namespace p2p::geometry
