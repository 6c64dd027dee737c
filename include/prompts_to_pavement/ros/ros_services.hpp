#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <actionlib/client/simple_action_client.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "prompts_to_pavement/ComputePathToPoseAction.h"
#include "prompts_to_pavement/FollowPathAction.h"
#include "prompts_to_pavement/nav/road_perception.hpp"
#include "prompts_to_pavement/nav/services.hpp"
#include "prompts_to_pavement/ros/scan_costmap.hpp"
#include "prompts_to_pavement/world/road.hpp"
#include "prompts_to_pavement/world/scenario.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::ros_nodes {

struct RosServicesSettings {
  double plan_timeout_s = 5.0;  ///< sim seconds to wait for compute_path_to_pose
  double server_wait_s = 30.0;  ///< wall seconds to wait for the action servers at start
  /// In lockstep: the navigator's cycle holds the sim while it waits for a plan and for a
  /// new follow_path goal's first command, so both take no sim time.
  bool lockstep = false;
  /// Wall seconds to wait (lockstep) for a follow_path goal's first feedback.
  double goal_start_wait_s = 5.0;
  /// Wall seconds after which a plan request without an answer is sent again: right after
  /// start-up an action's first goal or result can be lost on a link still being set up,
  /// and in lockstep the sim time of plan_timeout_s never comes while the navigator waits.
  /// The request names its state, so the answer to the copy is the same; each further copy
  /// waits twice as long.
  double plan_resend_wall_s = 3.0;
  /// Sim seconds between two checks of a straight drive's way (the navigator's tick period).
  double drive_check_period_s = 0.1;
  nav::PerceptionSettings perception;
};

/// nav::Services over the ROS graph: planning and path following through the
/// `compute_path_to_pose` and `follow_path` actions, the lane policy on latched /lane_policy
/// (std_msgs/String) and the speed cap on latched /speed_limit (std_msgs/Float64), both
/// consumed by the planner and controller servers; /costmap/clear (std_msgs/Header, stamped
/// with the sim time it is asked at) empties their obstacle layers. A plan request names the
/// state it is for (the tick's sim time, the last clear's stamp) so that the planner plans on
/// it whichever message arrives first. Each path the planner returns is published latched on /plan
/// (nav_msgs/Path), the one publisher of it, so that clearPlan() is the last word. Perception
/// queries (nav::RoadPerception) use /scan and the road of the HD map, and the LiDAR tracks are
/// published on /tracks (visualization_msgs/MarkerArray, map frame) with every scan, the moving
/// ones also on /moving_obstacles (MovingObstacles) for the controller and the collision
/// monitor; the pose comes
/// from tf (map -> base_link) and the velocity from /odom. Straight drives are follow_path goals
/// along a straight path. RequestOperator is published latched on /operator_request
/// (std_msgs/String). A server that is gone fails the plan or motion with "planner_server
/// unavailable" / "controller_server unavailable". Stops go to /cmd_vel_raw stamped now.
///
/// Thread safety: callbacks run on an AsyncSpinner; the tree calls from its own thread;
/// plan() blocks that thread until the planner answers.
class RosServices : public nav::Services {
 public:
  /// Uses the scenario's road (the HD map) and start lane only; never its obstacles.
  RosServices(ros::NodeHandle nh, const world::Scenario& scenario,
              const world::VehicleParams& vehicle, const RosServicesSettings& settings = {});
  ~RosServices() override;

  /// Blocks until both action servers are up; false after `server_wait_s`.
  bool waitForServers();
  /// Both action servers are up now (a dead one is seen within a second or so).
  bool serversConnected() const;
  void setGoal(const nav::Pose2D& goal);
  /// Forgets the operator request (a new goal was given).
  void clearOperatorRequest();
  /// Publishes an empty /plan: the path drawn is gone once navigation ends, fails or a
  /// patch takes over.
  void clearPlan();
  /// The node's tf buffer (map, odom, base_link and the sensors), for goals in other frames.
  const tf2_ros::Buffer& tfBuffer() const { return tf_buffer_; }
  /// The stamp of the newest stop this service published (zero: none yet).
  ros::Time lastCommandStamp() const;
  /// Waits (wall time, bounded) until the car's tf and odometry for sim time `stamp` are in.
  void awaitState(const ros::Time& stamp) const;

