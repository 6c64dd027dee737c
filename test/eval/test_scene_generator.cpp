#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "prompts_to_pavement/eval/scene_generator.hpp"
#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/world/collision.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::eval {
namespace {

/// The scenes of a family (the test fails on an error).
std::vector<world::Scenario> scenesOf(int count, std::uint64_t seed, const std::string& family) {
  auto scenes = generateScenes(count, seed, family);
  EXPECT_TRUE(scenes.ok()) << scenes.error();
  return scenes.ok() ? scenes.value() : std::vector<world::Scenario>{};
}

std::vector<std::string> yamlOf(const std::vector<world::Scenario>& scenes) {
  std::vector<std::string> texts;
  for (const auto& scene : scenes) texts.push_back(world::formatScenarioYaml(scene));
  return texts;
}

TEST(SceneGenerator, TheSameSeedGivesTheSameFilesAndALongerRunStartsWithAShorterOne) {
  const auto first = generateScenes(12, 7);
  const auto again = generateScenes(12, 7);
  const auto longer = generateScenes(20, 7);
  ASSERT_TRUE(first.ok() && again.ok() && longer.ok());
  EXPECT_EQ(yamlOf(first.value()), yamlOf(again.value()));
  const auto long_texts = yamlOf(longer.value());
  EXPECT_EQ(yamlOf(first.value()),
            std::vector<std::string>(long_texts.begin(), long_texts.begin() + 12));
  const auto other = generateScenes(12, 8);
  ASSERT_TRUE(other.ok());
  EXPECT_NE(yamlOf(first.value()), yamlOf(other.value()));
}

TEST(SceneGenerator, FamiliesTakeTurnsAndAFamilyCanBeChosen) {
  const auto scenes = generateScenes(static_cast<int>(sceneFamilies().size()) * 2, 3);
  ASSERT_TRUE(scenes.ok());
  for (std::size_t i = 0; i < scenes->size(); ++i) {
    EXPECT_EQ(scenes.value()[i].family, sceneFamilies()[i % sceneFamilies().size()]);
  }
  const auto curves = generateScenes(5, 3, "curve");
  ASSERT_TRUE(curves.ok());
  for (const auto& scene : curves.value()) EXPECT_EQ(scene.family, "curve");
  const auto unknown = generateScenes(5, 3, "volcano");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().find("unknown scene family 'volcano' (expected one of: "
                                 "static_blocker, "),
            std::string::npos)
      << unknown.error();
  EXPECT_FALSE(generateScenes(0, 3).ok());
}

TEST(SceneGenerator, EverySceneIsAScenarioFileThatLoadsBackAndStartsTheCarClear) {
  const auto scenes = generateScenes(90, 11);
  ASSERT_TRUE(scenes.ok());
  const world::VehicleParams vehicle;
  for (const auto& scene : scenes.value()) {
    const std::string text = world::formatScenarioYaml(scene);
    const auto loaded = world::parseScenario(text, scene.name + ".yaml");
    ASSERT_TRUE(loaded.ok()) << loaded.error() << "\n" << text;
    EXPECT_EQ(loaded->name, scene.name);
    EXPECT_EQ(loaded->family, scene.family);
    EXPECT_EQ(loaded->obstacles.size(), scene.obstacles.size());
    EXPECT_EQ(loaded->expect.agentic, scene.expect.agentic);
    EXPECT_EQ(loaded->expect.failure_near.has_value(), scene.expect.failure_near.has_value());
    EXPECT_EQ(world::formatScenarioYaml(loaded.value()), text);
    const auto car = vehicle.footprint().at(loaded->ego);
    EXPECT_TRUE(world::findCollisions(car, loaded->obstacles, loaded->road, 0.0).empty())
        << scene.name;
  }
}

