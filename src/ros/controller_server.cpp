#include "prompts_to_pavement/ros/controller_server.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Path.h>
#include <visualization_msgs/MarkerArray.h>

#include "prompts_to_pavement/control/mppi_settings.hpp"
#include "prompts_to_pavement/ros/convert.hpp"
#include "prompts_to_pavement/ros/node_support.hpp"

namespace p2p::ros_nodes {

namespace {

// Result codes of action/FollowPath.action.
constexpr std::uint8_t kGoalReached = 0;
constexpr std::uint8_t kBlocked = 1;
constexpr std::uint8_t kNoProgress = 2;
constexpr std::uint8_t kCancelled = 3;
constexpr std::uint8_t kInvalidPath = 4;

/// Moving obstacles not renewed for this long are dropped: the navigator's scans stopped.
constexpr double kMovingObstaclesMaxAge_s = 1.0;

/// Wall seconds a cycle in lockstep waits for the state of its sim time to arrive.
constexpr double kStateWait_s = 0.5;

std::unique_ptr<control::Controller> makeController(const ros::NodeHandle& private_nh) {
  auto settings = control::loadMppiSettings(requiredParam(private_nh, "mppi"));
  if (!settings) throw std::runtime_error(settings.error());
  settings->vehicle = loadVehicleParam(private_nh);
  auto controller = control::Controller::create(settings.value());
  if (!controller) throw std::runtime_error(controller.error());
  return std::move(controller).value();
}

}  // namespace

ControllerServer::ControllerServer(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      tf_listener_(tf_buffer_),
      scenario_(loadScenarioParam(private_nh)),
      costmap_(nh, scenario_.road, loadVehicleParam(private_nh), scenario_.grid_resolution_m,
               world::egoLaneDirection(scenario_),
               nav::costmapSettings(loadPerceptionParam(private_nh)), tf_buffer_),
      controller_(makeController(private_nh)),
      control_rate_hz_(loadNavigationParam(private_nh).control_rate_hz),
      server_(
          nh, "follow_path",
          [this](const prompts_to_pavement::FollowPathGoalConstPtr& goal) { onGoal(goal); },
          false) {
  private_nh.param("candidates", candidate_count_, candidate_count_);
  cycle_ = std::make_unique<LockstepCycle>(nh_, control_rate_hz_);
  // The collision monitor passes it on to the car's /cmd_vel.
  cmd_pub_ = nh_.advertise<geometry_msgs::TwistStamped>("cmd_vel_raw", 1);
  local_plan_pub_ = nh_.advertise<nav_msgs::Path>("local_plan", 1);
  candidates_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("mppi/candidates", 1);
  odom_sub_ = nh_.subscribe("odom", 5, &ControllerServer::onOdom, this);
  speed_sub_ = nh_.subscribe("speed_limit", 1, &ControllerServer::onSpeedLimit, this);
  moving_sub_ = nh_.subscribe("moving_obstacles", 1, &ControllerServer::onMovingObstacles, this);
  server_.start();
  ROS_INFO("controller_server: MPPI with %d samples x %d steps at %.0f Hz%s",
           controller_->settings().batch_size, controller_->settings().time_steps, control_rate_hz_,
           cycle_->lockstep() ? " (lockstep: the sim waits for each cycle)" : "");
}

void ControllerServer::onOdom(const nav_msgs::Odometry& odom) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  speed_m_s_ = odom.twist.twist.linear.x;
  odom_stamp_ = odom.header.stamp;
}

void ControllerServer::onSpeedLimit(const std_msgs::Float64& limit) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  speed_limit_m_s_ = limit.data > 0.0 ? limit.data : 0.0;
}

void ControllerServer::onMovingObstacles(
    const prompts_to_pavement::MovingObstacles::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  moving_obstacles_ = msg;
}

void ControllerServer::publishCommand(const sim::VelocityCommand& command, const ros::Time& stamp) {
  // Lockstep waits only for what can arrive: a command sent before the collision monitor
  // is connected is lost.
  if (cmd_pub_.getNumSubscribers() > 0) cycle_->commanded(stamp);
  cmd_pub_.publish(toTwistStamped(command, stamp));
}

void ControllerServer::publishStop() {
  publishCommand({}, ros::Time::now());
}

void ControllerServer::finish(std::uint8_t code, const std::string& message, bool succeeded) {
  controller_->clearPath();
  publishStop();
  // Before the result: whoever waits for it may report to the sim next.
  cycle_->idle();
  endGoal(code, message, succeeded);
}

