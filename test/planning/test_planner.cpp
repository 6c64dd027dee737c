#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/planning/planner.hpp"
#include "prompts_to_pavement/world/collision.hpp"
#include "two_lane_road.hpp"

namespace p2p::planning {
namespace {

using geometry::Pose2D;

world::Obstacle makeObstacle(world::ObstacleType type, double x, double y, double yaw,
                             double length, double width) {
  world::Obstacle obstacle;
  obstacle.type = type;
  obstacle.pose = {x, y, yaw};
  obstacle.length = length;
  obstacle.width = width;
  obstacle.height = 1.5;
  return obstacle;
}

std::vector<geometry::OrientedBox> footprints(const std::vector<world::Obstacle>& obstacles) {
  std::vector<geometry::OrientedBox> boxes;
  for (const world::Obstacle& obstacle : obstacles) boxes.push_back(obstacle.footprintAt(0.0));
  return boxes;
}

// Ground truth: the car's real rectangle against the obstacle boxes and the road edges.
bool collidesInWorld(const Pose2D& pose, const world::Road& road,
                     const std::vector<world::Obstacle>& obstacles) {
  const geometry::OrientedBox car = world::VehicleParams{}.footprint().at(pose);
  return !world::findCollisions(car, obstacles, road, 0.0).empty();
}

constexpr double kQueryMargin_m = 0.25;

struct RandomQuery {
  Pose2D start;
  Pose2D goal;
  std::vector<world::Obstacle> obstacles;
};

// One to three obstacles, each in one lane, at least 18 m apart so that the other lane is
// open around each; start before and goal after them, anywhere across both lanes where the
// car is clear of the obstacles in the world and has some room to move in the (conservative)
// costmap: a pose touching the costmap's limit while heading out of it leaves no way in.
RandomQuery makeRandomQuery(std::mt19937& rng, const world::Road& road, Costmap& costmap) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double low, double high) { return low + (high - low) * unit(rng); };
  struct Shape {
    world::ObstacleType type;
    double length, width;
  };
  const Shape shapes[] = {{world::ObstacleType::car, 4.5, 1.8},
                          {world::ObstacleType::truck, 8.0, 2.5},
                          {world::ObstacleType::cone, 0.4, 0.4},
                          {world::ObstacleType::barrier, 2.0, 0.5}};
  RandomQuery query;
  const int count = 1 + static_cast<int>(unit(rng) * 3.0) % 3;
  for (int i = 0; i < count; ++i) {
    const Shape& shape = shapes[static_cast<int>(unit(rng) * 4.0) % 4];
    const double lane_center = unit(rng) < 0.5 ? -1.75 : 1.75;
    query.obstacles.push_back(makeObstacle(shape.type, 32.0 + 24.0 * i + between(-3.0, 3.0),
                                           lane_center + between(-0.4, 0.4), between(-0.1, 0.1),
                                           shape.length, shape.width));
  }
  costmap.markBoxes(footprints(query.obstacles));
  auto random_pose = [&](double x_low, double x_high) {
    for (;;) {
      const Pose2D pose{between(x_low, x_high), between(-2.3, 2.3), between(-0.3, 0.3)};
      if (!collidesInWorld(pose, road, query.obstacles) &&
          costmap.footprintMargin(pose) > kQueryMargin_m) {
        return pose;
      }
    }
  };
  query.start = random_pose(3.0, 18.0);
  query.goal = random_pose(98.0, 112.0);
  return query;
}