TEST(SceneGenerator, LabelsFollowFromTheGeometry) {
  for (const auto& scene : scenesOf(6, 5, "closed")) {
    EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::failure) << scene.name;
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::operator_request) << scene.name;
    ASSERT_TRUE(scene.expect.failure_near.has_value());
  }
  for (const auto& scene : scenesOf(6, 5, "shoulder_parked")) {
    EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::success) << scene.name;
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
    EXPECT_FALSE(scene.expect.failure_near.has_value());
  }
  for (const auto& scene : scenesOf(6, 5, "closure")) {
    EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::failure) << scene.name;
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
  }
  // A pedestrian who leaves early does not stop the baseline; one who stays long does.
  int early = 0;
  int late = 0;
  for (const auto& scene : scenesOf(20, 5, "pedestrian")) {
    const double leave_time = scene.obstacles.at(0).path.at(1).t;
    const bool baseline_passes = scene.expect.baseline == world::ExpectedOutcome::success;
    (baseline_passes ? early : late) += 1;
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success);
    if (baseline_passes) {
      EXPECT_LT(leave_time, 30.0) << scene.name;
    } else {
      EXPECT_GT(leave_time, 40.0) << scene.name;
    }
  }
  EXPECT_GT(early, 0);
  EXPECT_GT(late, 0);
}

TEST(SceneGenerator, OncomingTrafficIsTimedToMeetTheCarAtTheBlocker) {
  for (const auto& scene : scenesOf(30, 9, "oncoming")) {
    ASSERT_EQ(scene.obstacles.size(), 2u) << scene.name;
    const world::Obstacle& blocker = scene.obstacles[0];
    const world::Obstacle& car = scene.obstacles[1];
    ASSERT_GE(car.path.size(), 2u);
    // The oncoming car is level with the blocker no earlier than the car could be there
    // (about 8 m/s from the start) and at most 30 s later.
    double level_at = -1.0;
    for (double t = 0.0; t < 90.0 && level_at < 0.0; t += 0.1) {
      if (std::abs(car.poseAt(t).x - blocker.pose.x) < 1.0) level_at = t;
    }
    const double car_arrival = (blocker.pose.x - scene.ego.x) / 8.0;
    EXPECT_GE(level_at, car_arrival) << scene.name;
    EXPECT_LE(level_at, car_arrival + 30.0) << scene.name;
    for (std::size_t i = 1; i < car.path.size(); ++i) {
      EXPECT_GT(car.path[i].t, car.path[i - 1].t + 0.01) << scene.name;
    }
    EXPECT_GT(car.poseAt(0.0).y, 0.0) << "in the oncoming lane";
  }
}

TEST(SceneGenerator, ACommaSeparatedListOfFamiliesTakesTurns) {
  const auto scenes = generateScenes(6, 3, "traffic_side,four_lane");
  ASSERT_TRUE(scenes.ok()) << scenes.error();
  for (std::size_t i = 0; i < scenes->size(); ++i) {
    EXPECT_EQ(scenes.value()[i].family, i % 2 == 0 ? "traffic_side" : "four_lane");
  }
  // Scene i of a family is the same whichever list it comes from.
  const auto alone = generateScenes(3, 3, "traffic_side");
  ASSERT_TRUE(alone.ok());
  EXPECT_EQ(world::formatScenarioYaml(scenes.value()[2]),
            world::formatScenarioYaml(alone.value()[2]));
  const auto unknown = generateScenes(4, 3, "four_lane,volcano");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().find("unknown scene family 'volcano'"), std::string::npos)
      << unknown.error();
  EXPECT_FALSE(generateScenes(4, 3, "four_lane,").ok());
}

TEST(SceneGenerator, TrafficSideScenesKeepLeftOrDriveTheMapsBackwardLane) {
  int left_hand = 0;
  int backward = 0;
  for (const auto& scene : scenesOf(24, 5, "traffic_side")) {
    const auto lane = scene.road.laneAt({scene.ego.x, scene.ego.y});
    ASSERT_TRUE(lane.has_value()) << scene.name;
    const bool is_backward = lane->lane->direction == world::LaneDirection::backward;
    // Left of our direction of travel: larger offsets driving forward, smaller backward.
    double oncoming_left = 0.0;
    for (const auto& other : scene.road.lanes()) {
      if (other.direction != lane->lane->direction) {
        oncoming_left = (other.offset - lane->lane->offset) * (is_backward ? -1.0 : 1.0);
      }
    }
    const bool keeps_left = oncoming_left < 0.0;
    EXPECT_TRUE(keeps_left || is_backward) << scene.name << " is plain right-hand traffic";
    left_hand += keeps_left ? 1 : 0;
    backward += is_backward ? 1 : 0;
    if (is_backward) {
      EXPECT_NEAR(std::abs(scene.ego.yaw), M_PI, 1e-6) << scene.name << " drives toward -x";
      EXPECT_LT(scene.goal.x, scene.ego.x) << scene.name;
    } else {
      EXPECT_GT(scene.goal.x, scene.ego.x) << scene.name;
    }
    if (scene.expect.failure_near) {
      // The expected failure lies in the car's lane, before the blockage.
      const auto at = scene.road.laneAt(scene.expect.failure_near->center);
      ASSERT_TRUE(at.has_value()) << scene.name;
      EXPECT_EQ(at->lane->id, lane->lane->id) << scene.name;
    }
  }
  EXPECT_GT(left_hand, 0);
  EXPECT_GT(backward, 0);
}