  nav::PlanResult plan(const nav::Pose2D& goal, const std::string& planner_id) override;
  bool isPathValid(const nav::Path& path) override;
  nav::MotionId follow(const nav::Path& path, const std::string& controller_id) override;
  nav::MotionId drive(const nav::DriveRequest& request) override;
  nav::MotionId wait(double duration_s) override;
  nav::MotionState motionState(nav::MotionId id) const override;
  void cancelMotion(nav::MotionId id) override;
  void stop() override;
  void clearCostmap() override;
  void setLanePolicy(nav::LanePolicy policy) override;
  nav::LanePolicy lanePolicy() const override;
  void setSpeedLimit(double speed_m_s) override;
  std::optional<double> speedLimit() const override;
  std::optional<nav::LaneInfo> currentLane() const override;
  std::optional<std::string> resolveLane(const std::string& lane) const override;
  std::optional<nav::LaneClearance> isLaneClear(const std::string& lane, double ahead_m,
                                                double behind_m,
                                                double time_needed_s) const override;
  std::vector<perception::Track> tracks() const override;
  bool isObstacleAhead(double distance_m) const override;
  std::optional<nav::Pose2D> lanePoseAhead(const std::string& lane, double ahead_m) const override;
  std::optional<nav::LaneBlockage> laneBlockage(const std::string& lane, double from_m,
                                                double to_m) const override;
  std::optional<double> laneSeenFree(const std::string& lane, double from_m,
                                     double to_m) const override;
  nav::Pose2D pose() const override;
  nav::Velocity velocity() const override;
  std::optional<nav::Pose2D> goal() const override;
  void requestOperator(const std::string& message) override;
  std::optional<nav::OperatorRequest> operatorRequest() const override;
  double now() const override;

 private:
  using FollowClient = actionlib::SimpleActionClient<prompts_to_pavement::FollowPathAction>;
  using PlanClient = actionlib::SimpleActionClient<prompts_to_pavement::ComputePathToPoseAction>;

  /// A motion this service started: a follow_path goal (paths and straight drives) or a
  /// wait. `deadline_s` ends a wait (succeeded) or a drive (failed: time allowance).
  struct Motion {
    enum class Kind { follow, drive, wait };
    Kind kind = Kind::wait;
    nav::MotionState state{nav::MotionStatus::running, ""};
    double deadline_s = 0.0;
    std::optional<nav::StraightDrive> drive;
  };

  /// Feeds the perception (and its tracker) and publishes the tracks on /tracks and
  /// /moving_obstacles.
  void onScan(const geometry::Pose2D& sensor, const std::vector<geometry::Vec2>& hits,
              double stamp_s, double range_max_m);
  void onOdom(const nav_msgs::Odometry& odom);
  /// Starts a new motion, preempting the current one (caller holds mutex_).
  nav::MotionId startMotion(Motion motion);
  /// Ends the current motion with `status` (caller holds mutex_); cancels its goal.
  void finishCurrent(nav::MotionStatus status, const std::string& message);
  /// Updates the current motion from the action state and the clock (caller holds mutex_).
  void refreshCurrent() const;
  void publishZeroCommand() const;
  /// Sends a follow_path goal, counting its feedback (caller holds mutex_).
  void sendFollowGoal(const prompts_to_pavement::FollowPathGoal& goal);
  /// Lockstep: waits until the follow_path goal just sent has its first feedback or has ended.
  void awaitGoalStart();

  ros::NodeHandle nh_;
  RosServicesSettings settings_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  PlanClient plan_client_;
  FollowClient follow_client_;
  ros::Subscriber odom_sub_;
  ros::Publisher policy_pub_, speed_pub_, clear_pub_, cmd_pub_, operator_pub_, tracks_pub_,
      moving_pub_, plan_pub_;

  ScanCostmap costmap_;
  mutable std::mutex mutex_;
  /// Guarded by mutex_.
  nav::RoadPerception perception_;
  nav::Velocity velocity_;
  ros::Time odom_stamp_;
  ros::Time cleared_at_;  ///< the last /costmap/clear's stamp
  mutable ros::Time last_command_stamp_;
  std::atomic<std::uint64_t> follow_feedbacks_{0};  ///< of the current follow_path goal
  /// Mutable: motionState() records a follow_path goal's end when it first sees it.
  mutable std::map<nav::MotionId, Motion> motions_;
  nav::MotionId current_ = nav::kNoMotion;
  nav::MotionId next_id_ = 1;
  std::optional<nav::Pose2D> goal_;
  std::optional<double> speed_limit_;
  std::optional<nav::OperatorRequest> operator_request_;
};

}  // namespace p2p::ros_nodes
