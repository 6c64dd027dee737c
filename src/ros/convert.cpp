#include "prompts_to_pavement/ros/convert.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include <tf2/LinearMath/Transform.h>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/sim/renderer.hpp"
#include "prompts_to_pavement/world/goal_rules.hpp"

namespace p2p::ros_nodes {

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::Quaternion quaternionFromYaw(double yaw_rad) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw_rad);
  q.w = std::cos(0.5 * yaw_rad);
  return q;
}

geometry_msgs::Pose toPoseMsg(const Pose2D& pose) {
  geometry_msgs::Pose msg;
  msg.position.x = pose.x;
  msg.position.y = pose.y;
  msg.orientation = quaternionFromYaw(pose.yaw);
  return msg;
}

Pose2D fromPoseMsg(const geometry_msgs::Pose& pose) {
  return {pose.position.x, pose.position.y, yawOf(pose.orientation)};
}

geometry_msgs::PoseStamped transformPose(const geometry_msgs::TransformStamped& target_from_source,
                                         const geometry_msgs::PoseStamped& pose) {
  const geometry_msgs::Vector3& t = target_from_source.transform.translation;
  const geometry_msgs::Quaternion& r = target_from_source.transform.rotation;
  const tf2::Transform transform(tf2::Quaternion(r.x, r.y, r.z, r.w), tf2::Vector3(t.x, t.y, t.z));
  const geometry_msgs::Point& p = pose.pose.position;
  const geometry_msgs::Quaternion& q = pose.pose.orientation;
  const tf2::Vector3 position = transform * tf2::Vector3(p.x, p.y, p.z);
  const tf2::Quaternion orientation = transform.getRotation() * tf2::Quaternion(q.x, q.y, q.z, q.w);
  geometry_msgs::PoseStamped result = pose;
  result.header.frame_id = target_from_source.header.frame_id;
  result.pose.position.x = position.x();
  result.pose.position.y = position.y();
  result.pose.position.z = position.z();
  result.pose.orientation.x = orientation.x();
  result.pose.orientation.y = orientation.y();
  result.pose.orientation.z = orientation.z();
  result.pose.orientation.w = orientation.w();
  return result;
}

p2p::Result<Pose2D, std::string> goalFromMsg(const geometry_msgs::PoseStamped& goal,
                                             const world::Road& road,
                                             world::LaneDirection our_direction) {
  const std::string& frame = goal.header.frame_id;
  if (!frame.empty() && frame != kMapFrame) {
    return "goal frame '" + frame + "' is not '" + kMapFrame +
           "'; transform the goal into the map frame first";
  }
  const geometry_msgs::Point& p = goal.pose.position;
  const geometry_msgs::Quaternion& q = goal.pose.orientation;
  for (const double value : {p.x, p.y, p.z, q.x, q.y, q.z, q.w}) {
    if (!std::isfinite(value)) return std::string("goal has a coordinate that is not finite");
  }
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (norm < 1e-6) {
    return std::string(
        "goal orientation is a zero quaternion, which is no rotation; e.g. orientation: {w: 1} "
        "for heading along +x");
  }
  geometry_msgs::Quaternion unit = q;
  unit.x /= norm;
  unit.y /= norm;
  unit.z /= norm;
  unit.w /= norm;
  const Pose2D pose{p.x, p.y, yawOf(unit)};
  if (const auto refusal = world::goalRefusal(pose, road, our_direction)) return *refusal;
  return pose;
}

geometry_msgs::PoseStamped toPoseStamped(const Pose2D& pose, const ros::Time& stamp,
                                         const std::string& frame) {
  geometry_msgs::PoseStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.pose = toPoseMsg(pose);
  return msg;
}

geometry_msgs::Pose2D toPose2DMsg(const Pose2D& pose) {
  geometry_msgs::Pose2D msg;
  msg.x = pose.x;
  msg.y = pose.y;
  msg.theta = pose.yaw;
  return msg;
}

Pose2D fromPose2DMsg(const geometry_msgs::Pose2D& pose) {
  return {pose.x, pose.y, pose.theta};
}

geometry_msgs::TransformStamped toTransform(const Pose2D& pose, const ros::Time& stamp,
                                            const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  msg.transform.translation.x = pose.x;
  msg.transform.translation.y = pose.y;
  msg.transform.rotation = quaternionFromYaw(pose.yaw);
  return msg;
}

