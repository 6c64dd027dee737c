#include "prompts_to_pavement/ros/ros_services.hpp"

#include <algorithm>
#include <cmath>

#include <nav_msgs/Path.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Header.h>
#include <std_msgs/String.h>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/ros/convert.hpp"
#include "prompts_to_pavement/ros/lockstep.hpp"
#include "prompts_to_pavement/ros/node_support.hpp"
#include "prompts_to_pavement/ros/trigger_policy.hpp"

namespace p2p::ros_nodes {

using geometry::Vec2;
using nav::MotionStatus;

namespace {

/// A straight drive is complete this close to its end. The controller's own goal check
/// would also wait for the car to stand still within its tolerance, which a drive that
/// hands over to the next action does not need.
constexpr double kDriveEndTolerance_m = 0.1;

nav::PlanError planErrorOf(std::uint8_t code) {
  switch (code) {
    case 1:
      return nav::PlanError::start_in_collision;
    case 2:
      return nav::PlanError::goal_in_collision;
    case 3:
      return nav::PlanError::goal_off_drivable_area;
    default:
      return nav::PlanError::no_path_within_budget;
  }
}

/// The end of a follow_path goal as a motion status (FollowPath.action's result codes).
nav::MotionState motionStateOf(const actionlib::SimpleClientGoalState& state,
                               const prompts_to_pavement::FollowPathResultConstPtr& result) {
  using Goal = actionlib::SimpleClientGoalState;
  const std::string message = result ? result->message : state.getText();
  switch (state.state_) {
    case Goal::PENDING:
    case Goal::ACTIVE:
      return {MotionStatus::running, ""};
    case Goal::PREEMPTED:
    case Goal::RECALLED:
      return {MotionStatus::cancelled, "cancelled"};
    case Goal::SUCCEEDED:
      return {MotionStatus::succeeded, message};
    default:
      break;
  }
  if (!result) return {MotionStatus::failed, "follow_path: " + state.getText()};
  switch (result->result_code) {
    case 1:
      return {MotionStatus::blocked, message};
    case 2:
      return {MotionStatus::no_progress, message};
    default:
      return {MotionStatus::failed, message};
  }
}

}  // namespace

RosServices::RosServices(ros::NodeHandle nh, const world::Scenario& scenario,
                         const world::VehicleParams& vehicle, const RosServicesSettings& settings)
    : nh_(nh),
      settings_(settings),
      tf_listener_(tf_buffer_),
      plan_client_(nh, "compute_path_to_pose", /*spin_thread=*/false),
      follow_client_(nh, "follow_path", /*spin_thread=*/false),
      costmap_(nh, scenario.road, vehicle, scenario.grid_resolution_m,
               world::egoLaneDirection(scenario), nav::costmapSettings(settings.perception),
               tf_buffer_,
               [this](const geometry::Pose2D& sensor, const std::vector<Vec2>& hits, double stamp_s,
                      double range_max_m) { onScan(sensor, hits, stamp_s, range_max_m); }),
      perception_(scenario.road, world::egoLaneDirection(scenario), vehicle,
                  costmap_.withCostmap(nav::shoulderInset), settings.perception) {
  policy_pub_ = nh_.advertise<std_msgs::String>("lane_policy", 1, /*latch=*/true);
  speed_pub_ = nh_.advertise<std_msgs::Float64>("speed_limit", 1, /*latch=*/true);
  clear_pub_ = nh_.advertise<std_msgs::Header>("costmap/clear", 1);
  // The stops go to the collision monitor too, the one publisher of the car's /cmd_vel.
  cmd_pub_ = nh_.advertise<geometry_msgs::TwistStamped>("cmd_vel_raw", 1);
  operator_pub_ = nh_.advertise<std_msgs::String>("operator_request", 1, /*latch=*/true);
  tracks_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("tracks", 1);
  moving_pub_ = nh_.advertise<prompts_to_pavement::MovingObstacles>("moving_obstacles", 1);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 1, /*latch=*/true);
  odom_sub_ = nh_.subscribe("odom", 5, &RosServices::onOdom, this);
  setLanePolicy(nav::LanePolicy::keep_lane);
  setSpeedLimit(0.0);
}

