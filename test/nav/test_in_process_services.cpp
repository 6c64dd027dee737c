// InProcessServices over the simulator: perception from LiDAR, lane lookups, the straight
// drives and waits, and motion bookkeeping.
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "../planning/two_lane_road.hpp"
#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/nav/in_process_services.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::nav {
namespace {

world::Scenario loadScenario(const std::string& name) {
  auto scenario =
      world::loadScenario(std::string(P2P_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  return scenario.value();
}

/// Steps until `id` ends or `limit_s` of sim time passed.
MotionStatus runUntilFinished(InProcessServices& services, MotionId id, double limit_s) {
  const double end = services.now() + limit_s;
  while (services.motionState(id).status == MotionStatus::running && services.now() < end) {
    services.step(0.1);
  }
  return services.motionState(id).status;
}

TEST(InProcessServices, SeesTheFireTruckAheadInTheEgoLaneOnly) {
  InProcessServices services(loadScenario("fire_truck_blockage"));
  services.step(0.2);
  // Front bumper at 13.8 m, truck's rear at 55 m: 41.2 m ahead.
  EXPECT_TRUE(services.isObstacleAhead(45.0));
  EXPECT_FALSE(services.isObstacleAhead(35.0));
  EXPECT_FALSE(services.isLaneClear("ego", 50.0, 5.0, 0.0)->clear);
  EXPECT_TRUE(services.isLaneClear("oncoming", 50.0, 5.0, 0.0)->clear);
  EXPECT_EQ(services.isLaneClear("bus_lane", 50.0, 5.0, 0.0), std::nullopt);
}

TEST(InProcessServices, SeesOncomingTrafficInTheOncomingLane) {
  InProcessServices services(loadScenario("fire_truck_blockage"));
  // The oncoming car starts at x = 150 at 8 m/s: at t = 14 s its front is 26 m ahead of
  // the car's rear axle (x = 10), inside the LiDAR's range.
  services.step(14.0);
  EXPECT_FALSE(services.isLaneClear("oncoming", 50.0, 5.0, 0.0)->clear);
  EXPECT_TRUE(services.isLaneClear("oncoming", 20.0, 5.0, 0.0)->clear);
  // ... but tracked at 8 m/s it enters the nearer 20 m within a second.
  EXPECT_FALSE(services.isLaneClear("oncoming", 20.0, 5.0, 1.0)->clear);
  const std::vector<perception::Track> tracks = services.tracks();
  ASSERT_EQ(tracks.size(), 2u) << "the fire truck and the oncoming car";
  EXPECT_LT(tracks[0].speed(), 0.2);
  EXPECT_EQ(tracks[0].lane, "ego");
  EXPECT_NEAR(tracks[1].station_rate_m_s, -8.0, 0.5);
  EXPECT_EQ(tracks[1].lane, "oncoming");
}

// A truck in the ego lane and a pedestrian standing in the oncoming lane beyond it, who walks
// on at t = 2 s.
world::Scenario pedestrianBeyondATruck() {
  auto scenario = world::parseScenario(R"(name: shadow
road:
  centerline: [[0, 0], [200, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 150, y: -1.75, yaw: 0}
obstacles:
  - {type: truck, x: 50, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}
  - {type: pedestrian, length: 0.5, width: 0.6, height: 1.75,
     path: [[60, 1.5, 0], [60, 1.5, 2], [75, -1.75, 6]]}
expect: {baseline: success, agentic: success}
time_limit: 60
)",
                                       "shadow");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  return scenario.value();
}

/// Obstacle cells of `costmap` on the road (not its edges, which beams keep hitting) more than
/// 0.4 m outside the truck of pedestrianBeyondATruck.
int marksBesideTheTruck(const planning::Costmap& costmap) {
  const planning::GridGeometry& grid = costmap.geometry();
  int marks = 0;
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const double x = grid.centerX(ix);
      const double y = grid.centerY(iy);
      const bool on_truck = std::abs(x - 50.0) <= 5.4 && std::abs(y + 1.75) <= 1.65;
      if (costmap.isObstacle(x, y) && !on_truck && std::abs(y) < 4.0) ++marks;
    }
  }
  return marks;
}

TEST(InProcessServices, MarksLeftInALidarShadowDecayWhileTheVisibleObstacleStays) {
  InProcessServices decaying(pedestrianBeyondATruck());
  InProcessSettings keeping_settings;
  keeping_settings.perception.obstacle_decay_s = 0.0;
  InProcessServices keeping(pedestrianBeyondATruck(), keeping_settings);
  decaying.step(1.0);
  keeping.step(1.0);
  EXPECT_GT(marksBesideTheTruck(decaying.localCostmap()), 0) << "the pedestrian, in view";
  // Right behind the truck, everything beyond it lies in its shadow: no beam clears the
  // cells where the pedestrian stood.
  for (InProcessServices* services : {&decaying, &keeping}) {
    sim::VehicleState behind_the_truck = services->simulation().vehicle();
    behind_the_truck.pose = {40.0, -1.75, 0.0};
    services->simulation().setVehicleState(behind_the_truck);
    services->step(9.0);
  }
  EXPECT_GT(marksBesideTheTruck(keeping.localCostmap()), 0) << "stale without decay";
  EXPECT_EQ(marksBesideTheTruck(decaying.localCostmap()), 0);
  EXPECT_EQ(marksBesideTheTruck(decaying.globalCostmap()), 0);
  EXPECT_TRUE(decaying.localCostmap().isObstacle(45.0, -1.75)) << "the truck's rear, in view";
}

TEST(InProcessServices, ClearingOneCostmapLeavesTheOtherAndBothTakeEveryScanAfter) {
  // The keeping settings hold the pedestrian's marks, which only a clear removes.
  InProcessSettings settings;
  settings.perception.obstacle_decay_s = 0.0;
  InProcessServices services(pedestrianBeyondATruck(), settings);
  services.step(1.0);
  sim::VehicleState behind_the_truck = services.simulation().vehicle();
  behind_the_truck.pose = {40.0, -1.75, 0.0};
  services.simulation().setVehicleState(behind_the_truck);
  services.step(3.0);
  const int marks = marksBesideTheTruck(services.localCostmap());
  ASSERT_GT(marks, 0) << "the pedestrian's marks, in the truck's shadow";
  EXPECT_EQ(marksBesideTheTruck(services.globalCostmap()), marks);

  services.clearGlobalCostmap();
  EXPECT_EQ(marksBesideTheTruck(services.globalCostmap()), 0);
  EXPECT_EQ(marksBesideTheTruck(services.localCostmap()), marks);
  EXPECT_FALSE(services.globalCostmap().isObstacle(45.0, -1.75));
  EXPECT_TRUE(services.localCostmap().isObstacle(45.0, -1.75));
  services.step(0.2);
  EXPECT_TRUE(services.globalCostmap().isObstacle(45.0, -1.75)) << "the truck's rear, seen again";
  EXPECT_EQ(marksBesideTheTruck(services.globalCostmap()), 0) << "the shadow stays unseen";
  EXPECT_EQ(marksBesideTheTruck(services.localCostmap()), marks);

  services.setLanePolicy(planning::LanePolicy::allow_oncoming);
  EXPECT_EQ(services.globalCostmap().lanePolicy(), planning::LanePolicy::allow_oncoming);
  EXPECT_EQ(services.localCostmap().lanePolicy(), planning::LanePolicy::allow_oncoming);
  services.clearLocalCostmap();
  EXPECT_EQ(marksBesideTheTruck(services.localCostmap()), 0);
  EXPECT_TRUE(services.globalCostmap().isObstacle(45.0, -1.75));
  EXPECT_FALSE(services.localCostmap().isObstacle(45.0, -1.75));
  services.step(0.2);
  EXPECT_TRUE(services.localCostmap().isObstacle(45.0, -1.75));
}

TEST(InProcessServices,
     AGivenRoadCostmapDrivesAsTheOneItWouldMakeAndOneOfAnotherCellSizeIsRefused) {
  const world::Scenario scenario = loadScenario("fire_truck_blockage");
  InProcessSettings shared;
  shared.road_costmap = std::make_shared<const planning::Costmap>(roadCostmap(scenario, shared));
  InProcessServices made(scenario);
  InProcessServices given(scenario, shared);
  const Pose2D before_the_truck{45.0, -1.75, 0.0};
  for (InProcessServices* services : {&made, &given}) {
    services->setGoal(before_the_truck);
    services->step(0.2);
    const PlanResult plan = services->plan(before_the_truck, "");
    ASSERT_TRUE(plan.ok()) << plan.message;
    services->follow(plan.path, "FollowPath");
    services->step(8.0);
  }
  EXPECT_GT(made.pose().x, scenario.ego.x + 10.0) << "the car drove";
  EXPECT_EQ(given.pose().x, made.pose().x);
  EXPECT_EQ(given.pose().y, made.pose().y);
  EXPECT_EQ(given.pose().yaw, made.pose().yaw);

  world::Scenario finer = scenario;
  finer.grid_resolution_m = 0.1;
  try {
    InProcessServices refused(finer, shared);
    ADD_FAILURE() << "a road costmap of 0.2 m cells was taken for a scenario of 0.1 m cells";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("it was made for another scenario"), std::string::npos)
        << error.what();
  }
}

