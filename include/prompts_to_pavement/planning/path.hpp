#pragma once

#include <vector>

#include "prompts_to_pavement/geometry/pose2d.hpp"

namespace p2p::planning {

/// A planned path: poses (position and heading) from the start to the goal, spaced about
/// PlannerSettings::path_spacing_m apart.
struct Path {
  std::vector<geometry::Pose2D> poses;

  bool empty() const { return poses.empty(); }
  /// Sum of the straight distances between consecutive poses.
  double length() const;
};

}  // namespace p2p::planning