RosServices::~RosServices() = default;

bool RosServices::waitForServers() {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(settings_.server_wait_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    if (serversConnected()) return true;
    ros::WallDuration(0.1).sleep();
  }
  return false;
}

bool RosServices::serversConnected() const {
  return plan_client_.isServerConnected() && follow_client_.isServerConnected();
}

void RosServices::setGoal(const nav::Pose2D& goal) {
  std::lock_guard<std::mutex> lock(mutex_);
  goal_ = goal;
}

void RosServices::clearOperatorRequest() {
  std::lock_guard<std::mutex> lock(mutex_);
  operator_request_.reset();
}

void RosServices::onScan(const geometry::Pose2D& sensor, const std::vector<Vec2>& hits,
                         double stamp_s, double range_max_m) {
  std::vector<perception::Track> tracks;
  std::vector<control::MovingObstacle> moving;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    perception_.setScanHits(geometry::position(sensor), hits, stamp_s, range_max_m);
    tracks = perception_.tracks();
    moving = perception_.movingObstacles(stamp_s);
  }
  tracks_pub_.publish(toTrackMarkers(tracks, ros::Time(stamp_s)));
  moving_pub_.publish(toMovingObstaclesMsg(moving, ros::Time(stamp_s)));
}

void RosServices::onOdom(const nav_msgs::Odometry& odom) {
  std::lock_guard<std::mutex> lock(mutex_);
  velocity_ = {odom.twist.twist.linear.x, odom.twist.twist.angular.z};
  odom_stamp_ = odom.header.stamp;
}

void RosServices::awaitState(const ros::Time& stamp) const {
  awaitWall(
      [&] {
        std::lock_guard<std::mutex> lock(mutex_);
        return odom_stamp_ >= stamp && tf_buffer_.canTransform(kMapFrame, kBaseFrame, stamp);
      },
      0.5);
}

ros::Time RosServices::lastCommandStamp() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_command_stamp_;
}

nav::PlanResult RosServices::plan(const nav::Pose2D& goal, const std::string& planner_id) {
  if (!planner_id.empty() && planner_id != "GridBased") {
    return {{},
            nav::PlanError::unknown_planner,
            "planner_id '" + planner_id + "' is unknown; use '' or 'GridBased'"};
  }
  const nav::PlanResult unavailable{
      {}, nav::PlanError::no_path_within_budget, serverUnavailableReason("planner_server")};
  if (!plan_client_.isServerConnected()) return unavailable;
  const ros::Time now = ros::Time::now();
  prompts_to_pavement::ComputePathToPoseGoal request;
  request.goal = toPoseStamped(goal, now);
  request.use_start = true;
  request.start = toPoseStamped(pose(), now);
  request.state_stamp = now;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    request.cleared_at = cleared_at_;
  }
  plan_client_.sendGoal(request);
  // Polled in wall time: in lockstep sim time stands still until the answer is in, and a
  // planner that goes away meanwhile is noticed at once.
  const ros::Time deadline = ros::Time::now() + ros::Duration(settings_.plan_timeout_s);
  // Each copy waits twice as long as the one before, so a plan that is only slow ends.
  double resend_after_s = settings_.plan_resend_wall_s;
  ros::WallTime resend_at = ros::WallTime::now() + ros::WallDuration(resend_after_s);
  while (!plan_client_.getState().isDone()) {
    if (ros::WallTime::now() > resend_at) {
      ROS_WARN(
          "bt_navigator: compute_path_to_pose sent no answer within %.1f s of wall time; "
          "asking again",
          resend_after_s);
      plan_client_.sendGoal(request);
      resend_after_s *= 2.0;
      resend_at = ros::WallTime::now() + ros::WallDuration(resend_after_s);
    }
    if (!plan_client_.isServerConnected()) {
      plan_client_.cancelGoal();
      return unavailable;
    }
    if (!ros::ok() || ros::Time::now() > deadline) {
      plan_client_.cancelGoal();
      return {{},
              nav::PlanError::no_path_within_budget,
              "compute_path_to_pose did not answer within " +
                  std::to_string(settings_.plan_timeout_s) + " s"};
    }
    ros::WallDuration(0.001).sleep();
  }
  const auto result = plan_client_.getResult();
  if (!result) {
    return {{}, nav::PlanError::no_path_within_budget, "compute_path_to_pose sent no result"};
  }
  if (result->error_code != 0) {
    return {{}, planErrorOf(result->error_code), result->error_msg};
  }
  plan_pub_.publish(result->path);
  return {fromPathMsg(result->path), nav::PlanError::none, ""};
}