TEST(InProcessServices, IsLaneClearWaitsForACarAt80MetresOnlyWhenTheManoeuvreTakesLong) {
  auto scenario = world::parseScenario(R"(name: oncoming_at_80m
road:
  centerline: [[0, 0], [300, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 150, y: -1.75, yaw: 0}
obstacles:
  - {type: car, x: 100.25, y: 1.75, yaw: 3.14159265, length: 4.5, width: 1.8, height: 1.5,
     speed: 8}
expect: {baseline: success, agentic: success}
time_limit: 60
)",
                                       "oncoming_at_80m");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  auto services = std::make_shared<InProcessServices>(scenario.value());
  bt::BehaviorTreeFactory factory;
  registerNodes(factory, services);
  auto check = [&](const std::string& seconds) {
    auto blackboard = bt::Blackboard::create();
    auto tree = factory.createTreeFromText(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><IsLaneClear lane=\"oncoming\" "
        "distance_ahead=\"50\" time_needed=\"" +
            seconds + "\"/></BehaviorTree></root>",
        blackboard);
    EXPECT_TRUE(tree.ok()) << tree.errorText();
    const bt::NodeStatus status = tree.value().tickOnce();
    return std::make_pair(status, blackboard->get<std::string>(kLastFailureKey).valueOr(""));
  };
  // One second of scans: the car's front is then about 80 m ahead of the car's reference
  // point.
  services->step(1.0);
  const auto [long_status, reason] = check("8");
  EXPECT_EQ(long_status, bt::NodeStatus::FAILURE);
  // At 86 m one beam hits the car's front: a track without size. The scans the tree sees
  // end at t = 0.9 s (the one at t = 1 s is applied with the next control cycle).
  EXPECT_EQ(reason,
            "Main/IsLaneClear: lane 'oncoming' is not clear: track 1 (0.0 x 0.0 m, in lane "
            "'oncoming') 80.8 m ahead, driving against our direction at 8.0 m/s, enters the "
            "stretch from 10.0 m behind to 50.0 m ahead in 3.9 s, within the 8.0 s needed");
  EXPECT_EQ(check("2").first, bt::NodeStatus::SUCCESS);
}

