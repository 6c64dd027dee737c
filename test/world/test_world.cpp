#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

// Two lanes and 1 m shoulders (edges 4.5 m from the centerline) along `points`.
Road twoLaneRoadAlong(std::vector<Vec2> points) {
  return Road(geometry::Polyline(std::move(points)),
              {{"ego", -1.75, 3.5, LaneDirection::forward},
               {"oncoming", 1.75, 3.5, LaneDirection::backward}},
              1.0);
}

constexpr double kDegree = kPi / 180.0;

// A sharp 45 degree left vertex at (60, 0) between a 60 m and a 140 m segment.
Road sharpLeftBend45() {
  return twoLaneRoadAlong(
      {{0.0, 0.0},
       {60.0, 0.0},
       {60.0 + 140.0 * std::cos(45 * kDegree), 140.0 * std::sin(45 * kDegree)}});
}

// The radius at which the arc of a sharp vertex passes 2 m inside it.
double radiusTwoMetresInside(double turn_rad) {
  return 2.0 / (1.0 / std::cos(0.5 * turn_rad) - 1.0);
}

TEST(Road, RoundsASharpVertexWithAnArcTwoMetresInsideIt) {
  const Road road = sharpLeftBend45();
  ASSERT_EQ(road.bends().size(), 1u);
  const Bend& bend = road.bends().front();
  const double radius = radiusTwoMetresInside(45 * kDegree);
  const double tangent = radius * std::tan(22.5 * kDegree);
  EXPECT_EQ(bend.vertex, 1u);
  EXPECT_NEAR(bend.radius_m, radius, 1e-9);
  EXPECT_NEAR(bend.radius_m, 24.27, 0.01);
  EXPECT_NEAR(bend.turn_rad, 45 * kDegree, 1e-9);
  EXPECT_NEAR(bend.center.x(), 60.0 - tangent, 1e-9);
  EXPECT_NEAR(bend.center.y(), radius, 1e-9);
  EXPECT_NEAR(bend.start_station_m, 60.0 - tangent, 1e-9);
  // The chords of the sampled arc are a little shorter than the arc.
  EXPECT_NEAR(bend.end_station_m - bend.start_station_m, radius * 45 * kDegree, 1e-3);
  // Every sample of the arc lies on the circle; the one halfway is 2 m inside the vertex.
  const auto& points = road.centerline().points();
  const auto& stations = road.centerline().stations();
  int on_arc = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (stations[i] < bend.start_station_m - 1e-9 || stations[i] > bend.end_station_m + 1e-9)
      continue;
    EXPECT_NEAR((points[i] - bend.center).norm(), radius, 1e-9) << "sample " << i;
    ++on_arc;
  }
  EXPECT_GE(on_arc, 46);
  const Vec2 halfway =
      bend.center + radius * Vec2(std::sin(22.5 * kDegree), -std::cos(22.5 * kDegree));
  EXPECT_NEAR((halfway - Vec2(60.0, 0.0)).norm(), 2.0, 1e-9);
  EXPECT_NEAR((road.centerline().pointAt(0.5 * (bend.start_station_m + bend.end_station_m)) -
               Vec2(60.0, 0.0))
                  .norm(),
              2.0, 2e-3);
  // The straights are kept: the rounded centerline ends where the given one does.
  EXPECT_NEAR((points.back() - road.givenCenterline().points().back()).norm(), 0.0, 1e-12);
  EXPECT_EQ(road.givenCenterline().points().size(), 3u);
}

TEST(Road, ShortSegmentsLimitTheRadiusToHalfTheirLength) {
  // 10 m segments: the arc may use 5 m of each, a tighter radius than 2 m inside the vertex.
  const Road road =
      twoLaneRoadAlong({{0.0, 0.0},
                        {10.0, 0.0},
                        {10.0 + 10.0 * std::cos(20 * kDegree), -10.0 * std::sin(20 * kDegree)}});
  ASSERT_EQ(road.bends().size(), 1u);
  EXPECT_NEAR(road.bends().front().radius_m, 5.0 / std::tan(10 * kDegree), 1e-9);
  EXPECT_NEAR(road.bends().front().turn_rad, -20 * kDegree, 1e-9);
  EXPECT_NEAR(road.bends().front().start_station_m, 5.0, 1e-9);
}