TEST(Planner, SolvesAtLeast99Of100RandomQueriesWithPathsFreeInTheRealWorld) {
  const world::Road road = test::makeTwoLaneRoad(120.0);
  // A generous budget: the few queries that reach the OMPL fallback must not fail because a
  // loaded CI machine stretched the wall clock (the benchmark measures the time).
  PlannerSettings settings;
  settings.time_budget_ms = 2000.0;
  const Planner planner(settings, &road);
  std::mt19937 rng(2024);
  int solved = 0;
  int by_lattice = 0;
  std::string unsolved;
  for (int query_index = 0; query_index < 100; ++query_index) {
    Costmap costmap = test::makeTwoLaneCostmap(road);
    costmap.setLanePolicy(LanePolicy::allow_oncoming);
    const RandomQuery query = makeRandomQuery(rng, road, costmap);
    const PlanResult result = planner.plan(query.start, query.goal, costmap);
    if (!result.ok()) {
      unsolved += "query " + std::to_string(query_index) + ": " + result.failure().message + "\n";
      continue;
    }
    ++solved;
    by_lattice += result.stage() == PlanStage::lane_lattice ? 1 : 0;
    const std::vector<Pose2D>& poses = result.path().poses;
    ASSERT_GE(poses.size(), 2u);
    EXPECT_NEAR(poses.front().x, query.start.x, 1e-9);
    EXPECT_NEAR(poses.back().x, query.goal.x, 1e-9);
    EXPECT_NEAR(poses.back().yaw, query.goal.yaw, 1e-9);
    for (size_t i = 0; i < poses.size(); ++i) {
      ASSERT_FALSE(collidesInWorld(poses[i], road, query.obstacles))
          << "query " << query_index << ", pose " << i << " (" << poses[i].x << ", " << poses[i].y
          << ")";
      if (i > 0) {
        ASSERT_LE(std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y), 0.5)
            << "poses too far apart to check the footprint between them";
      }
    }
  }
  RecordProperty("solved", solved);
  RecordProperty("solved_by_lane_lattice", by_lattice);
  EXPECT_GE(solved, 99) << unsolved;
  EXPECT_GE(by_lattice, 90) << "road-shaped queries should not need the OMPL fallback";
}

class PlannerFailures : public ::testing::Test {
 protected:
  world::Road road_ = test::makeTwoLaneRoad(100.0);
  Costmap costmap_ = test::makeTwoLaneCostmap(road_);
  PlannerSettings settings_ = [] {
    PlannerSettings settings;
    settings.ompl_max_iterations = 300;
    return settings;
  }();
  Planner planner_{settings_, &road_};
  const Pose2D start_{10.0, -1.75, 0.0};
};

TEST_F(PlannerFailures, StartInsideAnObstacleIsStartInCollision) {
  costmap_.markBoxes({{{11.0, -1.75}, 0.0, 1.0, 1.0}});
  const PlanResult result = planner_.plan(start_, {80.0, -1.75, 0.0}, costmap_);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.failure().kind, PlanFailureKind::start_in_collision);
  EXPECT_NE(result.failure().message.find("start (10.00, -1.75, yaw 0.00)"), std::string::npos)
      << result.failure().message;
}

/// The first pose of `path` from which on every pose is free under the costmap's policy.
std::size_t firstPoseBackInPolicy(const Path& path, const Costmap& costmap) {
  std::size_t first = path.poses.size();
  while (first > 0 && costmap.isFootprintFree(path.poses[first - 1])) --first;
  return first;
}

