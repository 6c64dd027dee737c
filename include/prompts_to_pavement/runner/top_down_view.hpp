#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "prompts_to_pavement/nav/episode.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::runner {

/// What a top-down picture of a run shows beyond the scenario itself.
struct TopDownMarks {
  std::vector<nav::TrajectorySample> trajectory;
  /// Sim time of the hot swap; the trajectory is drawn blue before it and green after.
  std::optional<double> swap_time_s;
  /// Where the baseline tree failed.
  std::optional<geometry::Pose2D> failure_pose;
  /// Obstacles are drawn where they were at this time.
  double obstacle_time_s = 0.0;
};

/// A BGR image of the road (shoulders, lanes, markings), the obstacles in the simulator's
/// type colours, start, goal, the car's trajectory, the failure point and the swap point.
/// North-up: world +x to the right, +y up.
cv::Mat renderTopDown(const world::Scenario& scenario, const TopDownMarks& marks);

}  // namespace p2p::runner