TEST(SceneGenerator, FourLaneLabelsFollowFromWhichLanesOfOursAreBlocked) {
  int both = 0;
  int one = 0;
  for (const auto& scene : scenesOf(30, 5, "four_lane")) {
    const auto ego_lane = scene.road.laneAt({scene.ego.x, scene.ego.y});
    ASSERT_TRUE(ego_lane.has_value()) << scene.name;
    int ours = 0;
    int oncoming = 0;
    for (const auto& lane : scene.road.lanes()) {
      (lane.direction == ego_lane->lane->direction ? ours : oncoming) += 1;
    }
    EXPECT_EQ(oncoming, 2) << scene.name;
    std::set<std::string> blocked;
    for (const auto& obstacle : scene.obstacles) {
      if (obstacle.isMoving()) continue;
      const auto at = scene.road.laneAt({obstacle.pose.x, obstacle.pose.y});
      ASSERT_TRUE(at.has_value()) << scene.name;
      EXPECT_EQ(at->lane->direction, ego_lane->lane->direction) << scene.name;
      blocked.insert(at->lane->id);
    }
    EXPECT_EQ(blocked.count(ego_lane->lane->id), 1u) << scene.name;
    const bool free_lane_of_ours = static_cast<int>(blocked.size()) < ours;
    (free_lane_of_ours ? one : both) += 1;
    EXPECT_EQ(scene.expect.baseline,
              free_lane_of_ours ? world::ExpectedOutcome::success : world::ExpectedOutcome::failure)
        << scene.name;
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
  }
  EXPECT_GT(both, 0);
  EXPECT_GT(one, 0);
}

TEST(SceneGenerator, SharpBendsTurnUpTo90DegreesWideEnoughForEveryLaneAndAreLabelledByBlockage) {
  int arcs = 0, vertices = 0, beyond_60 = 0, blocked = 0;
  for (const auto& scene : scenesOf(30, 5, "sharp_bend")) {
    const auto& bends = scene.road.bends();
    ASSERT_FALSE(bends.empty()) << scene.name;
    double turn = 0.0;
    double outermost_lane = 0.0;
    for (const auto& lane : scene.road.lanes()) {
      outermost_lane = std::max(outermost_lane, std::abs(lane.offset));
    }
    for (const auto& bend : bends) {
      turn += bend.turn_rad;
      EXPECT_GE(bend.radius_m - outermost_lane, 12.0 - 1e-9) << scene.name;
    }
    const double degrees = std::abs(turn) * 180.0 / M_PI;
    EXPECT_GE(degrees, 20.0 - 1e-6) << scene.name;
    EXPECT_LE(degrees, 90.0 + 1e-6) << scene.name;
    (bends.size() == 1 ? vertices : arcs) += 1;
    if (degrees > 60.0) ++beyond_60;
    const bool has_blocker = !scene.obstacles.empty();
    if (has_blocker) ++blocked;
    EXPECT_EQ(scene.expect.baseline,
              has_blocker ? world::ExpectedOutcome::failure : world::ExpectedOutcome::success)
        << scene.name;
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
  }
  EXPECT_GT(arcs, 0);
  EXPECT_GT(vertices, 0);
  EXPECT_GT(beyond_60, 0);
  EXPECT_GT(blocked, 0);
}