void RosServices::clearPlan() {
  nav_msgs::Path empty;
  empty.header.stamp = ros::Time::now();
  empty.header.frame_id = kMapFrame;
  plan_pub_.publish(empty);
}

bool RosServices::isPathValid(const nav::Path& path) {
  return costmap_.withCostmap([&](const planning::Costmap& costmap) {
    return std::all_of(path.poses.begin(), path.poses.end(),
                       [&](const nav::Pose2D& pose) { return costmap.isFootprintFree(pose); });
  });
}

nav::MotionId RosServices::startMotion(Motion motion) {
  if (current_ != nav::kNoMotion) {
    refreshCurrent();
    Motion& previous = motions_[current_];
    if (previous.state.status == MotionStatus::running) {
      previous.state = {MotionStatus::preempted, "replaced by motion " + std::to_string(next_id_)};
    }
  }
  current_ = next_id_++;
  motions_[current_] = motion;
  return current_;
}

void RosServices::finishCurrent(MotionStatus status, const std::string& message) {
  Motion& motion = motions_[current_];
  if (motion.state.status != MotionStatus::running) return;
  motion.state = {status, message};
  if (motion.kind != Motion::Kind::wait) follow_client_.cancelGoal();
}

void RosServices::refreshCurrent() const {
  auto it = motions_.find(current_);
  if (it == motions_.end() || it->second.state.status != MotionStatus::running) return;
  Motion& motion = it->second;
  const double t = now();
  if (motion.kind == Motion::Kind::wait) {
    if (t >= motion.deadline_s) motion.state = {MotionStatus::succeeded, "waited"};
    return;
  }
  motion.state = motionStateOf(follow_client_.getState(), follow_client_.getResult());
  if (motion.state.status == MotionStatus::running && !follow_client_.isServerConnected()) {
    motion.state = {MotionStatus::failed, serverUnavailableReason("controller_server")};
    return;
  }
  if (motion.kind != Motion::Kind::drive || motion.state.status != MotionStatus::running) return;
  const nav::StraightDrive& drive = *motion.drive;
  const nav::Pose2D car = pose();
  const double travelled_m = drive.travelled(perception_.road(), car);
  const double remaining_m = drive.request().distance_m - travelled_m;
  const double check_m =
      drive.corridorToCheck(velocity_.speed_m_s, remaining_m, perception_.vehicle().max_decel_m_s2,
                            settings_.drive_check_period_s);
  if (remaining_m <= kDriveEndTolerance_m) {
    motion.state = {MotionStatus::succeeded, "drove " + std::to_string(travelled_m) + " m"};
  } else if (t > motion.deadline_s) {
    motion.state = {MotionStatus::failed,
                    "time allowance exceeded with " + std::to_string(remaining_m) + " m to go"};
  } else if (perception_.isCorridorBlocked(car, check_m, drive.backwards())) {
    motion.state = {MotionStatus::blocked, std::string("obstacle ") +
                                               (drive.backwards() ? "behind" : "ahead") +
                                               " within " + std::to_string(check_m) + " m"};
    publishZeroCommand();
  } else {
    return;
  }
  const_cast<FollowClient&>(follow_client_).cancelGoal();
}

