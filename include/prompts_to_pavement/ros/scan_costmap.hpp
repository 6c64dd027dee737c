#pragma once

#include <functional>
#include <mutex>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Header.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/geometry/vec2.hpp"
#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/world/road.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::ros_nodes {

/// The costmap a node keeps from the road of the HD map and the LiDAR: the static layer from
/// `road`, obstacles marked and cleared by every /scan (sensor pose from tf) and forgotten
/// `settings.obstacle_decay_s` after the last beam hit them (scan stamps), the lane policy
/// from latched /lane_policy, emptied on /costmap/clear (std_msgs/Header: the sim time the clear
/// was asked at; it forgets what the scans up to that stamp showed, also a scan that arrives
/// after it, so the order of the two messages does not matter). The planner server, the
/// controller server and the navigator's services each hold one. Thread-safe: use
/// `withCostmap`.
class ScanCostmap {
 public:
  /// Called on each scan (under the lock) with the sensor pose, the returns' points, the
  /// scan's stamp in seconds and its range_max.
  using ScanObserver =
      std::function<void(const geometry::Pose2D& sensor, const std::vector<geometry::Vec2>& hits,
                         double stamp_s, double range_max_m)>;

  /// Lanes driven in `own_direction` are the car's own lanes (the ego's lane in a scenario).
  ScanCostmap(ros::NodeHandle nh, const world::Road& road, const world::VehicleParams& vehicle,
              double resolution_m, world::LaneDirection own_direction,
              const planning::CostmapSettings& settings, const tf2_ros::Buffer& tf_buffer,
              ScanObserver on_scan = nullptr);

  /// Whether this costmap has taken in every scan stamped at or before `state_stamp`: at
  /// least one, and the next is due after it by the newest one's scan_time.
  bool hasScansUpTo(const ros::Time& state_stamp) const;

  /// Forgets the obstacles of the scans stamped up to `stamp`, as /costmap/clear does; a
  /// clear already taken in (an equal or later stamp) changes nothing.
  void clearUpTo(const ros::Time& stamp);

  /// Runs `use` with the costmap under the lock and returns what it returns.
  template <typename Function>
  auto withCostmap(Function&& use) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return use(costmap_);
  }
  template <typename Function>
  auto withCostmap(Function&& use) {
    std::lock_guard<std::mutex> lock(mutex_);
    return use(costmap_);
  }

 private:
  void onScan(const sensor_msgs::LaserScan::ConstPtr& scan);
  void onLanePolicy(const std_msgs::String& policy);
  void onClear(const std_msgs::Header& clear);

  const tf2_ros::Buffer& tf_buffer_;
  ScanObserver on_scan_;
  mutable std::mutex mutex_;
  planning::Costmap costmap_;
  bool has_scans_ = false;  ///< a scan at sim time 0 has a zero stamp
  bool has_clear_ = false;
  ros::Time newest_scan_stamp_, newest_clear_stamp_;
  double scan_period_s_ = 0.0;  ///< the newest scan's scan_time
  ros::Subscriber scan_sub_, policy_sub_, clear_sub_;
};

}  // namespace p2p::ros_nodes
