#include "prompts_to_pavement/ros/scan_costmap.hpp"

#include "prompts_to_pavement/planning/road_costmap.hpp"
#include "prompts_to_pavement/ros/convert.hpp"
#include "prompts_to_pavement/ros/node_support.hpp"

namespace p2p::ros {

ScanCostmap::ScanCostmap(::ros::NodeHandle nh, const world::Road& road,
                         const world::VehicleParams& vehicle, double resolution_m,
                         world::LaneDirection own_direction,
                         const planning::CostmapSettings& settings,
                         const tf2_ros::Buffer& tf_buffer, ScanObserver on_scan)
    : tf_buffer_(tf_buffer),
      on_scan_(std::move(on_scan)),
      costmap_(planning::makeRoadCostmap(road, resolution_m, planning::footprintOf(vehicle),
                                         settings, own_direction)) {
  scan_sub_ = nh.subscribe("scan", 5, &ScanCostmap::onScan, this);
  policy_sub_ = nh.subscribe("lane_policy", 1, &ScanCostmap::onLanePolicy, this);
  clear_sub_ = nh.subscribe("costmap/clear", 1, &ScanCostmap::onClear, this);
}

void ScanCostmap::onScan(const sensor_msgs::LaserScan::ConstPtr& scan) {
  // The car's tf at the scan's stamp may arrive after the scan; the latest pose is at most
  // one simulation step older.
  auto sensor = tf_buffer_.canTransform(kMapFrame, scan->header.frame_id, scan->header.stamp)
                    ? lookupPose(tf_buffer_, scan->header.frame_id, scan->header.stamp)
                    : lookupPose(tf_buffer_, scan->header.frame_id, ::ros::Time(0));
  if (!sensor) return;
  const auto ends = scanBeamEndpoints(*scan, *sensor);
  std::lock_guard<std::mutex> lock(mutex_);
  const double stamp_s = scan->header.stamp.toSec();
  costmap_.updateObstacles({sensor->x, sensor->y}, ends, scan->range_max, stamp_s);
  if (on_scan_) on_scan_(*sensor, scanHitPoints(*scan, *sensor), stamp_s, scan->range_max);
}

void ScanCostmap::onLanePolicy(const std_msgs::String& policy) {
  const auto parsed = planning::parseLanePolicy(policy.data);
  if (!parsed) {
    ROS_ERROR(
        "/lane_policy '%s' is not keep_lane, allow_oncoming or allow_shoulder; "
        "keeping the current policy",
        policy.data.c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  costmap_.setLanePolicy(*parsed);
}

void ScanCostmap::onClear(const std_msgs::Empty&) {
  std::lock_guard<std::mutex> lock(mutex_);
  costmap_.clearObstacles();
}

}  // namespace p2p::ros
