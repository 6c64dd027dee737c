#include "prompts_to_pavement/ros/scan_costmap.hpp"

#include "prompts_to_pavement/planning/road_costmap.hpp"
#include "prompts_to_pavement/ros/convert.hpp"
#include "prompts_to_pavement/ros/node_support.hpp"

namespace p2p::ros_nodes {

ScanCostmap::ScanCostmap(ros::NodeHandle nh, const world::Road& road,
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
                    : lookupPose(tf_buffer_, scan->header.frame_id, ros::Time(0));
  if (!sensor) return;
  const auto ends = scanBeamEndpoints(*scan, *sensor);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_scans_ || scan->header.stamp > newest_scan_stamp_) {
    newest_scan_stamp_ = scan->header.stamp;
  }
  has_scans_ = true;
  scan_period_s_ = scan->scan_time;
  const double stamp_s = scan->header.stamp.toSec();
  // A clear forgets what the scans up to its stamp showed, also one that comes after it.
  if (!has_clear_ || scan->header.stamp > newest_clear_stamp_) {
    costmap_.updateObstacles({sensor->x, sensor->y}, ends, scan->range_max, stamp_s);
  }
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

void ScanCostmap::onClear(const std_msgs::Header& clear) {
  // A clear sent by hand (`rostopic pub`) may have no stamp: it is for now.
  clearUpTo(clear.stamp.isZero() ? ros::Time::now() : clear.stamp);
}

void ScanCostmap::clearUpTo(const ros::Time& stamp) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (has_clear_ && stamp <= newest_clear_stamp_) return;
  costmap_.clearObstacles();
  newest_clear_stamp_ = stamp;
  has_clear_ = true;
}

bool ScanCostmap::hasScansUpTo(const ros::Time& state_stamp) const {
  // Stamps pass through floating-point seconds on their way; a scan due within this of
  // another instant is due at it.
  constexpr double kStampTolerance_s = 1e-4;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_scans_) return false;
  // The next scan is due a scan_time after the newest; a source that leaves scan_time 0 is
  // waited for until it has a scan at state_stamp.
  const double since_newest_s = (state_stamp - newest_scan_stamp_).toSec();
  return scan_period_s_ > 0.0 ? since_newest_s < scan_period_s_ - kStampTolerance_s
                              : since_newest_s <= kStampTolerance_s;
}

}  // namespace p2p::ros_nodes
