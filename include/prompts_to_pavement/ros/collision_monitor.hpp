#pragma once

#include <optional>
#include <vector>

#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "prompts_to_pavement/MovingObstacles.h"
#include "prompts_to_pavement/control/collision_monitor.hpp"

namespace p2p::ros_nodes {

/// control::CollisionMonitor as a ROS node between every command producer and the car: the
/// controller server and the navigator publish on /cmd_vel_raw, this node passes what the
/// monitor lets through on to /cmd_vel, which the sim drives, with the producer's stamp
/// (geometry_msgs/TwistStamped both: the sim in lockstep waits for it). In: /cmd_vel_raw, /odom
/// (pose and speed), /scan (returns placed in the map with tf at the scan's stamp),
/// /moving_obstacles (the navigator's moving tracks, predicted to each command's time; none
/// once older than `~source_timeout`). Out: /cmd_vel,
/// and at the onset of each intervention a latched /collision_monitor/intervention
/// (prompts_to_pavement/CollisionMonitorIntervention) with the counts so far. Without odometry
/// or a scan newer than `~source_timeout` (sim seconds, default 1) every moving command is
/// stopped. Settings from `~config` (config/collision_monitor.yaml), the car from `~vehicle`.
class CollisionMonitorNode {
 public:
  CollisionMonitorNode(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  void onCommand(const geometry_msgs::TwistStamped& command);
  void onOdom(const nav_msgs::Odometry& odom);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& scan);
  void onMovingObstacles(const prompts_to_pavement::MovingObstacles::ConstPtr& msg);
  void publishIntervention(const control::Intervention& intervention);

  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  control::CollisionMonitor monitor_;
  double wheelbase_m_ = 0.0;
  double source_timeout_s_ = 1.0;

  std::optional<nav_msgs::Odometry> odom_;
  std::vector<geometry::Vec2> scan_points_;
  std::optional<ros::Time> scan_stamp_;
  prompts_to_pavement::MovingObstacles::ConstPtr moving_obstacles_;

  ros::Subscriber command_sub_, odom_sub_, scan_sub_, moving_sub_;
  ros::Publisher command_pub_, intervention_pub_;
};

}  // namespace p2p::ros_nodes