TEST(InProcessServices, ResolvesLanesRelativeToTheCar) {
  InProcessServices services(loadScenario("open_road"));
  EXPECT_EQ(services.resolveLane("left"), std::optional<std::string>("oncoming"));
  EXPECT_EQ(services.resolveLane("right"), std::nullopt);
  EXPECT_EQ(services.resolveLane("ego"), std::optional<std::string>("ego"));
  const auto lane = services.currentLane();
  ASSERT_TRUE(lane.has_value());
  EXPECT_EQ(lane->id, "ego");
  EXPECT_FALSE(lane->is_oncoming);

  const auto pose = services.lanePoseAhead("oncoming", 20.0);
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x, 30.0, 1e-9);
  EXPECT_NEAR(pose->y, 1.75, 1e-9);
  EXPECT_NEAR(pose->yaw, 0.0, 1e-9);
  const auto shoulder = services.lanePoseAhead("shoulder", 20.0);
  ASSERT_TRUE(shoulder.has_value());
  EXPECT_LT(shoulder->y, -1.75) << "right of the ego lane centre";
  EXPECT_GT(shoulder->y, -4.5) << "inside the road edge";
  EXPECT_EQ(services.lanePoseAhead("oncoming", 500.0), std::nullopt);
}

TEST(InProcessServices, DriveOnHeadingCoversTheDistanceAndStops) {
  InProcessServices services(loadScenario("open_road"));
  const MotionId id = services.drive({5.0, 2.0, 20.0});
  EXPECT_EQ(runUntilFinished(services, id, 20.0), MotionStatus::succeeded);
  services.step(2.0);
  EXPECT_NEAR(services.pose().x, 15.0, 0.3);
  EXPECT_NEAR(services.pose().y, -1.75, 0.05);
  EXPECT_NEAR(services.velocity().speed_m_s, 0.0, 1e-6);
}