TEST(SceneGenerator, StaggeredClosuresAreLabelledFromTheRoomToReturnBetweenTheBlockages) {
  int open = 0, closed = 0;
  for (const auto& scene : scenesOf(30, 5, "staggered_closure")) {
    const auto ego = scene.road.laneAt({scene.ego.x, scene.ego.y});
    ASSERT_TRUE(ego.has_value());
    // Where our lane's blockage ends and the oncoming lane's begins, along the road.
    double ours_end = -1e9, theirs_begin = 1e9;
    for (const auto& obstacle : scene.obstacles) {
      // A taper's first cone stands on our lane's outer edge.
      const auto at = scene.road.laneAt({obstacle.pose.x, obstacle.pose.y});
      const auto along = scene.road.locate({obstacle.pose.x, obstacle.pose.y});
      const double yaw = obstacle.pose.yaw - along.heading_rad;
      const double station = along.station_m;
      const double half = 0.5 * (std::abs(obstacle.length * std::cos(yaw)) +
                                 std::abs(obstacle.width * std::sin(yaw)));
      if (!at || at->lane->id == ego->lane->id) {
        ours_end = std::max(ours_end, station + half);
      } else {
        theirs_begin = std::min(theirs_begin, station - half);
      }
    }
    const double gap = theirs_begin - ours_end;
    EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::failure) << scene.name;
    if (scene.expect.agentic == world::ExpectedOutcome::success) {
      ++open;
      EXPECT_GT(gap, 23.0) << scene.name;
    } else {
      ++closed;
      EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::operator_request) << scene.name;
      EXPECT_LT(gap, 9.0) << scene.name;
    }
  }
  EXPECT_GT(open, 0);
  EXPECT_GT(closed, 0);
}

TEST(SceneGenerator, LaneWidthScenesSpanTheWidthsAndABlockerInOurLaneIsPassedByTheAgents) {
  double narrowest = 10.0, widest = 0.0;
  int parked = 0;
  for (const auto& scene : scenesOf(40, 17, "lane_width")) {
    ASSERT_EQ(scene.road.lanes().size(), 2u) << scene.name;
    const double width = scene.road.lanes()[0].width;
    EXPECT_GE(width, 2.75 - 1e-9) << scene.name;
    EXPECT_LE(width, 3.75 + 1e-9) << scene.name;
    narrowest = std::min(narrowest, width);
    widest = std::max(widest, width);
    ASSERT_EQ(scene.obstacles.size(), 1u) << scene.name;
    const world::Obstacle& obstacle = scene.obstacles[0];
    const auto at = scene.road.laneAt({obstacle.pose.x, obstacle.pose.y});
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
    if (!at) {
      // On the shoulder, clear of our lane: nothing to repair.
      ++parked;
      EXPECT_LT(obstacle.pose.y + 0.5 * obstacle.width, scene.road.carriagewayRight())
          << scene.name;
      EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::success) << scene.name;
      continue;
    }
    EXPECT_EQ(at->lane->id, "ego") << scene.name;
    EXPECT_GE(obstacle.pose.y - 0.5 * obstacle.width, at->lane->rightEdge() - 1e-9) << scene.name;
    EXPECT_LE(obstacle.pose.y + 0.5 * obstacle.width, at->lane->leftEdge() + 1e-9) << scene.name;
    EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::failure) << scene.name;
  }
  EXPECT_LT(narrowest, 3.0);
  EXPECT_GT(widest, 3.5);
  EXPECT_GT(parked, 0);
}