TEST(PlannerBackIntoPolicy, AStartOverTheShouldersLineUnderKeepLaneDrivesBackIntoTheLaneThenOn) {
  // A 2 m shoulder: the car stood aside on it (for a car cutting in), its right side 0.75 m
  // over the lane's edge: not drivable under keep_lane, clear under allow_shoulder.
  const world::Road road(geometry::Polyline({{0.0, 0.0}, {100.0, 0.0}}),
                         {{"ego", -1.75, 3.5, world::LaneDirection::forward},
                          {"oncoming", 1.75, 3.5, world::LaneDirection::backward}},
                         2.0);
  const Costmap costmap = test::makeTwoLaneCostmap(road);
  PlannerSettings settings;
  settings.ompl_max_iterations = 300;
  const Planner planner(settings, &road);
  const Pose2D aside{10.0, -3.4, -0.05};
  ASSERT_FALSE(costmap.isFootprintFree(aside));
  const PlanResult result = planner.plan(aside, {80.0, -1.75, 0.0}, costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  const Path& path = result.path();
  EXPECT_DOUBLE_EQ(path.poses.front().x, aside.x);
  EXPECT_DOUBLE_EQ(path.poses.front().y, aside.y);
  EXPECT_NEAR(path.poses.back().x, 80.0, 1e-6);
  const std::size_t back = firstPoseBackInPolicy(path, costmap);
  ASSERT_LT(back, path.poses.size());
  EXPECT_LE(path.poses[back].x, aside.x + Planner::kRejoinAheadMax_m)
      << "back in the lane within the rejoin stretch, and in it from there on";
  for (const Pose2D& pose : path.poses) EXPECT_GE(pose.y, aside.y - 0.2) << "no further out";

  // A post on the shoulder beside it: the start touches an obstacle, whatever the policy.
  Costmap with_post = costmap;
  with_post.markBoxes({{{12.0, -4.2}, 0.0, 1.0, 0.6}});
  const PlanResult touching = planner.plan(aside, {80.0, -1.75, 0.0}, with_post);
  ASSERT_FALSE(touching.ok());
  EXPECT_EQ(touching.failure().kind, PlanFailureKind::start_in_collision);
}

TEST_F(PlannerFailures, AStartOverTheCentreLineUnderKeepLaneDrivesBackIntoItsOwnLane) {
  const Pose2D over{10.0, -0.4, 0.1};
  ASSERT_FALSE(costmap_.isFootprintFree(over));
  const PlanResult result = planner_.plan(over, {80.0, -1.75, 0.0}, costmap_);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  const std::size_t back = firstPoseBackInPolicy(result.path(), costmap_);
  ASSERT_LT(back, result.path().poses.size());
  EXPECT_LE(result.path().poses[back].x, over.x + Planner::kRejoinAheadMax_m);
}

TEST_F(PlannerFailures, GoalOnAnObstacleIsGoalInCollision) {
  costmap_.markBoxes({{{80.0, -1.75}, 0.0, 4.5, 1.8}});
  const PlanResult result = planner_.plan(start_, {79.0, -1.75, 0.0}, costmap_);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.failure().kind, PlanFailureKind::goal_in_collision);
  EXPECT_NE(result.failure().message.find("goal (79.00, -1.75"), std::string::npos);
}

TEST_F(PlannerFailures, GoalInTheOncomingLaneUnderKeepLaneIsOffTheDrivableArea) {
  const PlanResult result = planner_.plan(start_, {80.0, 1.75, 0.0}, costmap_);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.failure().kind, PlanFailureKind::goal_off_drivable_area);
  EXPECT_NE(result.failure().message.find("keep_lane"), std::string::npos);

  costmap_.setLanePolicy(LanePolicy::allow_oncoming);
  EXPECT_TRUE(planner_.plan(start_, {80.0, 1.75, 0.0}, costmap_).ok());
  const PlanResult off_road = planner_.plan(start_, {80.0, 6.0, 0.0}, costmap_);
  ASSERT_FALSE(off_road.ok());
  EXPECT_EQ(off_road.failure().kind, PlanFailureKind::goal_off_drivable_area);
}

TEST_F(PlannerFailures, BlockedEgoLaneUnderKeepLaneHasNoPathWithinBudget) {
  costmap_.markBoxes({{{60.0, -1.75}, 0.0, 10.0, 2.5}});
  const PlanResult result = planner_.plan(start_, {90.0, -1.75, 0.0}, costmap_);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.failure().kind, PlanFailureKind::no_path_within_budget);
  EXPECT_NE(result.failure().message.find(
                "under keep_lane: the space free for the car's footprint around the start "
                "does not reach the goal"),
            std::string::npos)
      << result.failure().message;

  costmap_.setLanePolicy(LanePolicy::allow_oncoming);
  const PlanResult passing = planner_.plan(start_, {90.0, -1.75, 0.0}, costmap_);
  ASSERT_TRUE(passing.ok()) << passing.failure().message;
  double max_left = -10.0;
  for (const Pose2D& pose : passing.path().poses) max_left = std::max(max_left, pose.y);
  EXPECT_GT(max_left, 1.0) << "the path passes the truck in the oncoming lane";
}

