#pragma once

#include <memory>
#include <mutex>

#include <actionlib/server/simple_action_server.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "prompts_to_pavement/FollowPathAction.h"
#include "prompts_to_pavement/MovingObstacles.h"
#include "prompts_to_pavement/control/controller.hpp"
#include "prompts_to_pavement/ros/lockstep.hpp"
#include "prompts_to_pavement/ros/scan_costmap.hpp"
#include "prompts_to_pavement/sim/bicycle_model.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::ros_nodes {

/// The MPPI path follower as a ROS node. Action `follow_path`: runs the controller at the
/// control rate of the `~navigation` file, in sim time (a lockstep participant: with
/// /lockstep the sim waits for each cycle), publishes /cmd_vel_raw (TwistStamped with the sim
/// time of the state it used; the collision monitor's input, never the car's /cmd_vel
/// directly), the optimal trajectory on
/// /local_plan and sampled trajectories on /mppi/candidates, sends the distance to the path's
/// end and the speed as feedback, and ends with FollowPath.action's result codes (goal
/// reached, blocked, no progress, cancelled, invalid path). /speed_limit (std_msgs/Float64,
/// <= 0 removes it) caps the speed; a goal's max_speed caps it further. Settings from the
/// `~mppi` file, car limits from `~vehicle`, the costmap as ScanCostmap describes.
class ControllerServer {
 public:
  ControllerServer(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  void onGoal(const prompts_to_pavement::FollowPathGoalConstPtr& goal);
  void onOdom(const nav_msgs::Odometry& odom);
  void onSpeedLimit(const std_msgs::Float64& limit);
  void onMovingObstacles(const prompts_to_pavement::MovingObstacles::ConstPtr& msg);
  /// Ends the goal with `code` and stops the car.
  void finish(std::uint8_t code, const std::string& message, bool succeeded);
  /// Ends the goal with `code` (succeeded, preempted for kCancelled, else aborted) only.
  void endGoal(std::uint8_t code, const std::string& message, bool succeeded);
  void publishTrajectories();
  /// Publishes `command` on /cmd_vel_raw and records it for the next lockstep report.
  void publishCommand(const sim::VelocityCommand& command, const ros::Time& stamp);
  /// publishCommand() of a stop stamped now.
  void publishStop();

  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  world::Scenario scenario_;
  ScanCostmap costmap_;
  std::unique_ptr<control::Controller> controller_;
  double control_rate_hz_;  ///< of ~navigation (config/navigation.yaml), as in process
  int candidate_count_ = 20;
  std::unique_ptr<LockstepCycle> cycle_;  ///< used on the action thread only
  /// The next goal replaces one preempted while driving (set and read on the action thread).
  bool replan_pending_ = false;

  std::mutex state_mutex_;  ///< guards the fields below (odom and speed callbacks)
  double speed_m_s_ = 0.0;
  ros::Time odom_stamp_;
  double speed_limit_m_s_ = 0.0;  ///< 0: none
  prompts_to_pavement::MovingObstacles::ConstPtr moving_obstacles_;

  ros::Subscriber odom_sub_, speed_sub_, moving_sub_;
  ros::Publisher cmd_pub_, local_plan_pub_, candidates_pub_;
  actionlib::SimpleActionServer<prompts_to_pavement::FollowPathAction> server_;
};

}  // namespace p2p::ros_nodes
