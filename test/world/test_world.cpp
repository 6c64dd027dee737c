#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/world/collision.hpp"
#include "prompts_to_pavement/world/occupancy_grid.hpp"
#include "prompts_to_pavement/world/scenario.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::world {
namespace {

using geometry::kPi;

Scenario loadOrDie(const std::string& path) {
  Result<Scenario> result = loadScenario(std::string(P2P_SOURCE_DIR) + "/" + path);
  if (!result.ok()) throw std::runtime_error(result.error());
  return std::move(result).value();
}

const Scenario& fireTruck() {
  static const Scenario scenario = loadOrDie("config/scenarios/fire_truck_blockage.yaml");
  return scenario;
}

const Scenario& curved() {
  static const Scenario scenario = loadOrDie("test/world/scenarios/curved_road.yaml");
  return scenario;
}

// A point on the curved test road's bend: `angle` along the arc, `radius` from its centre.
Vec2 onBend(double angle_rad, double radius_m) {
  return {radius_m * std::sin(angle_rad), 50.0 - radius_m * std::cos(angle_rad)};
}

TEST(Road, StraightLaneLookupGivesLaneDirectionAndOffset) {
  const Road& road = fireTruck().road;
  const auto ego = road.laneAt({30.0, -1.0});
  ASSERT_TRUE(ego.has_value());
  EXPECT_EQ(ego->lane->id, "ego");
  EXPECT_EQ(ego->direction, LaneDirection::forward);
  EXPECT_NEAR(ego->offset_from_center_m, 0.75, 1e-12);
  EXPECT_NEAR(ego->station_m, 30.0, 1e-12);
  EXPECT_NEAR(ego->travel_heading_rad, 0.0, 1e-12);

  const auto oncoming = road.laneAt({30.0, 2.0});
  ASSERT_TRUE(oncoming.has_value());
  EXPECT_EQ(oncoming->lane->id, "oncoming");
  EXPECT_EQ(oncoming->index, 1u);
  EXPECT_NEAR(oncoming->offset_from_center_m, 0.25, 1e-12);
  EXPECT_NEAR(std::abs(oncoming->travel_heading_rad), kPi, 1e-12);
}

TEST(Road, StraightSurfacesAndEnds) {
  const Road& road = fireTruck().road;
  EXPECT_DOUBLE_EQ(road.edgeLeft(), 4.5);
  EXPECT_DOUBLE_EQ(road.edgeRight(), -4.5);
  EXPECT_EQ(road.surfaceAt({30.0, -4.0}), Surface::shoulder);
  EXPECT_EQ(road.surfaceAt({30.0, -4.6}), Surface::off_road);
  EXPECT_EQ(road.surfaceAt({-1.0, -1.75}), Surface::off_road);
  EXPECT_FALSE(road.laneAt({201.0, -1.75}).has_value());
  EXPECT_FALSE(road.isDrivable({30.0, -4.0}));
  EXPECT_TRUE(road.isDrivable({30.0, -4.0}, true));
}

TEST(Road, CurvedLaneLookupFollowsTheBend) {
  const Road& road = curved().road;
  const double bend = kPi / 4;
  const auto outer = road.laneAt(onBend(bend, 51.75));
  ASSERT_TRUE(outer.has_value());
  EXPECT_EQ(outer->lane->id, "right");
  EXPECT_NEAR(outer->offset_from_center_m, 0.0, 0.02);
  EXPECT_NEAR(outer->station_m, 50.0 * bend, 0.02);
  EXPECT_NEAR(outer->travel_heading_rad, bend, 0.02);

  const auto inner = road.laneAt(onBend(bend, 47.0));
  ASSERT_TRUE(inner.has_value());
  EXPECT_EQ(inner->lane->id, "left");
  EXPECT_NEAR(inner->offset_from_center_m, 1.25, 0.02);
  EXPECT_NEAR(inner->travel_heading_rad, bend - kPi, 0.02);

  EXPECT_EQ(road.surfaceAt(onBend(bend, 46.2)), Surface::shoulder);
  EXPECT_EQ(road.surfaceAt(onBend(bend, 45.0)), Surface::off_road);
  // After the bend the road runs north along x = 50.
  const auto north = road.laneAt({51.0, 80.0});
  ASSERT_TRUE(north.has_value());
  EXPECT_EQ(north->lane->id, "right");
  EXPECT_NEAR(north->travel_heading_rad, kPi / 2, 1e-9);
}

TEST(Road, LanePoseFacesTheLanesDirection) {
  const Road& road = fireTruck().road;
  const geometry::Pose2D pose = road.lanePoseAt(*road.findLane("oncoming"), 40.0);
  EXPECT_NEAR(pose.x, 40.0, 1e-12);
  EXPECT_NEAR(pose.y, 1.75, 1e-12);
  EXPECT_NEAR(std::abs(pose.yaw), kPi, 1e-12);
  EXPECT_EQ(road.findLane("bike"), nullptr);
}

TEST(OccupancyGrid, WorldCellRoundTrip) {
  const OccupancyGrid grid(Vec2(-2.0, -6.0), 0.2, 100, 60);
  const auto cell = grid.worldToCell({0.05, -5.95});
  ASSERT_TRUE(cell.has_value());
  EXPECT_EQ(*cell, (Cell{10, 0}));
  EXPECT_TRUE(grid.cellCenter({10, 0}).isApprox(Vec2(0.1, -5.9)));
  EXPECT_FALSE(grid.worldToCell({-2.01, 0.0}).has_value());
  EXPECT_EQ(grid.valueAt({100.0, 0.0}), cost::kLethal);
}

TEST(OccupancyGrid, RasterizesRoadSurfacesWithTheGivenCosts) {
  const Road& road = fireTruck().road;
  const OccupancyGrid keep_lane = rasterizeRoad(road, 0.2);
  EXPECT_EQ(keep_lane.width(), 1020);  // 200 m + 2 x 2 m margin
  EXPECT_EQ(keep_lane.height(), 65);   // 9 m of road + 2 x 2 m margin
  EXPECT_EQ(keep_lane.valueAt({30.0, -1.75}), cost::kFree);
  EXPECT_EQ(keep_lane.valueAt({30.0, 1.75}), cost::kLethal);
  EXPECT_EQ(keep_lane.valueAt({30.0, -4.0}), cost::kLethal);

  RoadCellCosts costs;
  costs.backward_lane = cost::kFree;
  costs.shoulder = 100;
  const OccupancyGrid permissive = rasterizeRoad(road, 0.2, costs);
  EXPECT_EQ(permissive.valueAt({30.0, 1.75}), cost::kFree);
  EXPECT_EQ(permissive.valueAt({30.0, -4.0}), 100);
  EXPECT_EQ(permissive.valueAt({30.0, -5.0}), cost::kLethal);
}

TEST(OccupancyGrid, RasterizesABoxByCellCentres) {
  OccupancyGrid grid(Vec2(0.0, -5.0), 0.5, 40, 20);
  grid.rasterizeBox({Vec2(10.0, 0.0), 0.0, 2.0, 1.0});
  const auto lethal = std::count(grid.data().begin(), grid.data().end(), cost::kLethal);
  EXPECT_EQ(lethal, 8);  // centres 9.25..10.75 x -0.25..0.25
  EXPECT_EQ(grid.valueAt({9.3, 0.2}), cost::kLethal);
  EXPECT_EQ(grid.valueAt({8.9, 0.2}), cost::kFree);
}

TEST(OccupancyGrid, RasterizesObstaclesWhereTheyAreAtTimeT) {
  OccupancyGrid grid = rasterizeRoad(fireTruck().road, 0.2, {cost::kFree, cost::kFree});
  rasterizeObstacles(grid, fireTruck().obstacles, 2.5);
  EXPECT_EQ(grid.valueAt({60.0, -1.75}), cost::kLethal);  // the truck
  EXPECT_EQ(grid.valueAt({130.0, 1.75}), cost::kLethal);  // the car, 20 m on
  EXPECT_EQ(grid.valueAt({150.0, 1.75}), cost::kFree);    // where the car started
}

TEST(Obstacle, MovesAtConstantSpeedAlongItsYaw) {
  const Obstacle& car = fireTruck().obstacles[1];
  const geometry::Pose2D pose = car.poseAt(2.5);
  EXPECT_NEAR(pose.x, 130.0, 1e-3);
  EXPECT_NEAR(pose.y, 1.75, 1e-3);
  EXPECT_TRUE(car.isMoving());
}

TEST(Obstacle, FollowsATimedPathAndHoldsItsEnds) {
  Obstacle pedestrian;
  pedestrian.type = ObstacleType::pedestrian;
  pedestrian.length = pedestrian.width = 0.5;
  pedestrian.path = {{40, -4, 1}, {40, -1, 4}, {42, -1, 6}};
  const geometry::Pose2D crossing = pedestrian.poseAt(2.5);
  EXPECT_NEAR(crossing.x, 40.0, 1e-12);
  EXPECT_NEAR(crossing.y, -2.5, 1e-12);
  EXPECT_NEAR(crossing.yaw, kPi / 2, 1e-12);
  EXPECT_NEAR(pedestrian.poseAt(5.0).x, 41.0, 1e-12);
  EXPECT_NEAR(pedestrian.poseAt(5.0).yaw, 0.0, 1e-12);
  EXPECT_NEAR(pedestrian.poseAt(0.0).y, -4.0, 1e-12);
  EXPECT_NEAR(pedestrian.poseAt(60.0).x, 42.0, 1e-12);
  const geometry::OrientedBox box = pedestrian.footprintAt(2.5);
  EXPECT_TRUE(box.center.isApprox(Vec2(40.0, -2.5)));
}

TEST(Obstacle, TypeNamesRoundTrip) {
  for (ObstacleType type : allObstacleTypes()) {
    EXPECT_EQ(parseObstacleType(toString(type)), type);
  }
  EXPECT_FALSE(parseObstacleType("tank").has_value());
}

TEST(Collision, CarBehindTheTruckIsClearUntilItsFrontReachesTheTruck) {
  const VehicleParams vehicle;
  const Scenario& scenario = fireTruck();
  // The truck's rear is at x = 55; the car's front is 3.8 m ahead of its rear axle.
  const auto clear = vehicle.footprint().at({51.1, -1.75, 0.0});
  EXPECT_TRUE(findCollisions(clear, scenario.obstacles, scenario.road, 0.0).empty());
  const auto touching = vehicle.footprint().at({51.3, -1.75, 0.0});
  const auto collisions = findCollisions(touching, scenario.obstacles, scenario.road, 0.0);
  ASSERT_EQ(collisions.size(), 1u);
  EXPECT_EQ(collisions[0].kind, Collision::Kind::obstacle);
  EXPECT_EQ(collisions[0].obstacle_index, 0u);
}

TEST(Collision, LeavingTheRoadEdgeIsACollision) {
  const VehicleParams vehicle;
  const Scenario& scenario = fireTruck();
  const auto on_shoulder = vehicle.footprint().at({30.0, -3.5, 0.0});
  EXPECT_TRUE(findCollisions(on_shoulder, scenario.obstacles, scenario.road, 0.0).empty());
  const auto over_edge = vehicle.footprint().at({30.0, -3.9, 0.0});
  const auto collisions = findCollisions(over_edge, scenario.obstacles, scenario.road, 0.0);
  ASSERT_EQ(collisions.size(), 1u);
  EXPECT_EQ(collisions[0].kind, Collision::Kind::road_edge);
}

TEST(Collision, MovingObstacleHitsOnlyWhenItArrives) {
  const VehicleParams vehicle;
  const Scenario& scenario = fireTruck();
  // Parked in the oncoming lane at x = 100: the car (from x = 150 at 8 m/s) reaches it at 5.9 s.
  const auto parked = vehicle.footprint().at({100.0, 1.75, kPi});
  EXPECT_FALSE(collidesWithObstacle(parked, scenario.obstacles, 0.0));
  EXPECT_FALSE(collidesWithObstacle(parked, scenario.obstacles, 5.7));
  EXPECT_TRUE(collidesWithObstacle(parked, scenario.obstacles, 6.5));
  EXPECT_FALSE(collidesWithObstacle(parked, scenario.obstacles, 8.0));
}

}  // namespace
}  // namespace p2p::world
