// The navigation leaves against a scripted Services: port parsing, statuses, and that a
// halted asynchronous leaf cancels its motion.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "fake_services.hpp"
#include "package_files.hpp"
#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/bt/node.hpp"
#include "prompts_to_pavement/bt/validator.hpp"
#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/nav/port_types.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"

namespace p2p::nav {
namespace {

using bt::NodeStatus;
using testing::FakeServices;

class LeafTest : public ::testing::Test {
 protected:
  LeafTest() : services_(std::make_shared<FakeServices>()) { registerNodes(factory_, services_); }

  /// Builds a one-tree document around `body`.
  bt::Tree build(const std::string& body) {
    auto blackboard = bt::Blackboard::create();
    blackboard_ = blackboard;
    auto tree = factory_.createTreeFromText(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>",
        blackboard);
    EXPECT_TRUE(tree.ok()) << tree.errorText();
    return std::move(tree).value();
  }

  std::string lastFailure() const {
    return blackboard_->get<std::string>(kLastFailureKey).valueOr("");
  }

  static Path straightPath(double length_m) {
    Path path;
    for (double x = 0.0; x <= length_m; x += 1.0) path.poses.push_back({x, 0.0, 0.0});
    return path;
  }

  bt::BehaviorTreeFactory factory_;
  std::shared_ptr<FakeServices> services_;
  bt::Blackboard::Ptr blackboard_;
};

TEST_F(LeafTest, ComputePathToPoseWritesThePathAndPassesThePlannerId) {
  services_->plan_result.path = straightPath(5.0);
  auto tree = build(R"(<ComputePathToPose goal="12;-1.75;0" path="{p}" planner_id="GridBased"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  ASSERT_EQ(services_->planned_goals.size(), 1u);
  EXPECT_DOUBLE_EQ(services_->planned_goals[0].x, 12.0);
  EXPECT_DOUBLE_EQ(services_->planned_goals[0].y, -1.75);
  EXPECT_EQ(services_->planner_ids[0], "GridBased");
  auto path = blackboard_->get<Path>("p");
  ASSERT_TRUE(path.ok()) << path.error();
  EXPECT_EQ(path->poses.size(), 6u);
}

TEST_F(LeafTest, ComputePathToPoseFailsWithTheTypedError) {
  services_->plan_result.error = PlanError::goal_off_drivable_area;
  services_->plan_result.message = "goal (12, 1.75) lies in the oncoming lane under keep_lane";
  auto tree = build(R"(<ComputePathToPose goal="12;1.75;0" path="{p}" error_code_id="{code}"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(blackboard_->get<int>("code").valueOr(-1), 3);
  EXPECT_EQ(lastFailure(),
            "Main/ComputePathToPose: goal_off_drivable_area: goal (12, 1.75) lies in the "
            "oncoming lane under keep_lane");
}

TEST_F(LeafTest, ComputePathToPoseRejectsAMalformedGoal) {
  auto tree = build(R"(<ComputePathToPose goal="{g}" path="{p}"/>)");
  blackboard_->set<std::string>("g", "12;oops");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_TRUE(services_->planned_goals.empty());
  EXPECT_NE(lastFailure().find("goal"), std::string::npos) << lastFailure();
}

TEST_F(LeafTest, FollowPathRunsUntilTheMotionSucceeds) {
  auto tree = build(R"(<FollowPath path="{path}"/>)");
  blackboard_->set<Path>("path", straightPath(10.0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->followed_paths.size(), 1u);
  EXPECT_EQ(services_->controller_ids[0], "FollowPath");
  services_->finishMotion(MotionStatus::succeeded);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(LeafTest, FollowPathSendsANewPathAsANewGoal) {
  auto tree = build(R"(<FollowPath path="{path}"/>)");
  blackboard_->set<Path>("path", straightPath(10.0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  blackboard_->set<Path>("path", straightPath(20.0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->followed_paths.size(), 2u);
  EXPECT_EQ(services_->followed_paths[1].poses.size(), 21u);
  EXPECT_EQ(services_->motionState(1).status, MotionStatus::preempted);
}

TEST_F(LeafTest, FollowPathFailsWhenBlocked) {
  auto tree = build(R"(<FollowPath path="{path}"/>)");
  blackboard_->set<Path>("path", straightPath(10.0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  services_->finishMotion(MotionStatus::blocked, "obstacle 1.2 m ahead");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(lastFailure(), "Main/FollowPath: blocked (obstacle 1.2 m ahead)");
}

TEST_F(LeafTest, FollowPathFailsOnAnEmptyPathWithoutMoving) {
  auto tree = build(R"(<FollowPath path="{path}"/>)");
  blackboard_->set<Path>("path", Path{});
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_TRUE(services_->followed_paths.empty());
  EXPECT_EQ(lastFailure(), "Main/FollowPath: the path is empty");
}

TEST_F(LeafTest, HaltingARunningFollowPathCancelsItsMotion) {
  auto tree = build(R"(<FollowPath path="{path}"/>)");
  blackboard_->set<Path>("path", straightPath(10.0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  ASSERT_EQ(services_->cancelled.size(), 1u);
  EXPECT_EQ(services_->cancelled[0], services_->current_motion);
  EXPECT_EQ(services_->currentStatus(), MotionStatus::cancelled);
}

TEST_F(LeafTest, BackUpDrivesBackwardsWithItsPorts) {
  auto tree = build(R"(<BackUp backup_dist="1.5" backup_speed="0.4" time_allowance="6"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->drive_requests.size(), 1u);
  EXPECT_DOUBLE_EQ(services_->drive_requests[0].distance_m, 1.5);
  EXPECT_DOUBLE_EQ(services_->drive_requests[0].speed_m_s, -0.4);
  EXPECT_DOUBLE_EQ(services_->drive_requests[0].time_allowance_s, 6.0);
  services_->finishMotion(MotionStatus::succeeded);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(LeafTest, DriveOnHeadingUsesDefaultsAndFailsWhenBlocked) {
  auto tree = build(R"(<DriveOnHeading dist_to_travel="30"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->drive_requests.size(), 1u);
  EXPECT_DOUBLE_EQ(services_->drive_requests[0].distance_m, 30.0);
  EXPECT_DOUBLE_EQ(services_->drive_requests[0].speed_m_s, 1.0);
  EXPECT_DOUBLE_EQ(services_->drive_requests[0].time_allowance_s, 20.0);
  services_->finishMotion(MotionStatus::blocked, "obstacle ahead");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(LeafTest, DriveOnHeadingRejectsASpeedOutOfRangeFromTheBlackboard) {
  auto tree = build(R"(<DriveOnHeading dist_to_travel="5" speed="{v}"/>)");
  blackboard_->set<double>("v", 40.0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_TRUE(services_->drive_requests.empty());
}

TEST_F(LeafTest, WaitHaltedCancelsAndADifferentMotionIsNotCancelled) {
  auto tree = build(R"(<Wait wait_duration="3.5"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->wait_durations.size(), 1u);
  EXPECT_DOUBLE_EQ(services_->wait_durations[0], 3.5);
  const MotionId wait_id = services_->current_motion;
  tree.haltTree();
  EXPECT_EQ(services_->cancelled, std::vector<MotionId>{wait_id});
  EXPECT_EQ(services_->motionState(wait_id).status, MotionStatus::cancelled);
}

TEST_F(LeafTest, StopSucceedsOnceTheCarStandsStill) {
  services_->current_velocity.speed_m_s = 3.0;
  auto tree = build(R"(<Stop/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->stop_count, 1);
  services_->current_velocity.speed_m_s = 0.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(services_->stop_count, 1);
}

TEST_F(LeafTest, ClearEntireCostmapClearsTheCostmapItsNav2ServiceNameNames) {
  auto local =
      build(R"(<ClearEntireCostmap service_name="local_costmap/clear_entirely_local_costmap"/>)");
  EXPECT_EQ(local.tickOnce(), NodeStatus::SUCCESS);
  auto global =
      build(R"(<ClearEntireCostmap service_name="global_costmap/clear_entirely_global_costmap"/>)");
  EXPECT_EQ(global.tickOnce(), NodeStatus::SUCCESS);
  auto both = build(R"(<ClearEntireCostmap/>)");
  EXPECT_EQ(both.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(services_->local_clear_count, 1);
  EXPECT_EQ(services_->global_clear_count, 1);
  EXPECT_EQ(services_->clear_count, 1);
}

TEST_F(LeafTest, GoalReachedComparesTheDistanceWithTheTolerance) {
  services_->current_pose = {119.5, -1.75, 0.0};
  auto near = build(R"(<GoalReached goal="120;-1.75;0" goal_tolerance="1.0"/>)");
  EXPECT_EQ(near.tickOnce(), NodeStatus::SUCCESS);
  auto tight = build(R"(<GoalReached goal="120;-1.75;0" goal_tolerance="0.2"/>)");
  EXPECT_EQ(tight.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(LeafTest, GoalUpdatedSucceedsOnlyAfterTheGoalChanged) {
  auto tree = build(R"(<GoalUpdated goal="{goal}"/>)");
  blackboard_->set<Pose2D>("goal", Pose2D{120.0, -1.75, 0.0});
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  blackboard_->set<Pose2D>("goal", Pose2D{150.0, -1.75, 0.0});
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(LeafTest, IsStuckAfterTheCarStoodStillForTheDuration) {
  auto tree = build(R"(<IsStuck min_speed="0.1" duration="2.0"/>)");
  services_->current_velocity.speed_m_s = 0.0;
  for (double t = 0.0; t < 1.95; t += 0.1) {
    services_->time_s = t;
    EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE) << "t = " << t;
  }
  services_->time_s = 2.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  services_->current_velocity.speed_m_s = 1.0;
  services_->time_s = 2.1;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(LeafTest, IsPathValidAsksTheCostmap) {
  auto tree = build(R"(<IsPathValid path="{path}"/>)");
  blackboard_->set<Path>("path", straightPath(3.0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  services_->path_valid = false;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(services_->validated_paths.size(), 2u);
}

TEST_F(LeafTest, IsObstacleAheadPassesTheDistance) {
  services_->obstacle_distance_m = 12.0;
  auto near = build(R"(<IsObstacleAhead distance="10"/>)");
  EXPECT_EQ(near.tickOnce(), NodeStatus::FAILURE);
  auto far = build(R"(<IsObstacleAhead distance="15"/>)");
  EXPECT_EQ(far.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(services_->obstacle_queries, (std::vector<double>{10.0, 15.0}));
}

TEST_F(LeafTest, IsLaneClearResolvesTheLaneAndPassesTheStretch) {
  services_->lane_names = {{"left", "oncoming"}, {"oncoming", "oncoming"}};
  services_->lane_clear = {{"oncoming", {true, ""}}};
  auto tree = build(
      R"(<IsLaneClear lane="left" distance_ahead="45" distance_behind="5" time_needed="9"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  ASSERT_EQ(services_->lane_clear_queries.size(), 1u);
  EXPECT_EQ(services_->lane_clear_queries[0].lane, "oncoming");
  EXPECT_DOUBLE_EQ(services_->lane_clear_queries[0].a, 45.0);
  EXPECT_DOUBLE_EQ(services_->lane_clear_queries[0].b, 5.0);
  EXPECT_DOUBLE_EQ(services_->lane_clear_queries[0].c, 9.0);
  services_->lane_clear["oncoming"] = {false, "lane 'oncoming' is not clear: track 2 ..."};
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(lastFailure(), "Main/IsLaneClear: lane 'oncoming' is not clear: track 2 ...");
}

TEST_F(LeafTest, IsLaneClearAsAReactiveSequenceGuardStopsTheDriveWhenTrafficAppears) {
  services_->lane_names = {{"oncoming", "oncoming"}};
  services_->lane_clear = {{"oncoming", {true, ""}}};
  auto tree = build(R"(<ReactiveSequence>
        <IsLaneClear lane="oncoming" distance_ahead="60" time_needed="8"/>
        <DriveOnHeading dist_to_travel="30" speed="4"/>
      </ReactiveSequence>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  const MotionId drive = services_->current_motion;
  EXPECT_EQ(services_->drive_requests.size(), 1u) << "the running drive is not restarted";
  services_->lane_clear["oncoming"] = {false, "lane 'oncoming' is not clear: track 3 ..."};
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(services_->cancelled, std::vector<MotionId>{drive});
  EXPECT_EQ(services_->motionState(drive).status, MotionStatus::cancelled);
  EXPECT_EQ(lastFailure(),
            "Main/ReactiveSequence/IsLaneClear: lane 'oncoming' is not clear: track 3 ...");
}

TEST_F(LeafTest, IsLaneClearNeedsTheDistanceAtTheCruiseSpeedOrTheSpeedLimitByDefault) {
  services_->lane_names = {{"oncoming", "oncoming"}};
  services_->lane_clear = {{"oncoming", {true, ""}}};
  auto tree = build(R"(<IsLaneClear lane="oncoming" distance_ahead="60"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  services_->speed_limit = 4.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  ASSERT_EQ(services_->lane_clear_queries.size(), 2u);
  EXPECT_DOUBLE_EQ(services_->lane_clear_queries[0].c, 60.0 / 8.0);
  EXPECT_DOUBLE_EQ(services_->lane_clear_queries[1].c, 60.0 / 4.0);
  EXPECT_DOUBLE_EQ(services_->lane_clear_queries[1].b, 10.0);
}

TEST_F(LeafTest, IsLaneClearFailsWithAReasonForAnUnknownLane) {
  auto tree = build(R"(<IsLaneClear lane="bus_lane"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(lastFailure(), "Main/IsLaneClear: there is no lane 'bus_lane' beside the car");
}

TEST_F(LeafTest, SetLanePolicyParsesTheEnum) {
  auto tree = build(R"(<SetLanePolicy policy="allow_oncoming"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(services_->lane_policy, LanePolicy::allow_oncoming);
}

TEST_F(LeafTest, SetLanePolicyRejectsAnUnknownPolicyAtLoadTime) {
  auto tree = factory_.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><SetLanePolicy policy="drive_anywhere"/></BehaviorTree></root>)");
  ASSERT_FALSE(tree.ok());
  EXPECT_NE(tree.errorText().find("keep_lane"), std::string::npos) << tree.errorText();
}

TEST_F(LeafTest, ChangeLanePlansToThePoseInTheTargetLaneAndFollowsIt) {
  services_->lane_names = {{"oncoming", "oncoming"}};
  services_->lane_y = {{"oncoming", 1.75}};
  services_->current_pose = {40.0, -1.75, 0.0};
  services_->plan_result.path = straightPath(20.0);
  auto tree = build(R"(<ChangeLane lane="oncoming" distance="20"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->planned_goals.size(), 1u);
  EXPECT_DOUBLE_EQ(services_->planned_goals[0].x, 60.0);
  EXPECT_DOUBLE_EQ(services_->planned_goals[0].y, 1.75);
  EXPECT_EQ(services_->followed_paths.size(), 1u);
  services_->finishMotion(MotionStatus::succeeded);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(LeafTest, ChangeLaneFailsWhenThePolicyForbidsTheLane) {
  services_->lane_names = {{"oncoming", "oncoming"}};
  services_->plan_result.error = PlanError::goal_off_drivable_area;
  services_->plan_result.message = "goal off the drivable area";
  auto tree = build(R"(<ChangeLane lane="oncoming"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_TRUE(services_->followed_paths.empty());
  EXPECT_NE(lastFailure().find("under keep_lane"), std::string::npos) << lastFailure();
}

class PassObstacleTest : public LeafTest {
 protected:
  void SetUp() override {
    services_->lane_names = {{"oncoming", "oncoming"}, {"left", "oncoming"}, {"ego", "ego"}};
    services_->lane_y = {{"ego", -1.75}, {"oncoming", 1.75}};
    services_->current_pose = {40.0, -1.75, 0.0};
    services_->current_lane = LaneInfo{"ego", false, 0.0, 0.0};
    services_->plan_result.path = straightPath(40.0);
  }
};

TEST_F(PassObstacleTest, PlansToTheOwnLaneBeyondTheBlockageAndMovesTheReturnPointAsMoreIsSeen) {
  // Only the truck's rear face is seen, 10 m ahead: 12 m are assumed. The pass aims at the
  // oncoming lane 2 m beyond that; the return point lies 20 m beyond it.
  services_->blockages = {{"ego", {"ego", 10.0, 10.0}}};
  auto tree = build(R"(<PassObstacle lane="oncoming"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->planned_goals.size(), 1u);
  EXPECT_DOUBLE_EQ(services_->planned_goals[0].x, 64.0);
  EXPECT_DOUBLE_EQ(services_->planned_goals[0].y, 1.75);
  ASSERT_FALSE(services_->lane_blockage_queries.empty());
  EXPECT_EQ(services_->lane_blockage_queries[0].lane, "ego") << "the own lane, from the car";
  EXPECT_DOUBLE_EQ(services_->lane_blockage_queries[0].a, 0.0);
  EXPECT_DOUBLE_EQ(services_->lane_blockage_queries[0].b, 60.0) << "look_ahead";
  EXPECT_EQ(services_->followed_paths.size(), 1u);

  // Beside the truck in the oncoming lane, its far end shows 15 m ahead: the aim moves to
  // 17 m ahead, the return point to 35 m, and the pass is replanned at once.
  services_->current_pose = {50.0, 1.75, 0.0};
  services_->current_lane = LaneInfo{"oncoming", true, 0.0, geometry::kPi};
  services_->blockages = {{"ego", {"ego", -5.0, 15.0}}};
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->planned_goals.size(), 2u);
  EXPECT_DOUBLE_EQ(services_->planned_goals[1].x, 67.0);
  EXPECT_DOUBLE_EQ(services_->planned_goals[1].y, 1.75);
  EXPECT_EQ(services_->followed_paths.size(), 2u);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->planned_goals.size(), 2u) << "no replan within the second";
  services_->time_s = 1.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->planned_goals.size(), 3u) << "replanned after a second";

  // Back in the own lane, 5 m before the return point: done, the motion still running.
  services_->current_pose = {80.0, -1.6, 0.0};
  services_->current_lane = LaneInfo{"ego", false, 0.15, 0.0};
  services_->blockages.clear();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(services_->currentStatus(), MotionStatus::running);
  EXPECT_TRUE(services_->wait_durations.empty());
}

TEST_F(PassObstacleTest, WaitsInItsLaneUntilThePassLaneIsClear) {
  services_->blockages = {{"ego", {"ego", 10.0, 10.0}}, {"oncoming", {"oncoming", 30.0, 34.0}}};
  auto tree = build(R"(<PassObstacle lane="left"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->wait_durations, std::vector<double>{60.0});
  EXPECT_TRUE(services_->planned_goals.empty());
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(services_->planned_goals.empty());
  services_->blockages.erase("oncoming");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(services_->planned_goals.empty()) << "it looks again once a second";
  services_->time_s = 1.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->planned_goals.size(), 1u);
  EXPECT_EQ(services_->followed_paths.size(), 1u);
}

TEST_F(PassObstacleTest, WaitsAndReplansWhileNoPathLeadsAround) {
  services_->blockages = {{"ego", {"ego", 10.0, 10.0}}};
  services_->plan_result.error = PlanError::no_path_within_budget;
  services_->plan_result.message = "the space free around the start does not reach the goal";
  auto tree = build(R"(<PassObstacle lane="oncoming" wait_timeout="20"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->wait_durations, std::vector<double>{20.0});
  // Each attempt tries the pass lane's centre beside the blockage, then points 0.2 m further
  // out, as far as the car's side may be over the line (0.4 m) on the other side: 0.8 m.
  ASSERT_EQ(services_->planned_goals.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(services_->planned_goals[i].x, 64.0) << i;
    EXPECT_NEAR(services_->planned_goals[i].y, 1.75 + 0.2 * static_cast<double>(i), 1e-9) << i;
  }
  services_->time_s = 1.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->planned_goals.size(), 10u)
      << "it tries the same points again a second later";
  EXPECT_TRUE(services_->followed_paths.empty());
  services_->plan_result.error = PlanError::none;
  services_->time_s = 2.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->planned_goals.size(), 11u);
  EXPECT_DOUBLE_EQ(services_->planned_goals.back().y, 1.75) << "the centre, where a path leads";
  EXPECT_EQ(services_->followed_paths.size(), 1u);
}

TEST_F(PassObstacleTest, LooksPastTheBlockageBeforeItGoesBesideIt) {
  services_->blockages = {{"ego", {"ego", 10.0, 10.0}}};
  services_->seen_free_m = 20.0;  // the truck hides the oncoming lane beyond 20 m
  auto tree = build(R"(<PassObstacle lane="oncoming" unseen_speed="10"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->followed_paths.size(), 1u) << "moving out to look is allowed";
  // Half-way out the car goes on; 0.15 m inside its lane's edge it stops to look.
  services_->current_pose = {40.0, -0.75, 0.0};
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(services_->wait_durations.empty());
  // 1.35 m out at 2 m/s, heading out at 0.3 rad: braking, it would drift 0.3 m further.
  services_->current_pose = {40.0, -0.4, 0.3};
  services_->current_velocity = {2.0, 0.0};
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->wait_durations.size(), 1u);
  services_->current_pose = {40.0, -0.1, 0.0};
  services_->current_velocity = {};
  services_->time_s = 1.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->followed_paths.size(), 1u);
  // Seeing 60 m, what it backs out of in 6 s at 10 m/s, it replans from there and goes on.
  services_->seen_free_m = 60.0;
  services_->time_s = 2.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->followed_paths.size(), 2u);
  EXPECT_EQ(services_->planned_goals.size(), 2u);
  // Just before the truck, the return point 37 m ahead: 12.25 s of pass, in which unseen
  // traffic at 10 m/s comes 122.5 m, so 159.5 m must be seen.
  services_->blockages = {{"ego", {"ego", 4.5, 4.5}}};
  services_->current_pose = {45.0, 1.0, 0.0};
  services_->seen_free_m = 159.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->wait_durations.size(), 2u);
  services_->seen_free_m = 160.0;
  services_->time_s = 3.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->followed_paths.size(), 3u);
}

TEST_F(PassObstacleTest, FailsWithWhatItCouldNotSeeWhenTheViewStaysShort) {
  services_->blockages = {{"ego", {"ego", 10.0, 10.0}}};
  services_->seen_free_m = 43.0;
  services_->current_pose = {40.0, -0.1, 0.0};
  auto tree = build(R"(<PassObstacle lane="oncoming" wait_timeout="5"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  services_->finishMotion(MotionStatus::succeeded, "waited");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_NE(lastFailure().find("still waiting after 5 s: lane oncoming is seen free only 43 m "
                               "ahead; the pass needs 177 m, as far as traffic at 10 m/s comes "
                               "in the 14 s of the pass"),
            std::string::npos)
      << lastFailure();
}

TEST_F(PassObstacleTest, BacksIntoItsLaneWhenTrafficComesBeforeItHasLeftIt) {
  services_->blockages = {{"ego", {"ego", 10.0, 10.0}}};
  auto tree = build(R"(<PassObstacle lane="oncoming"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->followed_paths.size(), 1u);
  // Moving out, its side over the line, the car sees a car in the oncoming lane.
  services_->current_pose = {44.0, -0.75, 0.2};
  services_->blockages["oncoming"] = {"oncoming", 35.0, 39.0};
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_EQ(services_->followed_paths.size(), 2u);
  const Path& back = services_->followed_paths.back();
  ASSERT_GE(back.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(back.poses.front().x, 44.0);
  EXPECT_DOUBLE_EQ(back.poses.front().y, -0.75) << "from where the car is";
  EXPECT_DOUBLE_EQ(back.poses.back().x, 34.0) << "10 m back along the lane";
  EXPECT_DOUBLE_EQ(back.poses.back().y, -1.75) << "onto the lane's centre";
  EXPECT_DOUBLE_EQ(back.poses.back().yaw, 0.0);
  EXPECT_TRUE(services_->wait_durations.empty());
  // Back in its lane it waits there, with the reason.
  services_->current_pose = {34.0, -1.75, 0.0};
  services_->finishMotion(MotionStatus::succeeded);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->wait_durations.size(), 1u);
  services_->blockages.erase("oncoming");
  services_->time_s = 1.0;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->followed_paths.size(), 3u) << "the pass again, once the lane is clear";
}

TEST_F(PassObstacleTest, ReturnsBesideTheBlockageAreNotTraffic) {
  // A truck over the lane line shows in the pass lane too, over its own stretch.
  services_->blockages = {{"ego", {"ego", 10.0, 10.0}}, {"oncoming", {"oncoming", 10.5, 20.0}}};
  auto tree = build(R"(<PassObstacle lane="oncoming"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(services_->wait_durations.empty());
  EXPECT_EQ(services_->planned_goals.size(), 1u);
}

TEST_F(PassObstacleTest, FailsWithTheReasonWhenThePassLaneStaysBlocked) {
  services_->blockages = {{"ego", {"ego", 10.0, 10.0}}, {"oncoming", {"oncoming", 30.0, 34.0}}};
  auto tree = build(R"(<PassObstacle lane="oncoming" wait_timeout="5"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  services_->finishMotion(MotionStatus::succeeded, "waited");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_NE(
      lastFailure().find("still waiting after 5 s: lane oncoming is not clear: something 30 m "
                         "ahead, within the 42 m of the pass"),
      std::string::npos)
      << lastFailure();
  EXPECT_TRUE(services_->planned_goals.empty());
}

TEST_F(PassObstacleTest, FailsWhenNothingBlocksTheLaneOrTheCarIsOutOfIt) {
  auto tree = build(R"(<PassObstacle lane="oncoming" look_ahead="40"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_NE(lastFailure().find("nothing blocks lane ego within 40 m ahead"), std::string::npos)
      << lastFailure();
  services_->current_lane = LaneInfo{"oncoming", true, 0.0, geometry::kPi};
  services_->blockages = {{"ego", {"ego", 10.0, 10.0}}};
  auto from_oncoming = build(R"(<PassObstacle lane="left"/>)");
  EXPECT_EQ(from_oncoming.tickOnce(), NodeStatus::FAILURE);
  EXPECT_NE(lastFailure().find("the car is in the oncoming lane oncoming"), std::string::npos)
      << lastFailure();
  EXPECT_TRUE(services_->followed_paths.empty());
}

TEST_F(LeafTest, PullOverAllowsTheShoulderAndStopsThere) {
  services_->lane_y = {{"shoulder", -2.95}};
  services_->plan_result.path = straightPath(20.0);
  auto tree = build(R"(<PullOver distance="20"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->lane_policy, LanePolicy::allow_shoulder);
  ASSERT_EQ(services_->planned_goals.size(), 1u);
  EXPECT_DOUBLE_EQ(services_->planned_goals[0].y, -2.95);
  tree.haltTree();
  EXPECT_EQ(services_->currentStatus(), MotionStatus::cancelled);
}

TEST_F(LeafTest, SetSpeedLimitSetsAndZeroRemovesTheCap) {
  auto cap = build(R"(<SetSpeedLimit speed="4.5"/>)");
  EXPECT_EQ(cap.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(services_->speed_limit, std::optional<double>(4.5));
  auto uncap = build(R"(<SetSpeedLimit speed="0"/>)");
  EXPECT_EQ(uncap.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_FALSE(services_->speed_limit.has_value());
}

TEST_F(LeafTest, RequestOperatorRaisesTheFlagAndHolds) {
  auto tree = build(R"(<RequestOperator message="fire truck blocks the lane"/>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_TRUE(services_->operator_request.has_value());
  EXPECT_EQ(services_->operator_request->message, "fire truck blocks the lane");
  EXPECT_EQ(services_->stop_count, 1);
}

TEST_F(LeafTest, EveryLeafIsRegisteredWithADescription) {
  for (const char* id :
       {"ComputePathToPose", "FollowPath", "Wait", "BackUp", "DriveOnHeading", "ClearEntireCostmap",
        "Stop", "GoalReached", "GoalUpdated", "IsStuck", "IsPathValid", "IsObstacleAhead",
        "IsLaneClear", "SetLanePolicy", "ChangeLane", "PassObstacle", "SetSpeedLimit", "PullOver",
        "RequestOperator"}) {
    const bt::NodeManifest* manifest = factory_.manifest(id);
    ASSERT_NE(manifest, nullptr) << id;
    EXPECT_FALSE(manifest->description.empty()) << id;
    for (const bt::PortInfo& port : manifest->ports) {
      EXPECT_FALSE(port.description().empty()) << id << "." << port.name();
    }
  }
}

TEST_F(LeafTest, TheBaselineTreeAndThePatchValidate) {
  for (const char* path : {"trees/navigate_to_pose_w_replanning_and_recovery.xml",
                           "test/trees/patch_pass_fire_truck.xml"}) {
    const std::string xml = testing::readPackageFile(path);
    ASSERT_FALSE(xml.empty()) << path;
    EXPECT_EQ(bt::toString(bt::validate(factory_, xml)), "") << path;
  }
}

TEST_F(LeafTest, TheBaselineRunsThePatchSlotFirstAndKeepsToItsLane) {
  auto blackboard = bt::Blackboard::create();
  blackboard->set<Pose2D>("goal", Pose2D{120.0, -1.75, 0.0});
  services_->plan_result.path = straightPath(10.0);
  services_->lane_policy = LanePolicy::allow_oncoming;
  auto tree = factory_.createTreeFromText(
      testing::readPackageFile("trees/navigate_to_pose_w_replanning_and_recovery.xml"), blackboard);
  ASSERT_TRUE(tree.ok()) << tree.errorText();
  EXPECT_EQ(tree->tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(services_->lane_policy, LanePolicy::keep_lane);
  ASSERT_EQ(services_->planned_goals.size(), 1u);
  EXPECT_DOUBLE_EQ(services_->planned_goals[0].x, 120.0);
  EXPECT_EQ(services_->followed_paths.size(), 1u);
  services_->finishMotion(MotionStatus::succeeded);
  EXPECT_EQ(tree->tickOnce(), NodeStatus::SUCCESS);
}

TEST(PosePorts, PoseTextRoundTrips) {
  auto pose = bt::convertFromString<Pose2D>("1.5;-2;0.25");
  ASSERT_TRUE(pose);
  EXPECT_EQ(bt::convertToString(*pose), "1.5;-2;0.25");
  EXPECT_FALSE(bt::convertFromString<Pose2D>("1;2"));
  EXPECT_FALSE(bt::convertFromString<Pose2D>("1;2;3;4"));
  EXPECT_EQ(bt::convertFromString<Pose2D>("a;b;c").error(),
            "'a;b;c' is not a pose; write three numbers as \"x;y;yaw\"");
  EXPECT_EQ(bt::typeInfo<Pose2D>().name, "Pose2D");
}

}  // namespace
}  // namespace p2p::nav