Pose2D fromTransform(const geometry_msgs::Transform& transform) {
  return {transform.translation.x, transform.translation.y, yawOf(transform.rotation)};
}

nav_msgs::Path toPathMsg(const planning::Path& path, const ros::Time& stamp,
                         const std::string& frame) {
  nav_msgs::Path msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.poses.reserve(path.poses.size());
  for (const auto& pose : path.poses) msg.poses.push_back(toPoseStamped(pose, stamp, frame));
  return msg;
}

planning::Path fromPathMsg(const nav_msgs::Path& path) {
  planning::Path result;
  result.poses.reserve(path.poses.size());
  for (const auto& pose : path.poses) result.poses.push_back(fromPoseMsg(pose.pose));
  return result;
}

geometry_msgs::Twist toTwist(const sim::VelocityCommand& command) {
  geometry_msgs::Twist msg;
  msg.linear.x = command.v_m_s;
  msg.angular.z = command.omega_rad_s;
  return msg;
}

sim::VelocityCommand fromTwist(const geometry_msgs::Twist& twist) {
  return {twist.linear.x, twist.angular.z};
}

geometry_msgs::TwistStamped toTwistStamped(const sim::VelocityCommand& command,
                                           const ros::Time& stamp) {
  geometry_msgs::TwistStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = kBaseFrame;
  msg.twist = toTwist(command);
  return msg;
}

sensor_msgs::LaserScan toLaserScanMsg(const sim::LidarScan& scan, const ros::Time& stamp,
                                      const std::string& frame) {
  sensor_msgs::LaserScan msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.angle_min = static_cast<float>(scan.angle_min_rad);
  msg.angle_increment = static_cast<float>(scan.angle_increment_rad);
  msg.angle_max =
      static_cast<float>(scan.angle_min_rad +
                         scan.angle_increment_rad *
                             static_cast<double>(scan.ranges.empty() ? 0 : scan.ranges.size() - 1));
  msg.scan_time = static_cast<float>(scan.period_s);
  msg.range_min = 0.0F;
  msg.range_max = static_cast<float>(scan.range_max_m);
  msg.ranges = scan.ranges;
  return msg;
}

namespace {

/// Beam endpoints in the world; beams without a valid return are dropped, or placed at
/// range_max when `misses_at_max_range`.
std::vector<geometry::Vec2> beamPoints(const sensor_msgs::LaserScan& scan,
                                       const Pose2D& sensor_pose, bool misses_at_max_range) {
  std::vector<geometry::Vec2> points;
  points.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    double range = scan.ranges[i];
    if (!std::isfinite(range) || range < scan.range_min || range >= scan.range_max) {
      if (!misses_at_max_range) continue;
      range = scan.range_max;
    }
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    points.push_back(geometry::toWorld(
        sensor_pose, geometry::Vec2(range * std::cos(angle), range * std::sin(angle))));
  }
  return points;
}

}  // namespace

std::vector<geometry::Vec2> scanHitPoints(const sensor_msgs::LaserScan& scan,
                                          const Pose2D& sensor_pose) {
  return beamPoints(scan, sensor_pose, false);
}

std::vector<geometry::Vec2> scanBeamEndpoints(const sensor_msgs::LaserScan& scan,
                                              const Pose2D& sensor_pose) {
  return beamPoints(scan, sensor_pose, true);
}

std::int8_t toOccupancyValue(std::uint8_t cost) {
  if (cost == world::cost::kUnknown) return -1;
  if (cost == world::cost::kLethal) return 100;
  if (cost == world::cost::kInscribed) return 99;
  if (cost == world::cost::kFree) return 0;
  return static_cast<std::int8_t>(1 + (static_cast<int>(cost) - 1) * 97 / 251);
}

namespace {

nav_msgs::OccupancyGrid gridHeader(double origin_x, double origin_y, double resolution, int width,
                                   int height, const ros::Time& stamp, const std::string& frame) {
  nav_msgs::OccupancyGrid msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(resolution);
  msg.info.width = static_cast<std::uint32_t>(width);
  msg.info.height = static_cast<std::uint32_t>(height);
  msg.info.origin = toPoseMsg({origin_x, origin_y, 0.0});
  msg.data.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  return msg;
}

}  // namespace