TEST(InProcessServices, DriveNearlyAlongTheRoadKeepsItsOffsetDespiteAHeadingError) {
  InProcessServices services(loadScenario("open_road"));
  // 0.1 rad off the road's heading would drift 3 m to the left over 30 m.
  services.simulation().setVehicleState({{10.0, -1.75, 0.1}, 0.0, 0.0});
  const MotionId forward = services.drive({30.0, 4.0, 30.0});
  EXPECT_EQ(runUntilFinished(services, forward, 30.0), MotionStatus::succeeded);
  EXPECT_NEAR(services.pose().x, 40.0, 0.5);
  EXPECT_NEAR(services.pose().y, -1.75, 0.15);
  EXPECT_NEAR(services.pose().yaw, 0.0, 0.05);

  services.simulation().setVehicleState({{40.0, -1.75, -0.1}, 0.0, 0.0});
  const MotionId backwards = services.drive({15.0, -1.5, 30.0});
  EXPECT_EQ(runUntilFinished(services, backwards, 30.0), MotionStatus::succeeded);
  EXPECT_NEAR(services.pose().x, 25.0, 0.5);
  EXPECT_NEAR(services.pose().y, -1.75, 0.15);
}

TEST(InProcessServices, DriveAcrossTheRoadHoldsItsStartHeading) {
  InProcessServices services(loadScenario("open_road"));
  services.setLanePolicy(LanePolicy::allow_oncoming);
  services.simulation().setVehicleState({{10.0, -1.75, 0.3}, 0.0, 0.0});
  const MotionId id = services.drive({6.0, 2.0, 20.0});
  EXPECT_EQ(runUntilFinished(services, id, 20.0), MotionStatus::succeeded);
  EXPECT_NEAR(services.pose().y, -1.75 + 6.0 * std::sin(0.3), 0.15);
  EXPECT_NEAR(services.pose().yaw, 0.3, 0.05);
}

TEST(InProcessServices, BackUpReversesTheDistance) {
  InProcessServices services(loadScenario("open_road"));
  const MotionId id = services.drive({2.0, -1.0, 10.0});
  EXPECT_EQ(runUntilFinished(services, id, 10.0), MotionStatus::succeeded);
  services.step(1.0);
  EXPECT_NEAR(services.pose().x, 8.0, 0.2);
}

TEST(InProcessServices, DriveTowardsTheTruckEndsBlockedWithoutCollision) {
  InProcessServices services(loadScenario("fire_truck_blockage"));
  const MotionId id = services.drive({60.0, 5.0, 60.0});
  EXPECT_EQ(runUntilFinished(services, id, 60.0), MotionStatus::blocked);
  services.step(3.0);
  EXPECT_EQ(services.simulation().collisionCount(), 0);
  const double front = services.pose().x + services.settings().vehicle.footprint().frontOffset();
  EXPECT_LT(front, 55.0);
  EXPECT_GT(front, 50.0) << "it drove up to the truck";
}

TEST(InProcessServices, ACarComingTowardTheCarInItsLaneIsTrackedIntoTheControllerAndTheMonitor) {
  world::Scenario scenario = loadScenario("open_road");
  world::Obstacle wrong_way;
  wrong_way.type = world::ObstacleType::car;
  wrong_way.pose = {90.0, -1.75, M_PI};
  wrong_way.length = 4.5;
  wrong_way.width = 1.8;
  wrong_way.height = 1.5;
  wrong_way.speed = 8.0;
  scenario.obstacles.push_back(wrong_way);
  InProcessServices services(scenario);
  const MotionId id = services.drive({60.0, 5.0, 60.0});
  // The wrong-way car comes on until it stands in front of the car: the drive ends blocked.
  EXPECT_EQ(runUntilFinished(services, id, 20.0), MotionStatus::blocked);
  // The controller's dynamic-obstacle critic stops the car where the tracked car's predicted
  // box would meet it, short of where its scan returns end the drive.
  EXPECT_LT(services.pose().x, 21.0) << "the drive alone would stop at about x = 25";
  ASSERT_FALSE(services.interventions().empty());
  EXPECT_EQ(services.interventions().front().reason.rfind(
                "the commanded path meets moving obstacle 0", 0),
            0u)
      << services.interventions().front().reason;
}

