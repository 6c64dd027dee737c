#include "prompts_to_pavement/ros/collision_monitor.hpp"

#include <cmath>
#include <stdexcept>

#include "prompts_to_pavement/CollisionMonitorIntervention.h"
#include "prompts_to_pavement/ros/convert.hpp"
#include "prompts_to_pavement/ros/node_support.hpp"

namespace p2p::ros_nodes {

namespace {

constexpr double kSteeringKnownSpeed_m_s = 0.2;

control::CollisionMonitor makeMonitor(const ros::NodeHandle& private_nh) {
  auto settings = control::loadCollisionMonitorSettings(requiredParam(private_nh, "config"));
  if (!settings) throw std::runtime_error(settings.error());
  return control::CollisionMonitor(settings.value(), loadVehicleParam(private_nh));
}

}  // namespace

CollisionMonitorNode::CollisionMonitorNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      tf_listener_(tf_buffer_),
      monitor_(makeMonitor(private_nh)),
      wheelbase_m_(loadVehicleParam(private_nh).wheelbase_m) {
  private_nh.param("source_timeout", source_timeout_s_, source_timeout_s_);
  command_pub_ = nh_.advertise<geometry_msgs::TwistStamped>("cmd_vel", 1);
  intervention_pub_ = nh_.advertise<prompts_to_pavement::CollisionMonitorIntervention>(
      "collision_monitor/intervention", 5, /*latch=*/true);
  command_sub_ = nh_.subscribe("cmd_vel_raw", 5, &CollisionMonitorNode::onCommand, this);
  odom_sub_ = nh_.subscribe("odom", 5, &CollisionMonitorNode::onOdom, this);
  scan_sub_ = nh_.subscribe("scan", 5, &CollisionMonitorNode::onScan, this);
  moving_sub_ =
      nh_.subscribe("moving_obstacles", 1, &CollisionMonitorNode::onMovingObstacles, this);
  ROS_INFO("collision_monitor: /cmd_vel_raw -> /cmd_vel, slowdown ratio %.2f, approach over %.1f s",
           monitor_.settings().slowdown_ratio, monitor_.settings().horizon_s);
}

void CollisionMonitorNode::onOdom(const nav_msgs::Odometry& odom) {
  odom_ = odom;
}

void CollisionMonitorNode::onMovingObstacles(
    const prompts_to_pavement::MovingObstacles::ConstPtr& msg) {
  moving_obstacles_ = msg;
}

void CollisionMonitorNode::onScan(const sensor_msgs::LaserScan::ConstPtr& scan) {
  // As ScanCostmap: the sensor's tf at the scan's stamp, else the latest one.
  auto sensor = tf_buffer_.canTransform(kMapFrame, scan->header.frame_id, scan->header.stamp)
                    ? lookupPose(tf_buffer_, scan->header.frame_id, scan->header.stamp)
                    : lookupPose(tf_buffer_, scan->header.frame_id, ros::Time(0));
  if (!sensor) return;
  scan_points_ = scanHitPoints(*scan, *sensor);
  scan_stamp_ = scan->header.stamp;
}

void CollisionMonitorNode::onCommand(const geometry_msgs::TwistStamped& command) {
  const sim::VelocityCommand requested = fromTwist(command.twist);
  const ros::Time now = ros::Time::now();
  const bool has_sources =
      odom_ && scan_stamp_ && (now - *scan_stamp_).toSec() <= source_timeout_s_;
  if (!has_sources) {
    if (requested.v_m_s != 0.0) {
      ROS_WARN_THROTTLE(5.0, "collision_monitor: no odometry or no scan within %.1f s; stopping",
                        source_timeout_s_);
    }
    command_pub_.publish(toTwistStamped({}, command.header.stamp));
    return;
  }
  control::MonitorInput input;
  input.pose = fromPoseMsg(odom_->pose.pose);
  input.speed_m_s = odom_->twist.twist.linear.x;
  // Odometry tells the wheels' angle only through the yaw rate of a moving car.
  if (std::abs(input.speed_m_s) > kSteeringKnownSpeed_m_s) {
    input.steering_rad = std::atan(odom_->twist.twist.angular.z * wheelbase_m_ / input.speed_m_s);
  }
  input.command = {requested.v_m_s, requested.omega_rad_s};
  input.time_s = now.toSec();
  input.scan_points = scan_points_;
  if (moving_obstacles_) {
    input.moving_obstacles = fromMovingObstaclesMsg(*moving_obstacles_, now, source_timeout_s_);
  }
  const std::size_t before = monitor_.interventions().size();
  const control::Command limited = monitor_.limit(input);
  command_pub_.publish(toTwistStamped({limited.v_m_s, limited.omega_rad_s}, command.header.stamp));
  if (monitor_.interventions().size() > before)
    publishIntervention(monitor_.interventions().back());
}

void CollisionMonitorNode::publishIntervention(const control::Intervention& intervention) {
  prompts_to_pavement::CollisionMonitorIntervention msg;
  msg.header.stamp = ros::Time(intervention.time_s);
  msg.header.frame_id = kMapFrame;
  msg.kind = control::toString(intervention.kind);
  msg.reason = intervention.reason;
  msg.pose = toPose2DMsg(intervention.pose);
  msg.requested = toTwist({intervention.requested.v_m_s, intervention.requested.omega_rad_s});
  msg.limited = toTwist({intervention.limited.v_m_s, intervention.limited.omega_rad_s});
  for (const control::Intervention& each : monitor_.interventions()) {
    switch (each.kind) {
      case control::InterventionKind::stop:
        ++msg.stops;
        break;
      case control::InterventionKind::slowdown:
        ++msg.slowdowns;
        break;
      case control::InterventionKind::approach:
        ++msg.approaches;
        break;
    }
  }
  intervention_pub_.publish(msg);
  ROS_WARN("collision_monitor: %s at (%.1f, %.1f): %s", msg.kind.c_str(), intervention.pose.x,
           intervention.pose.y, intervention.reason.c_str());
}

}  // namespace p2p::ros_nodes