TEST_F(PlannerFailures, ARepeatedQueryOverAnUnchangedCostmapIsAnsweredWithoutASearch) {
  // A truck closes the lane under keep_lane: no search finds a path.
  costmap_.markBoxes({{{60.0, -1.75}, 0.0, 10.0, 2.5}});
  const Planner planner(settings_, &road_);
  const Pose2D beyond{90.0, -1.75, 0.0};
  const PlanResult first = planner.plan(start_, beyond, costmap_);
  ASSERT_FALSE(first.ok());
  EXPECT_EQ(planner.repeatedQueries(), 0u);
  const PlanResult again = planner.plan(start_, beyond, costmap_);
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.failure().message, first.failure().message);
  EXPECT_EQ(planner.repeatedQueries(), 1u);

  // Another goal is searched; then both are remembered (a pass tries several goals beside a
  // blockage at each replan).
  EXPECT_TRUE(planner.plan(start_, {40.0, -1.75, 0.0}, costmap_).ok());
  EXPECT_EQ(planner.repeatedQueries(), 1u);
  EXPECT_FALSE(planner.plan(start_, beyond, costmap_).ok());
  EXPECT_TRUE(planner.plan(start_, {40.0, -1.75, 0.0}, costmap_).ok());
  EXPECT_EQ(planner.repeatedQueries(), 3u);
  // A moved start, a changed costmap: searched again.
  EXPECT_FALSE(planner.plan({start_.x + 1e-6, start_.y, start_.yaw}, beyond, costmap_).ok());
  costmap_.markBoxes({{{30.0, -1.75}, 0.0, 1.0, 1.0}});
  EXPECT_FALSE(planner.plan({start_.x + 1e-6, start_.y, start_.yaw}, beyond, costmap_).ok());
  EXPECT_EQ(planner.repeatedQueries(), 3u);
  const Planner copy = planner;
  EXPECT_FALSE(copy.plan({start_.x + 1e-6, start_.y, start_.yaw}, beyond, costmap_).ok());
  EXPECT_EQ(planner.repeatedQueries(), 4u) << "copies share what they answered";
}

TEST_F(PlannerFailures, TheOldestOfMoreRememberedQueriesThanItKeepsIsSearchedAgain) {
  costmap_.markBoxes({{{60.0, -1.75}, 0.0, 10.0, 2.5}});
  const Planner planner(settings_, &road_);
  // 33 goals short of the truck, 0.5 m apart: one more than the planner remembers.
  for (int i = 0; i <= 32; ++i) {
    ASSERT_TRUE(planner.plan(start_, {30.0 + 0.5 * i, -1.75, 0.0}, costmap_).ok()) << i;
  }
  EXPECT_EQ(planner.repeatedQueries(), 0u);
  EXPECT_TRUE(planner.plan(start_, {30.5, -1.75, 0.0}, costmap_).ok());
  EXPECT_EQ(planner.repeatedQueries(), 1u) << "the second goal is still remembered";
  EXPECT_TRUE(planner.plan(start_, {30.0, -1.75, 0.0}, costmap_).ok());
  EXPECT_EQ(planner.repeatedQueries(), 1u) << "the first was forgotten";
}

TEST_F(PlannerFailures, AQueryTheWallTimeCutShortIsSearchedAgain) {
  settings_.time_budget_ms = 0.0;
  const Planner planner(settings_, &road_);
  const Pose2D behind{2.0, -1.75, 0.0};
  for (int i = 0; i < 2; ++i) {
    const PlanResult result = planner.plan(start_, behind, costmap_);
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.failure().kind, PlanFailureKind::no_path_within_budget);
  }
  EXPECT_EQ(planner.repeatedQueries(), 0u);
}

TEST(Planner, OpenRoadUnderKeepLaneStaysOnTheLaneCentre) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  const Costmap costmap = test::makeTwoLaneCostmap(road);
  const Planner planner(PlannerSettings{}, &road);
  const PlanResult result = planner.plan({10.0, -1.75, 0.0}, {90.0, -1.75, 0.0}, costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  EXPECT_EQ(result.stage(), PlanStage::lane_lattice);
  EXPECT_NEAR(result.path().length(), 80.0, 0.01);
  for (const Pose2D& pose : result.path().poses) {
    EXPECT_NEAR(pose.y, -1.75, 1e-6);
    EXPECT_NEAR(pose.yaw, 0.0, 1e-6);
  }
}