TEST(SceneGenerator, AngledBlockersLeaveThePassWidthOrNoneAndAreLabelledSo) {
  int passes = 0;
  int closed = 0;
  int toward_shoulder = 0;
  for (const auto& scene : scenesOf(50, 19, "angled_blocker")) {
    ASSERT_EQ(scene.obstacles.size(), 1u) << scene.name;
    const world::Obstacle& blocker = scene.obstacles[0];
    EXPECT_LE(std::abs(blocker.pose.yaw), 0.4 + 1e-9) << scene.name;
    toward_shoulder += blocker.pose.yaw < 0.0 ? 1 : 0;
    // The lateral extent of its corners.
    double low = 1e9, high = -1e9;
    for (const double along : {-0.5, 0.5}) {
      for (const double across : {-0.5, 0.5}) {
        const double y = blocker.pose.y + along * blocker.length * std::sin(blocker.pose.yaw) +
                         across * blocker.width * std::cos(blocker.pose.yaw);
        low = std::min(low, y);
        high = std::max(high, y);
      }
    }
    EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::failure) << scene.name;
    if (scene.expect.agentic == world::ExpectedOutcome::operator_request) {
      ++closed;
      EXPECT_LE(scene.road.edgeLeft() - high, 2.2 + 1e-9) << scene.name;
      EXPECT_LT(low - scene.road.edgeRight(), 2.55) << scene.name;
    } else {
      ++passes;
      EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
      EXPECT_GE(scene.road.carriagewayLeft() - high, 2.9 - 1e-9) << scene.name;
      EXPECT_GE(low, scene.road.edgeRight() - 1e-9) << scene.name << " stands on the road";
    }
  }
  EXPECT_GT(passes, closed);
  EXPECT_GT(closed, 0);
  EXPECT_GT(toward_shoulder, 0);
}

TEST(SceneGenerator, MovingBlockersDriveOffOrBreakDownAndAreLabelledFromTheirTiming) {
  int early = 0;
  int late = 0;
  int breakdowns = 0;
  for (const auto& scene : scenesOf(30, 13, "moving_blocker")) {
    ASSERT_EQ(scene.obstacles.size(), 1u) << scene.name;
    const world::Obstacle& blocker = scene.obstacles[0];
    ASSERT_GE(blocker.path.size(), 2u) << scene.name;
    EXPECT_LT(blocker.poseAt(0.0).y, 0.0) << "in our lane";
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
    const world::TimedWaypoint& last = blocker.path.back();
    if (last.y > scene.road.edgeRight()) {
      // Driving from the start, it stands for good at its last waypoint, short of the goal.
      ++breakdowns;
      EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::failure) << scene.name;
      EXPECT_LT(last.x, scene.goal.x - 40.0) << scene.name;
      ASSERT_TRUE(scene.expect.failure_near.has_value());
      EXPECT_LT(scene.expect.failure_near->center.x(), last.x) << scene.name;
      continue;
    }
    // Standing, then driving off and turning off the road: before the car gets there, or once
    // the baseline has given up in front of it (about 25 s), never in between.
    const double off = blocker.path[0].x == blocker.path[1].x ? blocker.path[1].t : 0.0;
    const double arrival = (blocker.path[0].x - scene.ego.x) / 8.0;
    EXPECT_LT(last.y, scene.road.edgeRight() - 2.0) << scene.name;
    if (scene.expect.baseline == world::ExpectedOutcome::success) {
      ++early;
      EXPECT_LE(off, arrival) << scene.name;
    } else {
      ++late;
      EXPECT_GE(off, arrival + 30.0) << scene.name;
      EXPECT_TRUE(scene.expect.failure_near.has_value());
    }
  }
  EXPECT_GT(early, 0);
  EXPECT_GT(late, 0);
  EXPECT_GT(breakdowns, 0);
}

TEST(SceneGenerator, InvadingOncomingCarsCutIntoOurLaneOnARightBendAndNothingStands) {
  int pairs = 0;
  for (const auto& scene : scenesOf(30, 25, "invading_oncoming")) {
    const geometry::Polyline& centerline = scene.road.centerline();
    const double turn = geometry::normalizeAngle(centerline.headingAt(centerline.length()) -
                                                 centerline.headingAt(0.0));
    EXPECT_LE(turn, -25.0 * geometry::kPi / 180.0 + 1e-6) << scene.name;
    EXPECT_GE(turn, -40.0 * geometry::kPi / 180.0 - 1e-6) << scene.name;
    ASSERT_GE(scene.obstacles.size(), 1u);
    ASSERT_LE(scene.obstacles.size(), 2u);
    pairs += scene.obstacles.size() == 2u;
    for (const world::Obstacle& car : scene.obstacles) {
      ASSERT_TRUE(car.isMoving()) << scene.name;
      // Its near edge reaches 0.5-0.8 m over the centre line into our lane; it drives toward
      // the road's start and ends in its own lane.
      double deepest = 1e9;
      for (const world::TimedWaypoint& waypoint : car.path) {
        const auto at = scene.road.locate({waypoint.x, waypoint.y});
        deepest = std::min(deepest, at.lateral_m - 0.5 * car.width);
      }
      EXPECT_LE(deepest, -0.5 + 1e-6) << scene.name;
      EXPECT_GE(deepest, -0.8 - 1e-6) << scene.name;
      const auto first = scene.road.locate({car.path.front().x, car.path.front().y});
      const auto last = scene.road.locate({car.path.back().x, car.path.back().y});
      EXPECT_NEAR(last.lateral_m, scene.road.findLane("oncoming")->offset, 1e-6);
      EXPECT_GT(first.station_m, last.station_m) << scene.name;
    }
    EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::success) << scene.name;
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
  }
  EXPECT_GT(pairs, 0);
}