nav::MotionId RosServices::follow(const nav::Path& path, const std::string& controller_id) {
  nav::MotionId id = nav::kNoMotion;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Motion motion;
    motion.kind = Motion::Kind::follow;
    id = startMotion(motion);
    if (!controller_id.empty() && controller_id != "FollowPath") {
      motions_[id].state = {MotionStatus::failed, "controller_id '" + controller_id +
                                                      "' is unknown; use '' or 'FollowPath'"};
      return id;
    }
    if (path.empty()) {
      motions_[id].state = {MotionStatus::failed, "the path is empty"};
      return id;
    }
    if (!follow_client_.isServerConnected()) {
      motions_[id].state = {MotionStatus::failed, serverUnavailableReason("controller_server")};
      return id;
    }
    prompts_to_pavement::FollowPathGoal goal;
    goal.path = toPathMsg(path, ros::Time::now());
    sendFollowGoal(goal);
  }
  awaitGoalStart();
  return id;
}

void RosServices::sendFollowGoal(const prompts_to_pavement::FollowPathGoal& goal) {
  follow_feedbacks_ = 0;
  follow_client_.sendGoal(
      goal, FollowClient::SimpleDoneCallback(), FollowClient::SimpleActiveCallback(),
      [this](const prompts_to_pavement::FollowPathFeedbackConstPtr&) { ++follow_feedbacks_; });
}

void RosServices::awaitGoalStart() {
  if (!settings_.lockstep) return;
  const bool started =
      awaitWall([this] { return follow_feedbacks_ > 0 || follow_client_.getState().isDone(); },
                settings_.goal_start_wait_s);
  if (!started) {
    ROS_WARN("bt_navigator: follow_path sent no feedback within %.1f s of wall time",
             settings_.goal_start_wait_s);
  }
}

nav::MotionId RosServices::drive(const nav::DriveRequest& request) {
  const nav::Pose2D start = pose();
  nav::MotionId id = nav::kNoMotion;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Motion motion;
    motion.kind = Motion::Kind::drive;
    motion.deadline_s = now() + request.time_allowance_s;
    motion.drive.emplace(perception_.road(), start, request);
    id = startMotion(motion);
    if (request.distance_m <= 0.0 || request.speed_m_s == 0.0) {
      motions_[id].state = {MotionStatus::failed,
                            "a drive needs a positive distance and a non-zero speed"};
      return id;
    }
    if (!follow_client_.isServerConnected()) {
      motions_[id].state = {MotionStatus::failed, serverUnavailableReason("controller_server")};
      return id;
    }
    prompts_to_pavement::FollowPathGoal goal;
    goal.path = toPathMsg(motions_[id].drive->path(), ros::Time::now());
    goal.max_speed = static_cast<float>(std::abs(request.speed_m_s));
    sendFollowGoal(goal);
  }
  awaitGoalStart();
  return id;
}

nav::MotionId RosServices::wait(double duration_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (current_ != nav::kNoMotion) finishCurrent(MotionStatus::preempted, "replaced by a wait");
  Motion motion;
  motion.kind = Motion::Kind::wait;
  motion.deadline_s = now() + duration_s;
  const nav::MotionId id = startMotion(motion);
  publishZeroCommand();
  return id;
}

nav::MotionState RosServices::motionState(nav::MotionId id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (id == current_) refreshCurrent();
  const auto it = motions_.find(id);
  if (it == motions_.end()) {
    return {MotionStatus::unknown, "motion " + std::to_string(id) + " was never started"};
  }
  return it->second.state;
}

void RosServices::cancelMotion(nav::MotionId id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (id != current_) return;
  refreshCurrent();
  finishCurrent(MotionStatus::cancelled, "cancelled");
  publishZeroCommand();
}

void RosServices::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (current_ != nav::kNoMotion) {
    refreshCurrent();
    finishCurrent(MotionStatus::cancelled, "stopped");
  }
  publishZeroCommand();
}

void RosServices::publishZeroCommand() const {
  const ros::Time now = ros::Time::now();
  // Callers hold mutex_, which guards the stamp. Lockstep waits only for what can arrive:
  // a stop sent before the collision monitor is connected is lost.
  if (cmd_pub_.getNumSubscribers() > 0) last_command_stamp_ = now;
  cmd_pub_.publish(toTwistStamped({}, now));
}