TEST(Road, RoundedCenterlineTurnsAtMostADegreeFromSegmentToSegment) {
  // An S-curve: 45 degrees left, then 45 degrees right 50 m on.
  const double diagonal = 50.0 * std::cos(45 * kDegree);
  const Road road = twoLaneRoadAlong(
      {{0.0, 0.0}, {50.0, 0.0}, {50.0 + diagonal, diagonal}, {180.0 + diagonal, diagonal}});
  ASSERT_EQ(road.bends().size(), 2u);
  EXPECT_NEAR(road.bends()[1].turn_rad, -45 * kDegree, 1e-9);
  const auto& points = road.centerline().points();
  double largest_turn = 0.0;
  double heading = 0.0;
  double lowest_heading = 0.0, highest_heading = 0.0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Vec2 in = points[i] - points[i - 1];
    const Vec2 out = points[i + 1] - points[i];
    const double turn = std::atan2(geometry::cross(in, out), in.dot(out));
    largest_turn = std::max(largest_turn, std::abs(turn));
    heading += turn;
    lowest_heading = std::min(lowest_heading, heading);
    highest_heading = std::max(highest_heading, heading);
  }
  EXPECT_LE(largest_turn, 1 * kDegree + 1e-9);
  EXPECT_NEAR(highest_heading, 45 * kDegree, 1e-9);
  EXPECT_NEAR(lowest_heading, 0.0, 1e-9);
  EXPECT_NEAR(heading, 0.0, 1e-9);
  // The given polyline turns by 45 degrees at once.
  EXPECT_NEAR(geometry::angleDifference(road.givenCenterline().headingAt(60.0),
                                        road.givenCenterline().headingAt(40.0)),
              45 * kDegree, 1e-9);
}

TEST(Road, StationAndOffsetRoundTripOnTheArc) {
  const Road road = sharpLeftBend45();
  const Bend& bend = road.bends().front();
  for (double station = bend.start_station_m; station <= bend.end_station_m; station += 0.37) {
    for (double lateral : {-4.0, -1.75, 0.0, 1.75, 4.0}) {
      const Vec2 point = road.centerline().offsetPoint(station, lateral);
      const geometry::PolylineProjection back = road.locate(point);
      // On the inside of a bend a point can project onto the next chord: its station then
      // moves by up to |lateral| * tan(1 degree).
      EXPECT_NEAR(back.station_m, station, std::abs(lateral) * std::tan(kDegree) + 1e-9)
          << "station " << station << ", lateral " << lateral;
      EXPECT_NEAR(back.lateral_m, lateral, 1e-3) << "station " << station;
      // Lanes follow the arc: left of the centerline is inside this left bend.
      EXPECT_NEAR((point - bend.center).norm(), bend.radius_m - lateral, 2e-3);
    }
  }
}

TEST(Road, LaneAtFollowsTheInsideAndOutsideOfARoundedBend) {
  const Road road = sharpLeftBend45();
  const Bend& bend = road.bends().front();
  // Along the bisector of the vertex, halfway round the arc.
  const Vec2 outward(std::sin(22.5 * kDegree), -std::cos(22.5 * kDegree));
  const auto at = [&](double radius) { return Vec2(bend.center + radius * outward); };

  const auto outside = road.laneAt(at(bend.radius_m + 1.75));
  ASSERT_TRUE(outside.has_value());
  EXPECT_EQ(outside->lane->id, "ego");
  // The chords lie up to 1 mm inside the arc.
  EXPECT_NEAR(outside->offset_from_center_m, 0.0, 2e-3);
  EXPECT_NEAR(outside->station_m, 0.5 * (bend.start_station_m + bend.end_station_m), 0.05);
  EXPECT_NEAR(outside->travel_heading_rad, 22.5 * kDegree, 0.5 * kDegree + 1e-9);

  const auto inside = road.laneAt(at(bend.radius_m - 1.0));
  ASSERT_TRUE(inside.has_value());
  EXPECT_EQ(inside->lane->id, "oncoming");
  EXPECT_NEAR(inside->offset_from_center_m, -0.75, 2e-3);
  EXPECT_NEAR(inside->travel_heading_rad, 22.5 * kDegree - kPi, 0.5 * kDegree + 1e-9);

  EXPECT_EQ(road.surfaceAt(at(bend.radius_m - 4.2)), Surface::shoulder);
  EXPECT_EQ(road.surfaceAt(at(bend.radius_m - 4.8)), Surface::off_road);
  EXPECT_EQ(road.surfaceAt(at(bend.radius_m + 4.2)), Surface::shoulder);
  EXPECT_EQ(road.surfaceAt(at(bend.radius_m + 4.8)), Surface::off_road);

  // The given vertex lies 2 m outside the rounded centerline: 0.25 m right of the ego
  // lane's centre, where the polyline would put it on the lane boundary.
  const auto vertex = road.laneAt({60.0, 0.0});
  ASSERT_TRUE(vertex.has_value());
  EXPECT_EQ(vertex->lane->id, "ego");
  EXPECT_NEAR(vertex->offset_from_center_m, -0.25, 2e-3);
}

