#include <cmath>

#include <gtest/gtest.h>

#include "closed_loop.hpp"

namespace p2p::control {
namespace {

using test::ClosedLoop;

constexpr double kEgoLaneY = -1.75;
constexpr double kBackUpDistance_m = 6.0;

// Gap between the car's front bumper and the rear of an axis-aligned obstacle ahead.
double frontGap(const sim::Simulation& sim, const world::Obstacle& obstacle) {
  const geometry::Pose2D& pose = sim.vehicle().pose;
  const double front_offset = sim.vehicleParams().length_m - sim.vehicleParams().rear_overhang_m;
  return (obstacle.pose.x - 0.5 * obstacle.length) - (pose.x + front_offset * std::cos(pose.yaw));
}

TEST(ClosedLoop, FollowsAHundredMetreLaneAtEightMetresPerSecond) {
  ClosedLoop loop(test::loadScenarioOrDie("open_road.yaml"), test::loadSettingsOrDie());
  sim::VehicleState start = loop.sim().vehicle();
  start.speed_m_s = 8.0;
  loop.sim().setVehicleState(start);
  planning::Path lane;
  for (double x = start.pose.x; x <= start.pose.x + 100.0 + 1e-9; x += 0.25) {
    lane.poses.push_back({x, kEgoLaneY, 0.0});
  }
  loop.controller().setPath(lane);

  double squared_error_sum = 0.0;
  double cruise_speed_sum = 0.0;
  int samples = 0, cruise_samples = 0;
  ControllerStatus status = ControllerStatus::following;
  for (int i = 0; i < 400 && status == ControllerStatus::following; ++i) {
    status = loop.step(false).status;
    const sim::VehicleState& state = loop.sim().vehicle();
    squared_error_sum += std::pow(state.pose.y - kEgoLaneY, 2);
    ++samples;
    if (state.pose.x < start.pose.x + 70.0) {
      cruise_speed_sum += state.speed_m_s;
      ++cruise_samples;
    }
  }
  const double rms_cross_track = std::sqrt(squared_error_sum / samples);
  RecordProperty("rms_cross_track_m", std::to_string(rms_cross_track));
  EXPECT_EQ(status, ControllerStatus::goal_reached);
  EXPECT_LE(rms_cross_track, 0.3);
  EXPECT_NEAR(cruise_speed_sum / cruise_samples, 8.0, 0.5);
  EXPECT_LE(std::hypot(loop.sim().vehicle().pose.x - lane.poses.back().x,
                       loop.sim().vehicle().pose.y - kEgoLaneY),
            0.5);
  EXPECT_EQ(loop.sim().collisionCount(), 0);
}

// Drives the fire-truck scenario under keep_lane until the controller reports blocked.
// The first plan is made before any scan, as a car plans on its map before it sees the
// truck; every later replan sees it and fails, so the car keeps the lane path.
ControllerOutput driveUntilBlocked(ClosedLoop& loop, double& blocked_after_stop_s) {
  EXPECT_TRUE(loop.replan().ok());
  ControllerOutput output;
  double stopped_since = -1.0;
  for (int i = 0; i < 800; ++i) {
    output = loop.step();
    const double speed = std::abs(loop.sim().vehicle().speed_m_s);
    if (speed <= 0.1 && stopped_since < 0.0) stopped_since = loop.sim().time();
    if (speed > 0.1) stopped_since = -1.0;
    if (output.status != ControllerStatus::following) break;
  }
  blocked_after_stop_s = loop.sim().time() - stopped_since;
  return output;
}

TEST(ClosedLoop, StopsBeforeTheFireTruckUnderKeepLaneAndReportsBlocked) {
  const world::Scenario scenario = test::loadScenarioOrDie("fire_truck_blockage.yaml");
  ClosedLoop loop(scenario, test::loadSettingsOrDie());
  double blocked_after_stop_s = 0.0;
  const ControllerOutput output = driveUntilBlocked(loop, blocked_after_stop_s);

  EXPECT_EQ(output.status, ControllerStatus::blocked) << output.message;
  EXPECT_NE(output.message.find("blocked: the path is obstructed"), std::string::npos);
  EXPECT_EQ(output.command.v_m_s, 0.0);
  EXPECT_EQ(loop.sim().collisionCount(), 0);
  const double gap = frontGap(loop.sim(), scenario.obstacles[0]);
  EXPECT_GE(gap, 1.0);
  EXPECT_LE(gap, 4.0) << "the car should stop close to the truck, not far before it";
  EXPECT_LE(blocked_after_stop_s, loop.controller().settings().checks.blocked_time_s + 0.2);
  EXPECT_NEAR(loop.sim().vehicle().pose.y, kEgoLaneY, 0.3);

  const planning::PlanResult replan = loop.replan();
  ASSERT_FALSE(replan.ok());
  EXPECT_EQ(replan.failure().kind, planning::PlanFailureKind::no_path_within_budget);
}

// True when no obstacle cell lies in the oncoming lane between the two stations.
bool isOncomingLaneClear(const planning::Costmap& costmap, double from_x, double to_x) {
  const double step = costmap.geometry().resolution;
  for (double x = from_x; x <= to_x; x += step) {
    for (double y = 0.1; y < 3.5; y += step) {
      if (costmap.cellClass(x, y) == planning::CellClass::oncoming_lane &&
          costmap.isObstacle(x, y)) {
        return false;
      }
    }
  }
  return true;
}

TEST(ClosedLoop, PassesTheFireTruckUnderAllowOncomingAndReachesTheGoal) {
  const world::Scenario scenario = test::loadScenarioOrDie("fire_truck_blockage.yaml");
  ClosedLoop loop(scenario, test::loadSettingsOrDie());
  double blocked_after_stop_s = 0.0;
  ASSERT_EQ(driveUntilBlocked(loop, blocked_after_stop_s).status, ControllerStatus::blocked);

  // What the tree does next: its BackUp recovery gives the car room to pull out (the
  // controller is not involved), then the patch opens the oncoming lane, waits until it is
  // clear and passes.
  const double stopped_x = loop.sim().vehicle().pose.x;
  while (loop.sim().vehicle().pose.x > stopped_x - kBackUpDistance_m) {
    loop.sim().setCommand({-1.5, 0.0});
    loop.sim().advance(ClosedLoop::kControlPeriod_s);
    loop.senseIfScanned();
  }
  loop.sim().setCommand({0.0, 0.0});
  loop.sim().advance(1.0);
  loop.costmap().setLanePolicy(planning::LanePolicy::allow_oncoming);
  double waited_s = 0.0;
  while (!isOncomingLaneClear(loop.costmap(), loop.sim().vehicle().pose.x - 10.0,
                              loop.sim().vehicle().pose.x + 45.0)) {
    loop.step(false);
    waited_s += ClosedLoop::kControlPeriod_s;
    ASSERT_LT(waited_s, 30.0) << "the oncoming lane never cleared";
  }
  const planning::PlanResult pass = loop.replan();
  ASSERT_TRUE(pass.ok()) << pass.failure().message;

  ControllerOutput output;
  double max_left = -10.0;
  for (int i = 0; i < 1200; ++i) {
    output = loop.step();
    max_left = std::max(max_left, loop.sim().vehicle().pose.y);
    if (output.status != ControllerStatus::following) break;
  }
  EXPECT_EQ(output.status, ControllerStatus::goal_reached) << output.message;
  EXPECT_LE(loop.distanceToGoal(), 1.0);
  EXPECT_GT(max_left, 0.5) << "the car passed in the oncoming lane";
  EXPECT_EQ(loop.sim().collisionCount(), 0);
}

}  // namespace
// Where an approach that swerved toward the edge left the car (as in open_road with the goal
// at x = 100 m, entered at 8 m/s): stopped 0.56 m short of the goal, slanted 0.12 rad toward
// the edge, its footprint's cover 0.2 m into the margin of the surface keep_lane forbids. The
// car moves on to the goal, as no motion reaches deeper; a safety stop for every trajectory
// that starts in the margin held it there until the progress check failed.
TEST(ClosedLoop, ACarStoppedSlantedIntoTheEdgesMarginDrivesOnToTheGoal) {
  world::Scenario scenario = test::loadScenarioOrDie("open_road.yaml");
  scenario.goal = {100.0, kEgoLaneY, 0.0};
  ClosedLoop loop(scenario, test::loadSettingsOrDie());
  sim::VehicleState start = loop.sim().vehicle();
  start.pose = {99.5, -2.0, -0.12};
  start.speed_m_s = 0.0;
  loop.sim().setVehicleState(start);
  ASSERT_LE(loop.costmap().footprintMargin(start.pose), 0.0) << "the state is not the one meant";
  planning::Path approach;
  for (double x = 88.0; x <= 100.0 + 1e-9; x += 0.25) approach.poses.push_back({x, kEgoLaneY, 0.0});
  loop.controller().setPath(approach);

  ControllerOutput output = loop.step(false);
  for (int i = 0; i < 100 && output.status == ControllerStatus::following; ++i) {
    output = loop.step(false);
  }
  EXPECT_EQ(output.status, ControllerStatus::goal_reached) << output.message;
  EXPECT_LE(
      std::hypot(loop.sim().vehicle().pose.x - 100.0, loop.sim().vehicle().pose.y - kEgoLaneY),
      0.5);
  EXPECT_EQ(loop.sim().collisionCount(), 0);
}

}  // namespace p2p::control