void RosServices::clearCostmap() {
  std_msgs::Header clear;
  clear.stamp = ros::Time::now();
  costmap_.clearUpTo(clear.stamp);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cleared_at_ = clear.stamp;
  }
  clear_pub_.publish(clear);
}

void RosServices::setLanePolicy(nav::LanePolicy policy) {
  costmap_.withCostmap([&](planning::Costmap& costmap) { costmap.setLanePolicy(policy); });
  std_msgs::String msg;
  msg.data = std::string(planning::toString(policy));
  nh_.setParam(kLanePolicyParam, msg.data);
  policy_pub_.publish(msg);
}

nav::LanePolicy RosServices::lanePolicy() const {
  return costmap_.withCostmap(
      [](const planning::Costmap& costmap) { return costmap.lanePolicy(); });
}

void RosServices::setSpeedLimit(double speed_m_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  speed_limit_ = speed_m_s > 0.0 ? std::optional<double>(speed_m_s) : std::nullopt;
  std_msgs::Float64 msg;
  msg.data = speed_limit_.value_or(0.0);
  speed_pub_.publish(msg);
}

std::optional<double> RosServices::speedLimit() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speed_limit_;
}

std::optional<nav::LaneInfo> RosServices::currentLane() const {
  const nav::Pose2D car = pose();
  std::lock_guard<std::mutex> lock(mutex_);
  return perception_.currentLane(car);
}

std::optional<std::string> RosServices::resolveLane(const std::string& lane) const {
  const nav::Pose2D car = pose();
  std::lock_guard<std::mutex> lock(mutex_);
  return perception_.resolveLane(lane, car);
}

std::optional<nav::LaneClearance> RosServices::isLaneClear(const std::string& lane, double ahead_m,
                                                           double behind_m,
                                                           double time_needed_s) const {
  const nav::Pose2D car = pose();
  std::lock_guard<std::mutex> lock(mutex_);
  return perception_.isLaneClear(lane, ahead_m, behind_m, time_needed_s, car);
}

std::vector<perception::Track> RosServices::tracks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return perception_.tracks();
}

bool RosServices::isObstacleAhead(double distance_m) const {
  const nav::Pose2D car = pose();
  std::lock_guard<std::mutex> lock(mutex_);
  return perception_.isCorridorBlocked(car, distance_m, false);
}

std::optional<nav::Pose2D> RosServices::lanePoseAhead(const std::string& lane,
                                                      double ahead_m) const {
  const nav::Pose2D car = pose();
  std::lock_guard<std::mutex> lock(mutex_);
  return perception_.lanePoseAhead(lane, ahead_m, car);
}

std::optional<nav::LaneBlockage> RosServices::laneBlockage(const std::string& lane, double from_m,
                                                           double to_m) const {
  const nav::Pose2D car = pose();
  std::lock_guard<std::mutex> lock(mutex_);
  return perception_.laneBlockage(lane, from_m, to_m, car);
}

std::optional<double> RosServices::laneSeenFree(const std::string& lane, double from_m,
                                                double to_m) const {
  const nav::Pose2D car = pose();
  std::lock_guard<std::mutex> lock(mutex_);
  return perception_.laneSeenFree(lane, from_m, to_m, car);
}

nav::Pose2D RosServices::pose() const {
  const auto pose = lookupPose(tf_buffer_, kBaseFrame, ros::Time(0));
  return pose.value_or(nav::Pose2D{});
}

nav::Velocity RosServices::velocity() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return velocity_;
}

std::optional<nav::Pose2D> RosServices::goal() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return goal_;
}

void RosServices::requestOperator(const std::string& message) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    operator_request_ = nav::OperatorRequest{message, now()};
  }
  stop();
  std_msgs::String msg;
  msg.data = message;
  operator_pub_.publish(msg);
  ROS_WARN("operator requested: %s", message.c_str());
}

std::optional<nav::OperatorRequest> RosServices::operatorRequest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return operator_request_;
}

double RosServices::now() const {
  return ros::Time::now().toSec();
}

}  // namespace p2p::ros_nodes
