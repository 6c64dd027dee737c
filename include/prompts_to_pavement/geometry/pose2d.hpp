#pragma once

namespace p2p::geometry {

/// A planar pose in metres and radians (yaw counter-clockwise from +x). The behavior-tree
/// string form is "x;y;yaw", as Nav2's BehaviorTree.CPP plugins write it.
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

}  // namespace p2p::geometry
