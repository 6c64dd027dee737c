#include "prompts_to_pavement/control/progress_checker.hpp"

#include <cmath>

namespace p2p::control {

void ProgressChecker::reset(const geometry::Pose2D& pose, double now_s) {
  anchor_ = pose;
  anchor_time_s_ = now_s;
}

bool ProgressChecker::check(const geometry::Pose2D& pose, double now_s) {
  if (std::hypot(pose.x - anchor_.x, pose.y - anchor_.y) > radius_m_) {
    reset(pose, now_s);
    return true;
  }
  return now_s - anchor_time_s_ <= time_allowance_s_;
}

}  // namespace p2p::control