nav_msgs::OccupancyGrid toOccupancyGridMsg(const world::OccupancyGrid& grid, const ros::Time& stamp,
                                           const std::string& frame) {
  auto msg = gridHeader(grid.origin().x(), grid.origin().y(), grid.resolution(), grid.width(),
                        grid.height(), stamp, frame);
  const auto& cells = grid.data();
  for (std::size_t i = 0; i < cells.size(); ++i) msg.data[i] = toOccupancyValue(cells[i]);
  return msg;
}

nav_msgs::OccupancyGrid toOccupancyGridMsg(const planning::Costmap& costmap, const ros::Time& stamp,
                                           const std::string& frame) {
  const auto& g = costmap.geometry();
  auto msg = gridHeader(g.origin_x, g.origin_y, g.resolution, g.width, g.height, stamp, frame);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      msg.data[static_cast<std::size_t>(g.index(ix, iy))] =
          toOccupancyValue(costmap.cost(g.centerX(ix), g.centerY(iy)));
    }
  }
  return msg;
}

namespace {

std_msgs::ColorRGBA colorOf(world::ObstacleType type) {
  const sim::Rgb rgb = sim::SceneColors::body(type);
  std_msgs::ColorRGBA color;
  color.r = static_cast<float>(rgb.r) / 255.0F;
  color.g = static_cast<float>(rgb.g) / 255.0F;
  color.b = static_cast<float>(rgb.b) / 255.0F;
  color.a = 0.9F;
  return color;
}

}  // namespace

visualization_msgs::MarkerArray toObstacleMarkers(const std::vector<world::Obstacle>& obstacles,
                                                  double t_s, const ros::Time& stamp,
                                                  const std::string& frame) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto& obstacle = obstacles[i];
    const geometry::OrientedBox box = obstacle.footprintAt(t_s);
    visualization_msgs::Marker marker;
    marker.header.stamp = stamp;
    marker.header.frame_id = frame;
    marker.ns = "obstacles";
    marker.id = static_cast<int>(i);
    marker.type = visualization_msgs::Marker::CUBE;
    marker.action = visualization_msgs::Marker::ADD;
    marker.pose = toPoseMsg({box.center.x(), box.center.y(), box.yaw});
    marker.pose.position.z = 0.5 * obstacle.height;
    marker.scale.x = box.length;
    marker.scale.y = box.width;
    marker.scale.z = obstacle.height;
    marker.color = colorOf(obstacle.type);
    array.markers.push_back(marker);
  }
  return array;
}

prompts_to_pavement::MovingObstacles toMovingObstaclesMsg(
    const std::vector<control::MovingObstacle>& obstacles, const ros::Time& stamp) {
  prompts_to_pavement::MovingObstacles msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = kMapFrame;
  for (const control::MovingObstacle& obstacle : obstacles) {
    prompts_to_pavement::MovingObstacle entry;
    entry.track_id = obstacle.track_id;
    entry.x = obstacle.position.x();
    entry.y = obstacle.position.y();
    entry.vx = obstacle.velocity.x();
    entry.vy = obstacle.velocity.y();
    entry.length = obstacle.length_m;
    entry.width = obstacle.width_m;
    entry.yaw = obstacle.yaw_rad;
    entry.yaw_rate = obstacle.yaw_rate_rad_s;
    msg.obstacles.push_back(entry);
  }
  return msg;
}

std::vector<control::MovingObstacle> fromMovingObstaclesMsg(
    const prompts_to_pavement::MovingObstacles& msg, const ros::Time& time, double max_age_s) {
  std::vector<control::MovingObstacle> obstacles;
  const double age_s = (time - msg.header.stamp).toSec();
  if (age_s > max_age_s) return obstacles;
  for (const prompts_to_pavement::MovingObstacle& entry : msg.obstacles) {
    control::MovingObstacle obstacle;
    obstacle.track_id = entry.track_id;
    obstacle.velocity = {entry.vx, entry.vy};
    obstacle.position = geometry::Vec2(entry.x, entry.y);
    obstacle.yaw_rad = entry.yaw;
    obstacle.yaw_rate_rad_s = entry.yaw_rate;
    // Moved on to `time` along its predicted arc.
    obstacle.position = obstacle.predictedPosition(age_s);
    obstacle.yaw_rad = obstacle.predictedYaw(age_s);
    const double turned = obstacle.yaw_rate_rad_s * age_s;
    obstacle.velocity = {std::cos(turned) * entry.vx - std::sin(turned) * entry.vy,
                         std::sin(turned) * entry.vx + std::cos(turned) * entry.vy};
    obstacle.length_m = entry.length;
    obstacle.width_m = entry.width;
    obstacles.push_back(obstacle);
  }
  return obstacles;
}