TEST(SceneGenerator, CyclistGroupsRideAFewMetresApartInOurLaneAndAreSlowTraffic) {
  for (const auto& scene : scenesOf(30, 25, "cyclist_group")) {
    std::vector<const world::Obstacle*> cyclists;
    for (const world::Obstacle& obstacle : scene.obstacles) {
      ASSERT_TRUE(obstacle.isMoving()) << scene.name;
      if (obstacle.type == world::ObstacleType::cyclist) cyclists.push_back(&obstacle);
    }
    ASSERT_GE(cyclists.size(), 2u) << scene.name;
    ASSERT_LE(cyclists.size(), 4u) << scene.name;
    for (std::size_t i = 0; i < cyclists.size(); ++i) {
      const world::Obstacle& rider = *cyclists[i];
      EXPECT_LT(rider.path.front().y, 0.0) << "in our lane";
      const double speed =
          (rider.path[1].x - rider.path[0].x) / (rider.path[1].t - rider.path[0].t);
      EXPECT_GE(speed, 2.0 - 1e-6) << scene.name;
      EXPECT_LE(speed, 4.0 + 1e-6) << scene.name;
      if (i == 0) continue;
      const double gap = rider.path.front().x - cyclists[i - 1]->path.front().x - rider.length;
      EXPECT_GE(gap, 3.0 - 1e-6) << scene.name;
      EXPECT_LE(gap, 10.0 + 1e-6) << scene.name;
    }
    EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::success) << scene.name;
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
  }
}

TEST(SceneGenerator, EndOnVehiclesStandInOurLaneNeverOverTheCentreLineAndAreLabelledBlocked) {
  for (const auto& scene : scenesOf(30, 25, "end_on_vehicles")) {
    ASSERT_GE(scene.obstacles.size(), 2u) << scene.name;
    ASSERT_LE(scene.obstacles.size(), 3u) << scene.name;
    for (const world::Obstacle& car : scene.obstacles) {
      ASSERT_FALSE(car.isMoving()) << scene.name;
      EXPECT_EQ(car.type, world::ObstacleType::car);
      EXPECT_LE(std::abs(geometry::normalizeAngle(car.pose.yaw)), 15.0 * geometry::kPi / 180.0);
      // Every corner of the turned box lies right of the centre line, in our lane or on the
      // shoulder.
      const double c = std::cos(car.pose.yaw), s = std::sin(car.pose.yaw);
      for (const double along : {-0.5 * car.length, 0.5 * car.length}) {
        for (const double across : {-0.5 * car.width, 0.5 * car.width}) {
          const geometry::Vec2 corner(car.pose.x + c * along - s * across,
                                      car.pose.y + s * along + c * across);
          EXPECT_LT(scene.road.locate(corner).lateral_m, -0.3) << scene.name;
          EXPECT_GT(scene.road.locate(corner).lateral_m, scene.road.edgeRight()) << scene.name;
        }
      }
    }
    EXPECT_EQ(scene.expect.baseline, world::ExpectedOutcome::failure) << scene.name;
    EXPECT_EQ(scene.expect.agentic, world::ExpectedOutcome::success) << scene.name;
    ASSERT_TRUE(scene.expect.failure_near.has_value());
    EXPECT_LT(scene.expect.failure_near->center.x(), scene.obstacles.front().pose.x);
  }
}

}  // namespace
}  // namespace p2p::eval
