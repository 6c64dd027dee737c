#include "prompts_to_pavement/ros/planner_server.hpp"

#include <nav_msgs/OccupancyGrid.h>

#include "prompts_to_pavement/ros/convert.hpp"
#include "prompts_to_pavement/ros/lockstep.hpp"
#include "prompts_to_pavement/ros/node_support.hpp"

namespace p2p::ros_nodes {

namespace {

std::uint8_t errorCodeOf(planning::PlanFailureKind kind) {
  using Kind = planning::PlanFailureKind;
  switch (kind) {
    case Kind::start_in_collision:
      return 1;
    case Kind::goal_in_collision:
      return 2;
    case Kind::goal_off_drivable_area:
      return 3;
    case Kind::no_path_within_budget:
      return 4;
  }
  return 4;
}

}  // namespace

PlannerServer::PlannerServer(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      tf_listener_(tf_buffer_),
      scenario_(loadScenarioParam(private_nh)),
      costmap_(nh, scenario_.road, loadVehicleParam(private_nh), scenario_.grid_resolution_m,
               world::egoLaneDirection(scenario_),
               nav::costmapSettings(loadPerceptionParam(private_nh)), tf_buffer_),
      server_(
          nh, "compute_path_to_pose",
          [this](const prompts_to_pavement::ComputePathToPoseGoalConstPtr& goal) { onGoal(goal); },
          false) {
  // The planner of ~navigation (config/navigation.yaml), as in process.
  const planning::PlannerSettings settings = loadNavigationParam(private_nh).planner;
  private_nh.param("state_wait_s", state_wait_s_, state_wait_s_);
  planner_ = std::make_unique<planning::Planner>(settings, &scenario_.road);

  costmap_pub_ = private_nh.advertise<nav_msgs::OccupancyGrid>("costmap", 1, /*latch=*/true);
  costmap_timer_ = nh_.createTimer(ros::Duration(1.0), &PlannerServer::publishCostmap, this);
  server_.start();
  ROS_INFO("planner_server: road of '%s', planning budget %.0f ms", scenario_.name.c_str(),
           settings.time_budget_ms);
}

void PlannerServer::onGoal(const prompts_to_pavement::ComputePathToPoseGoalConstPtr& goal) {
  prompts_to_pavement::ComputePathToPoseResult result;
  std::optional<geometry::Pose2D> start;
  if (goal->use_start) {
    start = fromPoseMsg(goal->start.pose);
  } else {
    start = lookupPose(tf_buffer_, kBaseFrame, ros::Time(0), ros::Duration(1.0));
  }
  if (!start) {
    result.error_code = 1;
    result.error_msg = "compute_path_to_pose: the car's pose (tf map -> base_link) is unknown";
    server_.setAborted(result, result.error_msg);
    return;
  }
  // The clear the goal names may still be on its way, or lost: it counts all the same.
  if (!goal->cleared_at.isZero()) costmap_.clearUpTo(goal->cleared_at);
  if (!goal->state_stamp.isZero() &&
      !awaitWall([&] { return costmap_.hasScansUpTo(goal->state_stamp); }, state_wait_s_)) {
    ROS_WARN(
        "planner_server: planning without every /scan up to %.3f s, the state the goal names: "
        "not in after %.1f s of wall time",
        goal->state_stamp.toSec(), state_wait_s_);
  }
  const geometry::Pose2D target = fromPoseMsg(goal->goal.pose);
  // The navigator sets the lane policy parameter before it asks for a path under that policy;
  // the latched /lane_policy message may still be on its way (a ChangeLane right after its
  // SetLanePolicy), so the parameter decides.
  std::string policy_name;
  const auto policy = nh_.getParam(kLanePolicyParam, policy_name)
                          ? planning::parseLanePolicy(policy_name)
                          : std::nullopt;
  const planning::PlanResult plan = costmap_.withCostmap([&](planning::Costmap& costmap) {
    if (policy) costmap.setLanePolicy(*policy);
    return planner_->plan(*start, target, costmap);
  });
  if (!plan.ok()) {
    result.error_code = errorCodeOf(plan.failure().kind);
    result.error_msg = plan.failure().message;
    ROS_WARN_THROTTLE(1.0, "planner_server: %s", result.error_msg.c_str());
    server_.setAborted(result, result.error_msg);
    return;
  }
  result.path = toPathMsg(plan.path(), ros::Time::now());
  server_.setSucceeded(result);
}

void PlannerServer::publishCostmap(const ros::TimerEvent&) {
  if (costmap_pub_.getNumSubscribers() == 0) return;
  costmap_pub_.publish(costmap_.withCostmap([](const planning::Costmap& costmap) {
    return toOccupancyGridMsg(costmap, ros::Time::now());
  }));
}

}  // namespace p2p::ros_nodes
