#pragma once

/// The one place where ROS messages and the core types meet. Frames: the world of a
/// scenario is the `map` frame; `odom` coincides with it (the simulator has no drift).

#include <string>
#include <vector>

#include <geometry_msgs/PolygonStamped.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include "prompts_to_pavement/MovingObstacles.h"

#include "prompts_to_pavement/control/moving_obstacle.hpp"
#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/geometry/vec2.hpp"
#include "prompts_to_pavement/perception/track.hpp"
#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/planning/path.hpp"
#include "prompts_to_pavement/result.hpp"
#include "prompts_to_pavement/sim/bicycle_model.hpp"
#include "prompts_to_pavement/sim/lidar.hpp"
#include "prompts_to_pavement/world/obstacle.hpp"
#include "prompts_to_pavement/world/occupancy_grid.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::ros_nodes {

using geometry::Pose2D;

inline constexpr char kMapFrame[] = "map";
inline constexpr char kOdomFrame[] = "odom";
inline constexpr char kBaseFrame[] = "base_link";
inline constexpr char kLaserFrame[] = "laser";
inline constexpr char kCameraFrame[] = "camera";
/// Parameter holding the lane policy the navigator set last (as /lane_policy, but read
/// synchronously by the planner server).
inline constexpr char kLanePolicyParam[] = "lane_policy";

/// Yaw of a quaternion about z (roll and pitch are ignored: the world is planar).
double yawOf(const geometry_msgs::Quaternion& q);
geometry_msgs::Quaternion quaternionFromYaw(double yaw_rad);

geometry_msgs::Pose toPoseMsg(const Pose2D& pose);
Pose2D fromPoseMsg(const geometry_msgs::Pose& pose);
/// `pose` expressed in the target frame of `target_from_source` (what tf's
/// lookupTransform(target, pose's frame) returns); the header's stamp is kept.
geometry_msgs::PoseStamped transformPose(const geometry_msgs::TransformStamped& target_from_source,
                                         const geometry_msgs::PoseStamped& pose);
/// The goal a map-frame goal message asks for (an empty frame counts as map; goals in
/// other frames go through transformPose first), or why it cannot be one: a coordinate
/// that is not finite, an orientation that is no rotation (a zero quaternion), a position
/// off the road's lanes and shoulders, or one the lane rules keep a car driving
/// `our_direction` from: in a lane of the other direction (or on the shoulder beside one),
/// or facing more than 90 degrees off the direction of travel there. A quaternion of
/// another length is normalised.
p2p::Result<Pose2D, std::string> goalFromMsg(const geometry_msgs::PoseStamped& goal,
                                             const world::Road& road,
                                             world::LaneDirection our_direction);
geometry_msgs::PoseStamped toPoseStamped(const Pose2D& pose, const ros::Time& stamp,
                                         const std::string& frame = kMapFrame);
geometry_msgs::Pose2D toPose2DMsg(const Pose2D& pose);
Pose2D fromPose2DMsg(const geometry_msgs::Pose2D& pose);

/// `child` placed at `pose` in `parent`.
geometry_msgs::TransformStamped toTransform(const Pose2D& pose, const ros::Time& stamp,
                                            const std::string& parent, const std::string& child);
/// The 2D part of a transform (x, y, yaw).
Pose2D fromTransform(const geometry_msgs::Transform& transform);

nav_msgs::Path toPathMsg(const planning::Path& path, const ros::Time& stamp,
                         const std::string& frame = kMapFrame);
planning::Path fromPathMsg(const nav_msgs::Path& path);

geometry_msgs::Twist toTwist(const sim::VelocityCommand& command);
sim::VelocityCommand fromTwist(const geometry_msgs::Twist& twist);
/// A command on /cmd_vel_raw and /cmd_vel: stamped with the sim time of the state it was
/// computed from (frame base_link), so that the sim in lockstep knows when it has arrived.
geometry_msgs::TwistStamped toTwistStamped(const sim::VelocityCommand& command,
                                           const ros::Time& stamp);

/// The scan in the convention of sensor_msgs/LaserScan; beams without a return keep +inf.
sensor_msgs::LaserScan toLaserScanMsg(const sim::LidarScan& scan, const ros::Time& stamp,
                                      const std::string& frame = kLaserFrame);
/// World positions of the beams that returned (finite range within [range_min, range_max)),
/// for a sensor at `sensor_pose` in the world.
std::vector<geometry::Vec2> scanHitPoints(const sensor_msgs::LaserScan& scan,
                                          const Pose2D& sensor_pose);
/// One world point per beam: the return, or the point at range_max for a beam without one
/// (what Costmap::updateObstacles clears along).
std::vector<geometry::Vec2> scanBeamEndpoints(const sensor_msgs::LaserScan& scan,
                                              const Pose2D& sensor_pose);

/// Cell values map as costmap_2d's: 0 free, 1..252 scaled to 1..98, 253 -> 99, 254 -> 100,
/// 255 -> -1 (unknown).
std::int8_t toOccupancyValue(std::uint8_t cost);
nav_msgs::OccupancyGrid toOccupancyGridMsg(const world::OccupancyGrid& grid, const ros::Time& stamp,
                                           const std::string& frame = kMapFrame);
/// The costmap's 0..254 cost of every cell (obstacles and inflation included).
nav_msgs::OccupancyGrid toOccupancyGridMsg(const planning::Costmap& costmap, const ros::Time& stamp,
                                           const std::string& frame = kMapFrame);

/// One box marker per obstacle (footprint at `t_s`, extruded to its height), in namespace
/// "obstacles"; a DELETEALL marker first so removed obstacles disappear.
visualization_msgs::MarkerArray toObstacleMarkers(const std::vector<world::Obstacle>& obstacles,
                                                  double t_s, const ros::Time& stamp,
                                                  const std::string& frame = kMapFrame);
geometry_msgs::PolygonStamped toPolygonMsg(const geometry::OrientedBox& box, const ros::Time& stamp,
                                           const std::string& frame = kMapFrame);

/// The LiDAR tracks: per track a box (namespace "tracks", id = track id; its road-aligned
/// size, at least 0.3 m, 1.5 m high), its velocity over one second as an arrow
/// ("track_velocity") and "T<id> <speed> m/s" as text ("track_labels"); a DELETEALL marker
/// first so dropped tracks disappear.
/// The moving obstacles as they stand at `stamp` (map frame).
prompts_to_pavement::MovingObstacles toMovingObstaclesMsg(
    const std::vector<control::MovingObstacle>& obstacles, const ros::Time& stamp);
/// The obstacles of `msg` predicted from its stamp to `time` at their velocities. None when
/// the message is older than `max_age_s` (its tracks were not renewed: the scans stopped).
std::vector<control::MovingObstacle> fromMovingObstaclesMsg(
    const prompts_to_pavement::MovingObstacles& msg, const ros::Time& time, double max_age_s);

visualization_msgs::MarkerArray toTrackMarkers(const std::vector<perception::Track>& tracks,
                                               const ros::Time& stamp,
                                               const std::string& frame = kMapFrame);

/// A LINE_STRIP marker through the poses (MPPI candidates, trajectories).
visualization_msgs::Marker toLineStripMarker(const std::vector<Pose2D>& poses, int id,
                                             const std::string& ns, const ros::Time& stamp, float r,
                                             float g, float b, float a, double width_m = 0.05,
                                             const std::string& frame = kMapFrame);

}  // namespace p2p::ros_nodes