TEST(Planner, TheMapsBackwardLaneIsPlannedOnTheLaneLatticeToo) {
  // The car drives the lane at +1.75 against the centerline (toward -x).
  const world::Road road = test::makeTwoLaneRoad(100.0);
  const Costmap costmap = makeRoadCostmap(road, 0.2, footprintOf(world::VehicleParams{}), {},
                                          world::LaneDirection::backward);
  const Planner planner(PlannerSettings{}, &road);
  const PlanResult result =
      planner.plan({90.0, 1.75, geometry::kPi}, {10.0, 1.75, geometry::kPi}, costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  EXPECT_EQ(result.stage(), PlanStage::lane_lattice);
  EXPECT_NEAR(result.path().length(), 80.0, 0.01);
  EXPECT_NEAR(result.path().poses.front().x, 90.0, 1e-6);
  EXPECT_NEAR(result.path().poses.back().x, 10.0, 1e-6);
  for (const Pose2D& pose : result.path().poses) {
    EXPECT_NEAR(pose.y, 1.75, 1e-6);
    EXPECT_NEAR(std::abs(pose.yaw), geometry::kPi, 1e-6);
  }
}

TEST(Planner, AShortQueryTowardMinusXWithAHeadingJustAbovePiIsSolvedByTheOmplFallback) {
  // 5 m along the backward lane: too short for the lattice; 3.1416 is how a file writes pi.
  const world::Road road = test::makeTwoLaneRoad(100.0);
  const Costmap costmap = makeRoadCostmap(road, 0.2, footprintOf(world::VehicleParams{}), {},
                                          world::LaneDirection::backward);
  const Planner planner(PlannerSettings{}, &road);
  const PlanResult result = planner.plan({50.0, 1.75, -3.13}, {45.0, 1.75, 3.1416}, costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  EXPECT_EQ(result.stage(), PlanStage::ompl);
  EXPECT_NEAR(result.path().poses.back().x, 45.0, 0.05);
}

TEST(Planner, ATruckInTheMapsBackwardLaneIsPassedOnTheLaneLattice) {
  const world::Road road = test::makeTwoLaneRoad(200.0);
  Costmap costmap = makeRoadCostmap(road, 0.2, footprintOf(world::VehicleParams{}), {},
                                    world::LaneDirection::backward);
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  const std::vector<world::Obstacle> obstacles = {
      makeObstacle(world::ObstacleType::truck, 120.0, 1.75, geometry::kPi, 10.0, 2.5)};
  costmap.markBoxes(footprints(obstacles));
  const Planner planner(PlannerSettings{}, &road);
  const PlanResult result =
      planner.plan({150.0, 1.75, geometry::kPi}, {90.0, 1.75, geometry::kPi}, costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  EXPECT_EQ(result.stage(), PlanStage::lane_lattice);
  for (const Pose2D& pose : result.path().poses) {
    ASSERT_FALSE(collidesInWorld(pose, road, obstacles)) << "(" << pose.x << ", " << pose.y << ")";
  }
}

TEST(Planner, PassesABlockageOnACurvedRoad) {
  // A quarter circle of 80 m radius, sampled every 2 degrees.
  std::vector<geometry::Vec2> centerline;
  for (int degrees = 0; degrees <= 90; degrees += 2) {
    const double angle = degrees * geometry::kPi / 180.0;
    centerline.emplace_back(80.0 * std::sin(angle), 80.0 * (1.0 - std::cos(angle)));
  }
  const world::Road road(geometry::Polyline(centerline),
                         {{"ego", -1.75, 3.5, world::LaneDirection::forward},
                          {"oncoming", 1.75, 3.5, world::LaneDirection::backward}},
                         1.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  const Pose2D blockage = road.lanePoseAt(*road.findLane("ego"), 60.0);
  const std::vector<world::Obstacle> obstacles = {
      makeObstacle(world::ObstacleType::truck, blockage.x, blockage.y, blockage.yaw, 8.0, 2.5)};
  costmap.markBoxes(footprints(obstacles));
  const Planner planner(PlannerSettings{}, &road);
  const Pose2D start = road.lanePoseAt(*road.findLane("ego"), 10.0);
  const Pose2D goal = road.lanePoseAt(*road.findLane("ego"), 115.0);
  const PlanResult result = planner.plan(start, goal, costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  EXPECT_EQ(result.stage(), PlanStage::lane_lattice);
  for (const Pose2D& pose : result.path().poses) {
    ASSERT_FALSE(collidesInWorld(pose, road, obstacles)) << "(" << pose.x << ", " << pose.y << ")";
  }
}

constexpr double kDegree = geometry::kPi / 180.0;

world::Road twoLaneRoadAlong(std::vector<geometry::Vec2> points) {
  return world::Road(geometry::Polyline(std::move(points)),
                     {{"ego", -1.75, 3.5, world::LaneDirection::forward},
                      {"oncoming", 1.75, 3.5, world::LaneDirection::backward}},
                     1.0);
}

// Sharp vertices as a scenario file gives them; the road rounds them.
world::Road sharpBend(double turn_deg) {
  const double turn = turn_deg * kDegree;
  return twoLaneRoadAlong(
      {{0.0, 0.0}, {60.0, 0.0}, {60.0 + 140.0 * std::cos(turn), 140.0 * std::sin(turn)}});
}

world::Road sharpSCurve(double turn_deg) {
  const double turn = turn_deg * kDegree;
  const geometry::Vec2 second(50.0 + 50.0 * std::cos(turn), 50.0 * std::sin(turn));
  return twoLaneRoadAlong({{0.0, 0.0}, {50.0, 0.0}, second, second + geometry::Vec2(130.0, 0.0)});
}

// The lane a pose is in, or "" off the lanes.
std::string laneOf(const world::Road& road, const Pose2D& pose) {
  const auto match = road.laneAt({pose.x, pose.y});
  return match ? match->lane->id : "";
}

// A path that keeps the ego lane: along it, with the car's body centred on it: every
// circle of the footprint's cover within `tolerance` of the lane's centre (on a bend the
// rear axle lies inside the centre, so that the front does not swing out of the lane).
void expectFollowsTheEgoLane(const world::Road& road, const Path& path, double tolerance_m,
                             double heading_tolerance_rad = 0.05) {
  const CircleCover cover =
      coverWithCircles(footprintOf(world::VehicleParams{}), CostmapSettings{}.footprint_circles);
  for (const Pose2D& pose : path.poses) {
    const auto match = road.laneAt({pose.x, pose.y});
    ASSERT_TRUE(match.has_value()) << "(" << pose.x << ", " << pose.y << ")";
    EXPECT_EQ(match->lane->id, "ego") << "(" << pose.x << ", " << pose.y << ")";
    for (const double offset : cover.offsets_m) {
      const auto circle =
          road.laneAt(geometry::position(pose) + offset * geometry::headingVector(pose.yaw));
      ASSERT_TRUE(circle.has_value());
      EXPECT_LT(std::abs(circle->offset_from_center_m), tolerance_m)
          << "(" << pose.x << ", " << pose.y << "), circle " << offset << " m ahead";
    }
    EXPECT_LT(std::abs(geometry::angleDifference(pose.yaw, match->travel_heading_rad)),
              heading_tolerance_rad)
        << "(" << pose.x << ", " << pose.y << ")";
  }
}

TEST(Planner, LaneLatticeFollowsASharp45DegreeBendRoundedByTheRoad) {
  const world::Road road = sharpBend(45.0);
  const Costmap costmap = test::makeTwoLaneCostmap(road);
  const Planner planner(PlannerSettings{}, &road);
  const world::Lane& ego = *road.findLane("ego");
  const PlanResult result =
      planner.plan(road.lanePoseAt(ego, 10.0), road.lanePoseAt(ego, 150.0), costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  // The lattice needs no random search, so the OMPL iteration budget is left untouched.
  EXPECT_EQ(result.stage(), PlanStage::lane_lattice);
  // The cover's front circle, 3.2 m ahead of the rear axle, would lie 0.20 m outside a rear
  // axle on the lane's centre (26 m radius); with the body centred, 0.10 m either way on
  // the arc and up to 0.15 m at its tangent points, where the shift has only begun.
  expectFollowsTheEgoLane(road, result.path(), 0.16);
  for (const Pose2D& pose : result.path().poses) EXPECT_TRUE(costmap.isFootprintFree(pose));
}

TEST(Planner, LaneLatticeDrivesSharp60And90DegreeVerticesWithTheCarsBodyInTheLane) {
  // Rounded to 13.75 m: our lane's centre at 12 m on the right turn, 15.5 m on the left one.
  // A rear axle on the lane's centre would swing the front circle 0.43 m out (0.33 m): its
  // footprint over the lane line, and keep_lane found no path. Centred, the circles stay
  // within 0.21 m on the arc and 0.33 m at its tangent points.
  for (const double turn_deg : {-90.0, -60.0, 60.0, 90.0}) {
    const double turn = turn_deg * kDegree;
    const world::Road road = twoLaneRoadAlong(
        {{0.0, 0.0}, {70.0, 0.0}, {70.0 + 110.0 * std::cos(turn), 110.0 * std::sin(turn)}});
    ASSERT_NEAR(road.bends().front().radius_m, 13.75, 1e-9);
    const Costmap costmap = test::makeTwoLaneCostmap(road);
    const Planner planner(PlannerSettings{}, &road);
    const world::Lane& ego = *road.findLane("ego");
    const PlanResult result =
        planner.plan(road.lanePoseAt(ego, 10.0), road.lanePoseAt(ego, 140.0), costmap);
    ASSERT_TRUE(result.ok()) << turn_deg << ": " << result.failure().message;
    EXPECT_EQ(result.stage(), PlanStage::lane_lattice) << turn_deg;
    // The rear axle's shift ramps in over the footprint's length: up to 0.03 rad of heading
    // beside the lane's on a 12 m radius.
    expectFollowsTheEgoLane(road, result.path(), 0.34, 0.07);
    for (const Pose2D& pose : result.path().poses) {
      EXPECT_TRUE(costmap.isFootprintFree(pose))
          << turn_deg << ": (" << pose.x << ", " << pose.y << ")";
    }
  }
}

TEST(Planner, LaneLatticeFollowsASharpSCurve) {
  const world::Road road = sharpSCurve(45.0);
  const Costmap costmap = test::makeTwoLaneCostmap(road);
  const Planner planner(PlannerSettings{}, &road);
  const world::Lane& ego = *road.findLane("ego");
  const PlanResult result =
      planner.plan(road.lanePoseAt(ego, 10.0), road.lanePoseAt(ego, 170.0), costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  EXPECT_EQ(result.stage(), PlanStage::lane_lattice);
  expectFollowsTheEgoLane(road, result.path(), 0.18);
}

TEST(Planner, OmplFallbackStraightensACarStandingAskewOnASharp45DegreeBend) {
  // 0.7 rad off the lane's heading is more than the lattice takes; the fallback's 2000
  // RRTConnect iterations must do (the wall budget is lifted so that only they bound it).
  const world::Road road = sharpBend(45.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  PlannerSettings settings;
  settings.time_budget_ms = 60000.0;
  const Planner planner(settings, &road);
  const world::Lane& ego = *road.findLane("ego");
  for (double station : {45.0, 55.0, 65.0}) {
    Pose2D start = road.lanePoseAt(ego, station);
    start.yaw += 0.7;
    const Pose2D goal = road.lanePoseAt(ego, station + 30.0);
    const PlanResult result = planner.plan(start, goal, costmap);
    ASSERT_TRUE(result.ok()) << "station " << station << ": " << result.failure().message;
    EXPECT_EQ(result.stage(), PlanStage::ompl);
    EXPECT_NEAR(result.path().poses.back().x, goal.x, 1e-6);
    EXPECT_NEAR(result.path().poses.back().y, goal.y, 1e-6);
    for (const Pose2D& pose : result.path().poses) {
      ASSERT_FALSE(collidesInWorld(pose, road, {})) << "(" << pose.x << ", " << pose.y << ")";
      EXPECT_TRUE(costmap.isFootprintFree(pose)) << "(" << pose.x << ", " << pose.y << ")";
    }
  }
}

TEST(Planner, ChangesLaneOnASharp45DegreeBend) {
  // The oncoming lane taken in our direction, as ChangeLane does under allow_oncoming: the
  // change starts on the straight and ends after the arc.
  const world::Road road = sharpBend(45.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  const Planner planner(PlannerSettings{}, &road);
  const Pose2D start = road.lanePoseAt(*road.findLane("ego"), 40.0);
  Pose2D goal = road.lanePoseAt(*road.findLane("oncoming"), 80.0);
  goal.yaw = geometry::normalizeAngle(goal.yaw + geometry::kPi);
  const PlanResult result = planner.plan(start, goal, costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  EXPECT_EQ(result.stage(), PlanStage::lane_lattice);
  const Path& path = result.path();
  EXPECT_EQ(laneOf(road, path.poses.front()), "ego");
  EXPECT_EQ(laneOf(road, path.poses.back()), "oncoming");
  for (std::size_t i = 0; i < path.poses.size(); ++i) {
    const Pose2D& pose = path.poses[i];
    ASSERT_FALSE(collidesInWorld(pose, road, {})) << "(" << pose.x << ", " << pose.y << ")";
    EXPECT_NE(laneOf(road, pose), "") << "(" << pose.x << ", " << pose.y << ")";
    if (i > 0) {
      const Pose2D& before = path.poses[i - 1];
      EXPECT_LT(std::abs(geometry::angleDifference(pose.yaw, before.yaw)), 0.05)
          << "(" << pose.x << ", " << pose.y << ")";
    }
  }
}

TEST(Planner, PassesATruckOnASharp45DegreeBend) {
  const world::Road road = sharpBend(45.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  const world::Lane& ego = *road.findLane("ego");
  const world::Bend& bend = road.bends().front();
  const double truck_station = 0.5 * (bend.start_station_m + bend.end_station_m);
  const Pose2D truck = road.lanePoseAt(ego, truck_station);
  const std::vector<world::Obstacle> obstacles = {
      makeObstacle(world::ObstacleType::truck, truck.x, truck.y, truck.yaw, 10.0, 2.5)};
  costmap.markBoxes(footprints(obstacles));
  const Planner planner(PlannerSettings{}, &road);
  const PlanResult result =
      planner.plan(road.lanePoseAt(ego, 10.0), road.lanePoseAt(ego, 120.0), costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  EXPECT_EQ(result.stage(), PlanStage::lane_lattice);
  bool beside_the_truck = false;
  for (const Pose2D& pose : result.path().poses) {
    ASSERT_FALSE(collidesInWorld(pose, road, obstacles)) << "(" << pose.x << ", " << pose.y << ")";
    const auto match = road.laneAt({pose.x, pose.y});
    if (match && std::abs(match->station_m - truck_station) < 1.0) {
      EXPECT_EQ(match->lane->id, "oncoming");
      beside_the_truck = true;
    }
  }
  EXPECT_TRUE(beside_the_truck);
  EXPECT_EQ(laneOf(road, result.path().poses.back()), "ego");
}

TEST(Planner, GoalBehindTheCarIsSolvedByTheOmplFallback) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  const Costmap costmap = test::makeTwoLaneCostmap(road);
  const Planner planner(PlannerSettings{}, &road);
  const PlanResult result = planner.plan({40.0, -1.75, 0.0}, {25.0, -1.75, 0.0}, costmap);
  ASSERT_TRUE(result.ok()) << result.failure().message;
  EXPECT_EQ(result.stage(), PlanStage::ompl);
  for (const Pose2D& pose : result.path().poses) {
    EXPECT_FALSE(collidesInWorld(pose, road, {}));
    EXPECT_TRUE(costmap.isFootprintFree(pose));
  }
}

}  // namespace
}  // namespace p2p::planning
