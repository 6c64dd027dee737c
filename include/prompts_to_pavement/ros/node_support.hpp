#pragma once

/// Helpers every node of the ROS layer shares: required parameters, the config files they
/// name, and the car's pose from tf.

#include <optional>
#include <string>

#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/nav/navigation_settings.hpp"
#include "prompts_to_pavement/nav/road_perception.hpp"
#include "prompts_to_pavement/world/scenario.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::ros_nodes {

/// The string parameter `name` of `nh`; throws std::runtime_error naming it when it is
/// missing or empty.
std::string requiredParam(const ros::NodeHandle& nh, const std::string& name);

/// Loads the files named by `~scenario` and `~vehicle`, throwing std::runtime_error with
/// the loader's message (file:line: field: expected) when one fails.
world::Scenario loadScenarioParam(const ros::NodeHandle& private_nh);
world::VehicleParams loadVehicleParam(const ros::NodeHandle& private_nh);
/// The perception settings of the file in `~perception` (config/perception.yaml).
nav::PerceptionSettings loadPerceptionParam(const ros::NodeHandle& private_nh);
/// The navigation settings both stacks share, of the file at `path` (config/navigation.yaml).
nav::NavigationSettings loadNavigationFile(const std::string& path);
/// loadNavigationFile() of the file in `~navigation`.
nav::NavigationSettings loadNavigationParam(const ros::NodeHandle& private_nh);

/// The pose of `frame` in the map frame at `stamp` (the latest one when stamp is zero), or
/// nullopt with a throttled warning when tf cannot answer within `timeout`.
std::optional<geometry::Pose2D> lookupPose(const tf2_ros::Buffer& buffer, const std::string& frame,
                                           const ros::Time& stamp,
                                           const ros::Duration& timeout = ros::Duration(0.2));

}  // namespace p2p::ros_nodes
