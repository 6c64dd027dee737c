#pragma once

#include <memory>
#include <optional>

#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "prompts_to_pavement/ComputePathToPoseAction.h"
#include "prompts_to_pavement/planning/planner.hpp"
#include "prompts_to_pavement/ros/scan_costmap.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::ros_nodes {

/// The global planner as a ROS node. Its costmap's static layer comes from the road of the
/// `~scenario` file only (the HD map); obstacles come only from /scan. Action
/// `compute_path_to_pose` (the navigator draws the path it gets on /plan): the scans of a
/// goal's state are waited for, up to `~state_wait_s` of wall time, and its clear is taken
/// in; publishes the
/// costmap (`~costmap`, 1 Hz); see
/// ScanCostmap for /lane_policy and /costmap/clear.
class PlannerServer {
 public:
  PlannerServer(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  void onGoal(const prompts_to_pavement::ComputePathToPoseGoalConstPtr& goal);
  void publishCostmap(const ros::TimerEvent&);

  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  world::Scenario scenario_;  ///< the road outlives the planner, which points into it
  ScanCostmap costmap_;
  std::unique_ptr<planning::Planner> planner_;
  /// Wall-time safety net for a goal's state; a scan lost on its way costs this once.
  double state_wait_s_ = 5.0;

  ros::Publisher costmap_pub_;
  ros::Timer costmap_timer_;
  actionlib::SimpleActionServer<prompts_to_pavement::ComputePathToPoseAction> server_;
};

}  // namespace p2p::ros_nodes
