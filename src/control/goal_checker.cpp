#include "prompts_to_pavement/control/goal_checker.hpp"

#include <cmath>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::control {

bool GoalChecker::isGoalReached(const geometry::Pose2D& pose, double speed_m_s,
                                const geometry::Pose2D& goal) const {
  return std::hypot(pose.x - goal.x, pose.y - goal.y) <= xy_tolerance_m_ &&
         std::abs(geometry::angleDifference(pose.yaw, goal.yaw)) <= yaw_tolerance_rad_ &&
         std::abs(speed_m_s) <= stopped_speed_m_s_;
}

}  // namespace p2p::control