visualization_msgs::MarkerArray toTrackMarkers(const std::vector<perception::Track>& tracks,
                                               const ros::Time& stamp, const std::string& frame) {
  constexpr double kBoxHeight_m = 1.5;
  constexpr double kMinBoxSide_m = 0.3;
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  for (const perception::Track& track : tracks) {
    visualization_msgs::Marker box;
    box.header.stamp = stamp;
    box.header.frame_id = frame;
    box.ns = "tracks";
    box.id = track.id;
    box.type = visualization_msgs::Marker::CUBE;
    box.action = visualization_msgs::Marker::ADD;
    box.pose = toPoseMsg({track.position.x(), track.position.y(), track.heading_rad});
    box.pose.position.z = 0.5 * kBoxHeight_m;
    box.scale.x = std::max(track.length_m, kMinBoxSide_m);
    box.scale.y = std::max(track.width_m, kMinBoxSide_m);
    box.scale.z = kBoxHeight_m;
    box.color.r = 1.0f;
    box.color.g = 0.55f;
    box.color.a = 0.6f;
    array.markers.push_back(box);

    visualization_msgs::Marker arrow = box;
    arrow.ns = "track_velocity";
    arrow.type = visualization_msgs::Marker::ARROW;
    arrow.pose = geometry_msgs::Pose();
    arrow.pose.orientation.w = 1.0;
    geometry_msgs::Point from;
    from.x = track.position.x();
    from.y = track.position.y();
    from.z = kBoxHeight_m + 0.2;
    geometry_msgs::Point to = from;
    to.x += track.velocity.x();
    to.y += track.velocity.y();
    arrow.points = {from, to};
    arrow.scale.x = 0.15;  // shaft diameter
    arrow.scale.y = 0.4;   // head diameter
    arrow.scale.z = 0.5;   // head length
    arrow.color.r = 1.0f;
    arrow.color.g = 0.2f;
    arrow.color.a = 1.0f;
    array.markers.push_back(arrow);

    visualization_msgs::Marker label = box;
    label.ns = "track_labels";
    label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    label.pose.position.z = kBoxHeight_m + 1.0;
    label.scale.x = label.scale.y = 0.0;
    label.scale.z = 0.8;
    label.color.r = label.color.g = label.color.b = label.color.a = 1.0f;
    char text[48];
    std::snprintf(text, sizeof text, "T%d %.1f m/s", track.id, track.speed());
    label.text = text;
    array.markers.push_back(label);
  }
  return array;
}

geometry_msgs::PolygonStamped toPolygonMsg(const geometry::OrientedBox& box, const ros::Time& stamp,
                                           const std::string& frame) {
  geometry_msgs::PolygonStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  for (const auto& corner : box.corners()) {
    geometry_msgs::Point32 point;
    point.x = static_cast<float>(corner.x());
    point.y = static_cast<float>(corner.y());
    msg.polygon.points.push_back(point);
  }
  return msg;
}

visualization_msgs::Marker toLineStripMarker(const std::vector<Pose2D>& poses, int id,
                                             const std::string& ns, const ros::Time& stamp, float r,
                                             float g, float b, float a, double width_m,
                                             const std::string& frame) {
  visualization_msgs::Marker marker;
  marker.header.stamp = stamp;
  marker.header.frame_id = frame;
  marker.ns = ns;
  marker.id = id;
  marker.type = visualization_msgs::Marker::LINE_STRIP;
  marker.action = visualization_msgs::Marker::ADD;
  marker.pose.orientation.w = 1.0;
  marker.scale.x = width_m;
  marker.color.r = r;
  marker.color.g = g;
  marker.color.b = b;
  marker.color.a = a;
  for (const auto& pose : poses) {
    geometry_msgs::Point point;
    point.x = pose.x;
    point.y = pose.y;
    marker.points.push_back(point);
  }
  return marker;
}

}  // namespace p2p::ros_nodes
