#pragma once

#include "prompts_to_pavement/geometry/pose2d.hpp"

namespace p2p::control {

/// The goal is reached when the car is within the position and heading tolerances and
/// (nearly) stopped.
class GoalChecker {
 public:
  GoalChecker(double xy_tolerance_m, double yaw_tolerance_rad, double stopped_speed_m_s)
      : xy_tolerance_m_(xy_tolerance_m),
        yaw_tolerance_rad_(yaw_tolerance_rad),
        stopped_speed_m_s_(stopped_speed_m_s) {}

  bool isGoalReached(const geometry::Pose2D& pose, double speed_m_s,
                     const geometry::Pose2D& goal) const;

 private:
  double xy_tolerance_m_;
  double yaw_tolerance_rad_;
  double stopped_speed_m_s_;
};

}  // namespace p2p::control