TEST(Road, RoundsASharpVertexWideEnoughForEveryLanesCentreToKeepA12MetreRadius) {
  // 2 m inside a 90 degree vertex is a 4.83 m radius: 3.08 m at the inner lane's centre,
  // tighter than a car turns. The arc widens to 12 m + 1.75 m and passes 5.7 m inside it.
  const Road right_angle = twoLaneRoadAlong({{0.0, 0.0}, {70.0, 0.0}, {70.0, 110.0}});
  ASSERT_EQ(right_angle.bends().size(), 1u);
  const Bend& bend = right_angle.bends().front();
  EXPECT_NEAR(bend.radius_m, 13.75, 1e-9);
  EXPECT_NEAR(bend.start_station_m, 70.0 - 13.75, 1e-9);
  EXPECT_NEAR(bend.center.x(), 70.0 - 13.75, 1e-9);
  EXPECT_NEAR(bend.center.y(), 13.75, 1e-9);
  const auto inner = right_angle.laneAt(
      {70.0 - 13.75 + 12.0 * std::cos(kPi / 4), 13.75 - 12.0 * std::sin(kPi / 4)});
  ASSERT_TRUE(inner.has_value());
  EXPECT_EQ(inner->lane->id, "oncoming");
  EXPECT_NEAR(inner->offset_from_center_m, 0.0, 0.02);
  // 60 degrees: 2 m inside is 12.93 m, 11.18 m at the inner lane's centre; widened too.
  const Road sixty =
      twoLaneRoadAlong({{0.0, 0.0}, {70.0, 0.0}, {70.0 + 50.0, 100.0 * std::sin(60 * kDegree)}});
  ASSERT_EQ(sixty.bends().size(), 1u);
  EXPECT_GT(radiusTwoMetresInside(60 * kDegree), 12.9);
  EXPECT_NEAR(sixty.bends().front().radius_m, 13.75, 1e-9);
  // 45 degrees keeps its arc 2 m inside the vertex (24.27 m), as the polyline was written.
  EXPECT_NEAR(sharpLeftBend45().bends().front().radius_m, radiusTwoMetresInside(45 * kDegree),
              1e-9);
  // Segments too short for the wider arc limit it to half their length, as before.
  const Road short_segments = twoLaneRoadAlong({{0.0, 0.0}, {16.0, 0.0}, {16.0, 16.0}});
  EXPECT_NEAR(short_segments.bends().front().radius_m, 8.0, 1e-9);
}

TEST(Road, RefusesAVertexWithoutRoomForTheRoadsWidth) {
  // A right angle between 6 m segments leaves room for a 3 m radius; the edges lie 4.5 m out.
  try {
    twoLaneRoadAlong({{0.0, 0.0}, {6.0, 0.0}, {6.0, 6.0}});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "vertex 1 (6.00, 0.00): turns by 90.0 degrees with 6.0 m and 6.0 m segments, "
                 "which leaves room for an arc of 3.00 m radius, but the road's edges lie "
                 "4.50 m from the centerline (lengthen the segments or soften the bend)");
  }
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

TEST(Road, TheRoadDescribedFromItsOtherEndKeepsEveryPointInItsLane) {
  const Road road(
      geometry::Polyline({{0.0, 0.0}, {60.0, 0.0}, {100.0, 30.0}}),
      {{"east", -1.75, 3.5, LaneDirection::forward}, {"west", 1.75, 3.5, LaneDirection::backward}},
      1.0);
  const Road other = reversed(road);
  EXPECT_NEAR(other.length(), road.length(), 1e-6);
  EXPECT_NEAR(other.givenCenterline().points().front().x(), 100.0, 1e-12);
  EXPECT_EQ(other.findLane("east")->direction, LaneDirection::backward);
  EXPECT_DOUBLE_EQ(other.findLane("east")->offset, 1.75);
  for (const Vec2& point : {Vec2(20.0, -1.75), Vec2(20.0, 1.75), Vec2(85.0, 17.0)}) {
    const auto before = road.laneAt(point);
    const auto after = other.laneAt(point);
    ASSERT_TRUE(before && after);
    EXPECT_EQ(after->lane->id, before->lane->id);
    EXPECT_NEAR(
        std::abs(geometry::angleDifference(after->travel_heading_rad, before->travel_heading_rad)),
        0.0, 1e-6);
  }
}

}  // namespace
}  // namespace p2p::world
