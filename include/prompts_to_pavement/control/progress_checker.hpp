#pragma once

#include "prompts_to_pavement/geometry/pose2d.hpp"

namespace p2p::control {

/// Nav2's simple progress checker: progress means getting `radius_m` away from where the car
/// was when it last made progress; no progress for `time_allowance_s` is a failure.
class ProgressChecker {
 public:
  ProgressChecker(double radius_m, double time_allowance_s)
      : radius_m_(radius_m), time_allowance_s_(time_allowance_s) {}

  void reset(const geometry::Pose2D& pose, double now_s);
  /// False once the car has stayed within the radius for longer than the allowance.
  bool check(const geometry::Pose2D& pose, double now_s);

 private:
  double radius_m_;
  double time_allowance_s_;
  geometry::Pose2D anchor_;
  double anchor_time_s_ = 0.0;
};

}  // namespace p2p::control
