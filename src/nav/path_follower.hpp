#pragma once

#include <string>

#include "prompts_to_pavement/nav/services.hpp"
#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/sim/bicycle_model.hpp"

namespace p2p::nav {

/// One control step of a path-following controller.
struct FollowStep {
  sim::VelocityCommand command;
  MotionStatus status = MotionStatus::running;
  std::string message;
};

/// The controller behind InProcessServices::follow: given a path, turns the car's state
/// and the costmap into commands until it reports an end.
class PathFollower {
 public:
  virtual ~PathFollower() = default;
  /// Starts on a new path; `time_s` is the sim time now.
  virtual void setPath(const Path& path, double time_s) = 0;
  /// Computes the next command; `max_speed_m_s` is the speed cap now in force.
  virtual FollowStep computeCommand(const sim::VehicleState& state,
                                    const planning::Costmap& costmap, double max_speed_m_s,
                                    double time_s) = 0;
};

}  // namespace p2p::nav
