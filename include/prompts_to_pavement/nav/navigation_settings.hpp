#pragma once

#include <string>

#include "prompts_to_pavement/planning/planner.hpp"
#include "prompts_to_pavement/world/result.hpp"

namespace p2p::nav {

/// What both stacks share of how the car navigates (config/navigation.yaml): the headless
/// runner and the verifier's rollouts in process, and the ROS nodes (bt_navigator,
/// controller_server, planner_server, trigger), read the same file. Every key of the file
/// is required, so the file is the one place their values are written.
struct NavigationSettings {
  double tick_rate_hz = 0.0;      ///< tick_rate: behavior-tree ticks per sim second
  double goal_tolerance_m = 0.0;  ///< goal_tolerance: a root SUCCESS this close reached it
  double control_rate_hz = 0.0;   ///< control_rate: controller cycles per sim second
  /// time_budget_ms and turning_radius of `planner:`; the rest as PlannerSettings has it.
  planning::PlannerSettings planner;
};

/// The settings of a navigation file; errors name the file, line and field.
world::Result<NavigationSettings> loadNavigationSettings(const std::string& path);

}  // namespace p2p::nav