void ControllerServer::endGoal(std::uint8_t code, const std::string& message, bool succeeded) {
  prompts_to_pavement::FollowPathResult result;
  result.result_code = code;
  result.message = message;
  if (succeeded) {
    server_.setSucceeded(result, message);
  } else if (code == kCancelled) {
    server_.setPreempted(result, message);
  } else {
    server_.setAborted(result, message);
  }
}

void ControllerServer::onGoal(const prompts_to_pavement::FollowPathGoalConstPtr& goal) {
  if (goal->path.poses.empty()) {
    finish(kInvalidPath, "follow_path: the path is empty", false);
    return;
  }
  const planning::Path path = fromPathMsg(goal->path);
  const double reference = controller_->settings().reference_speed_m_s;
  if (replan_pending_) {
    controller_->updatePath(path);
  } else {
    controller_->setPath(path);
  }
  replan_pending_ = false;
  // A preempt ends the wait for the next cycle: a replaced path is handed over at once, so in
  // lockstep the new goal's first command is for the state the navigator sent it from.
  const auto preempted = [this] { return server_.isPreemptRequested(); };
  cycle_->start(ros::Time::now());
  while (ros::ok()) {
    if (server_.isPreemptRequested()) {
      if (server_.isNewGoalAvailable()) {
        // A new path while driving is a replan: hand over to it without stopping the car.
        replan_pending_ = true;
        endGoal(kCancelled, "follow_path: replaced by a new path", false);
      } else {
        finish(kCancelled, "follow_path: cancelled", false);
      }
      return;
    }
    const ros::Time now = ros::Time::now();
    if (cycle_->lockstep()) {
      awaitWall(
          [&] {
            std::lock_guard<std::mutex> lock(state_mutex_);
            return odom_stamp_ >= now && tf_buffer_.canTransform(kMapFrame, kBaseFrame, now);
          },
          kStateWait_s);
    }
    const auto pose = lookupPose(tf_buffer_, kBaseFrame, ros::Time(0));
    if (!pose) {
      publishStop();
      cycle_->done();
      cycle_->wait(preempted);
      continue;
    }
    double speed = 0.0;
    double cap = reference;
    prompts_to_pavement::MovingObstacles::ConstPtr moving;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      speed = speed_m_s_;
      if (speed_limit_m_s_ > 0.0) cap = std::min(cap, speed_limit_m_s_);
      moving = moving_obstacles_;
    }
    if (goal->max_speed > 0.0F) cap = std::min(cap, static_cast<double>(goal->max_speed));
    controller_->setSpeedLimit(cap);
    const double now_s = now.toSec();
    controller_->setMovingObstacles(
        moving ? fromMovingObstaclesMsg(*moving, now, kMovingObstaclesMaxAge_s)
               : std::vector<control::MovingObstacle>{});
    const control::ControllerOutput output =
        costmap_.withCostmap([&](const planning::Costmap& costmap) {
          return controller_->computeCommand(*pose, speed, costmap, now_s);
        });
    switch (output.status) {
      case control::ControllerStatus::goal_reached:
        finish(kGoalReached, "goal reached", true);
        return;
      case control::ControllerStatus::blocked:
        finish(kBlocked, output.message, false);
        return;
      case control::ControllerStatus::no_progress:
        finish(kNoProgress, output.message, false);
        return;
      case control::ControllerStatus::no_path:
        finish(kInvalidPath, output.message, false);
        return;
      case control::ControllerStatus::following:
        break;
    }
    publishCommand({output.command.v_m_s, output.command.omega_rad_s}, now);
    prompts_to_pavement::FollowPathFeedback feedback;
    const auto& end = path.poses.back();
    feedback.distance_to_goal = static_cast<float>(std::hypot(end.x - pose->x, end.y - pose->y));
    feedback.speed = static_cast<float>(speed);
    publishTrajectories();
    // The sim learns of this cycle before anyone sees its feedback (the navigator waits for
    // a new goal's first one before it reports its own cycle).
    cycle_->done();
    server_.publishFeedback(feedback);
    cycle_->wait(preempted);
  }
}

void ControllerServer::publishTrajectories() {
  const ros::Time now = ros::Time::now();
  if (local_plan_pub_.getNumSubscribers() > 0) {
    planning::Path local;
    local.poses = controller_->optimalTrajectory();
    local_plan_pub_.publish(toPathMsg(local, now));
  }
  if (candidates_pub_.getNumSubscribers() > 0) {
    visualization_msgs::MarkerArray markers;
    const auto samples = controller_->sampledTrajectories(candidate_count_);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      markers.markers.push_back(toLineStripMarker(samples[i], static_cast<int>(i), "mppi", now,
                                                  0.2F, 0.6F, 1.0F, 0.35F, 0.03));
    }
    candidates_pub_.publish(markers);
  }
}

}  // namespace p2p::ros_nodes