TEST(InProcessServices, DriveFailsWhenTheTimeAllowanceRunsOut) {
  InProcessServices services(loadScenario("open_road"));
  const MotionId id = services.drive({50.0, 1.0, 2.0});
  EXPECT_EQ(runUntilFinished(services, id, 10.0), MotionStatus::failed);
  EXPECT_NE(services.motionState(id).message.find("time allowance"), std::string::npos);
}

TEST(InProcessServices, WaitSucceedsAfterItsDuration) {
  InProcessServices services(loadScenario("open_road"));
  const MotionId id = services.wait(1.5);
  services.step(1.4);
  EXPECT_EQ(services.motionState(id).status, MotionStatus::running);
  services.step(0.2);
  EXPECT_EQ(services.motionState(id).status, MotionStatus::succeeded);
}

TEST(InProcessServices, ANewMotionPreemptsAndCancellingAStaleIdDoesNothing) {
  InProcessServices services(loadScenario("open_road"));
  const MotionId first = services.wait(5.0);
  const MotionId second = services.drive({3.0, 1.0, 10.0});
  EXPECT_EQ(services.motionState(first).status, MotionStatus::preempted);
  services.cancelMotion(first);
  EXPECT_EQ(services.motionState(second).status, MotionStatus::running);
  services.cancelMotion(second);
  EXPECT_EQ(services.motionState(second).status, MotionStatus::cancelled);
  EXPECT_EQ(services.motionState(999).status, MotionStatus::unknown);
}

TEST(InProcessServices, RejectsUnknownPlannerAndControllerIds) {
  InProcessServices services(loadScenario("open_road"));
  const PlanResult plan = services.plan({60.0, -1.75, 0.0}, "Astar");
  EXPECT_EQ(plan.error, PlanError::unknown_planner);
  EXPECT_EQ(plan.message, "planner_id 'Astar' is unknown; use '' or 'GridBased'");
  Path path;
  path.poses = {{10.0, -1.75, 0.0}, {20.0, -1.75, 0.0}};
  const MotionId id = services.follow(path, "DWB");
  EXPECT_EQ(services.motionState(id).status, MotionStatus::failed);
}

TEST(InProcessServices, PlansInTheEgoLaneUnderKeepLaneOnly) {
  InProcessServices services(loadScenario("open_road"));
  const PlanResult ego = services.plan({60.0, -1.75, 0.0}, "");
  ASSERT_TRUE(ego.ok()) << ego.message;
  EXPECT_TRUE(services.isPathValid(ego.path));
  const PlanResult oncoming = services.plan({60.0, 1.75, 0.0}, "");
  EXPECT_FALSE(oncoming.ok());
  services.setLanePolicy(LanePolicy::allow_oncoming);
  EXPECT_TRUE(services.plan({60.0, 1.75, 0.0}, "").ok());
}

TEST(InProcessServices, RequestOperatorStopsTheCarAndKeepsTheMessage) {
  InProcessServices services(loadScenario("open_road"));
  const MotionId id = services.drive({30.0, 3.0, 30.0});
  services.step(2.0);
  services.requestOperator("road closed");
  EXPECT_EQ(services.motionState(id).status, MotionStatus::cancelled);
  services.step(3.0);
  EXPECT_NEAR(services.velocity().speed_m_s, 0.0, 1e-6);
  ASSERT_TRUE(services.operatorRequest().has_value());
  EXPECT_EQ(services.operatorRequest()->message, "road closed");
  EXPECT_NEAR(services.operatorRequest()->stamp_s, 2.0, 0.05);
}

TEST(DriveAlignment, AHeadingCloseToTheRoadsFollowsItAtTheStartOffsetInEitherDirection) {
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  const DriveAlignment forward = alignDrive(road, {10.0, -1.75, 0.1});
  EXPECT_TRUE(forward.along_road);
  EXPECT_DOUBLE_EQ(forward.road_sign, 1.0);
  EXPECT_NEAR(forward.station_m, 10.0, 1e-9);
  EXPECT_NEAR(forward.lateral_m, -1.75, 1e-9);
  const DriveAlignment against = alignDrive(road, {50.0, 1.75, geometry::kPi - 0.1});
  EXPECT_TRUE(against.along_road);
  EXPECT_DOUBLE_EQ(against.road_sign, -1.0);
  EXPECT_FALSE(alignDrive(road, {10.0, -1.75, 0.3}).along_road);
}

}  // namespace
}  // namespace p2p::nav
