#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/planning/lane_fit.hpp"
#include "two_lane_road.hpp"

namespace p2p::planning {
namespace {

using geometry::Pose2D;

TEST(LanePolicy, ParsesEveryNameItPrints) {
  for (LanePolicy policy :
       {LanePolicy::keep_lane, LanePolicy::allow_oncoming, LanePolicy::allow_shoulder}) {
    EXPECT_EQ(parseLanePolicy(toString(policy)), policy);
  }
  EXPECT_EQ(parseLanePolicy("allow_everything"), std::nullopt);
}

TEST(FootprintCover, CirclesContainTheWholeRectangle) {
  const Footprint footprint;
  const CircleCover cover = coverWithCircles(footprint, 4, 1.0);
  ASSERT_EQ(cover.offsets_m.size(), 4u);
  for (double forward = -0.9; forward <= 3.8 + 1.0 + 1e-9; forward += 0.05) {
    for (double left = -0.95; left <= 0.95 + 1e-9; left += 0.05) {
      bool covered = false;
      for (double offset : cover.offsets_m) {
        covered |= std::hypot(forward - offset, left) <= cover.radius_m + 1e-9;
      }
      EXPECT_TRUE(covered) << "(" << forward << ", " << left << ")";
    }
  }
}

TEST(Costmap, OncomingLaneIsLethalUnderKeepLaneAndDrivableUnderAllowOncoming) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  const Pose2D in_oncoming_lane{50.0, 1.75, 0.0};
  const Pose2D in_ego_lane{50.0, -1.75, 0.0};

  EXPECT_EQ(costmap.lanePolicy(), LanePolicy::keep_lane);
  EXPECT_EQ(costmap.cellClass(50.0, 1.75), CellClass::oncoming_lane);
  EXPECT_TRUE(costmap.isLethal(50.0, 1.75));
  EXPECT_EQ(costmap.cost(50.0, 1.75), kLethalCost);
  EXPECT_FALSE(costmap.isFootprintFree(in_oncoming_lane));
  EXPECT_TRUE(costmap.isFootprintFree(in_ego_lane));

  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  EXPECT_FALSE(costmap.isLethal(50.0, 1.75));
  EXPECT_TRUE(costmap.isFootprintFree(in_oncoming_lane));
  EXPECT_TRUE(costmap.isFootprintFree(in_ego_lane));
  EXPECT_TRUE(costmap.isLethal(50.0, -4.0)) << "the shoulder stays lethal";
}

TEST(Costmap, ShoulderIsDrivableOnlyUnderAllowShoulderAndOffRoadNever) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  EXPECT_EQ(costmap.cellClass(50.0, -4.0), CellClass::shoulder);
  EXPECT_TRUE(costmap.isLethal(50.0, -4.0));
  costmap.setLanePolicy(LanePolicy::allow_shoulder);
  EXPECT_FALSE(costmap.isLethal(50.0, -4.0));
  EXPECT_TRUE(costmap.isLethal(50.0, 1.75)) << "allow_shoulder does not open the oncoming lane";
  EXPECT_TRUE(costmap.isLethal(50.0, -5.0)) << "beyond the shoulder is off road";
  EXPECT_TRUE(costmap.isLethal(-1.0, -1.75)) << "before the road's start is off road";
}

/// Two lanes of `lane_width_m` with 1 m shoulders, ours right of the centerline.
world::Road twoLaneRoadOfWidth(double lane_width_m) {
  return world::Road(
      geometry::Polyline({{0.0, 0.0}, {100.0, 0.0}}),
      {{"ego", -0.5 * lane_width_m, lane_width_m, world::LaneDirection::forward},
       {"oncoming", 0.5 * lane_width_m, lane_width_m, world::LaneDirection::backward}},
      1.0);
}

TEST(LaneFit, TolerancesFollowTheRoomTheLaneLeavesBesideTheCar) {
  // A 1.9 m car: half the room beside it on each side, the in-lane tolerance at most 0.3 m.
  EXPECT_NEAR(sideOverLineOffset(3.5, 1.9), 0.4, 1e-12);
  EXPECT_NEAR(sideOverLineOffset(3.0, 1.9), 0.275, 1e-12);
  EXPECT_NEAR(sideOverLineOffset(2.75, 1.9), 0.2125, 1e-12);
  EXPECT_NEAR(inLaneTolerance(3.75, 1.9), 0.3, 1e-12);
  EXPECT_NEAR(inLaneTolerance(3.5, 1.9), 0.3, 1e-12);
  EXPECT_NEAR(inLaneTolerance(3.0, 1.9), 0.275, 1e-12);
  EXPECT_NEAR(inLaneTolerance(2.75, 1.9), 0.2125, 1e-12);
  EXPECT_NEAR(inLaneTolerance(3.0, 2.5), 0.125, 1e-12) << "a wider car has less room";
  EXPECT_EQ(inLaneTolerance(1.8, 1.9), 0.0) << "a lane narrower than the car has none";
}

TEST(LaneFit, OnlyLanesTooNarrowForTheCoverReachBeyondTheirEdges) {
  const Footprint footprint;
  const CircleCover cover = coverWithCircles(footprint, 4);
  // The cover's 1.117 m radius, 0.28 m of discretisation and half a 0.2 m cell nearly fit a
  // 3.5 m lane with the car 0.3 m off its centre: less than half a cell more, so no cell of
  // it changes (ThreeAndAHalfMetreLanesKeepTheirEdgesWhereTheMapHasThem).
  EXPECT_EQ(laneEdgeAllowance(3.75, footprint, cover, 0.2), 0.0);
  EXPECT_LT(laneEdgeAllowance(3.5, footprint, cover, 0.2), 0.1);
  const double reach = cover.radius_m + (std::sqrt(2.0) + 0.5) * 0.2;
  EXPECT_NEAR(laneEdgeAllowance(3.0, footprint, cover, 0.2), 0.275 + reach - 1.5, 1e-12);
  EXPECT_NEAR(laneEdgeAllowance(2.75, footprint, cover, 0.2), 0.2125 + reach - 1.375, 1e-12);
  EXPECT_GT(laneEdgeAllowance(3.5, footprint, cover, 0.5), 0.0) << "coarser cells need more";
}

TEST(Costmap, TheCarCanStandWithinItsInLaneToleranceOfTheCentreOfEveryLaneWidth) {
  const Footprint footprint = footprintOf(world::VehicleParams{});
  for (const double width : {2.75, 3.0, 3.25, 3.5, 3.75}) {
    const world::Road road = twoLaneRoadOfWidth(width);
    Costmap costmap = makeRoadCostmap(road, 0.2, footprint);
    const double tolerance = inLaneTolerance(width, footprint.width_m);
    for (const LanePolicy policy : {LanePolicy::keep_lane, LanePolicy::allow_oncoming}) {
      costmap.setLanePolicy(policy);
      for (const double off : {-tolerance, 0.0, tolerance}) {
        for (const double x : {40.0, 40.1, 40.3}) {
          EXPECT_TRUE(costmap.isFootprintFree({x, -0.5 * width + off, 0.0}))
              << width << " m lanes, " << toString(policy) << ", " << off << " m off at x=" << x;
        }
      }
    }
    costmap.setLanePolicy(LanePolicy::allow_oncoming);
    EXPECT_TRUE(costmap.isFootprintFree({40.0, 0.5 * width, 0.0}))
        << "the centre of the " << width << " m pass lane";
    // Under keep_lane the car's side does not go over its lane's lines: 0.2 m over either,
    // the footprint test fails.
    costmap.setLanePolicy(LanePolicy::keep_lane);
    const double side = 0.5 * footprint.width_m;
    EXPECT_FALSE(costmap.isFootprintFree({40.0, 0.2 - side, 0.0})) << width;
    EXPECT_FALSE(costmap.isFootprintFree({40.0, -width - 0.2 + side, 0.0})) << width;
    EXPECT_TRUE(costmap.isLethal(40.0, 0.5 * width)) << "the oncoming lane's centre, " << width;
  }
}

TEST(Costmap, ThreeAndAHalfMetreLanesKeepTheirEdgesWhereTheMapHasThem) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  // Cell centres lie on the lane line and every 0.2 m from it: the first off the line on
  // either side is the map's.
  for (double y = 0.2; y < 3.5; y += 0.2) EXPECT_TRUE(costmap.isLethal(40.0, y)) << y;
  EXPECT_FALSE(costmap.isLethal(40.0, -0.2));
  for (double y = -4.4; y < -3.5; y += 0.2) EXPECT_TRUE(costmap.isLethal(40.0, y)) << y;
}

TEST(Costmap, BeamsMarkTheirHitAndClearWhatTheyPassThrough) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  const Eigen::Vector2d sensor(20.0, -1.75);
  costmap.updateObstacles(sensor, {{30.0, -1.75}}, 50.0);
  EXPECT_TRUE(costmap.isObstacle(30.0, -1.75));
  EXPECT_FLOAT_EQ(costmap.clearance(30.0, -1.75), 0.0f);
  EXPECT_FALSE(costmap.isFootprintFree({27.0, -1.75, 0.0}));

  // The obstacle moved 10 m on: the new beam crosses its old cell and clears it.
  costmap.updateObstacles(sensor, {{40.0, -1.75}}, 50.0);
  EXPECT_FALSE(costmap.isObstacle(30.0, -1.75));
  EXPECT_TRUE(costmap.isObstacle(40.0, -1.75));
  EXPECT_TRUE(costmap.isFootprintFree({27.0, -1.75, 0.0}));

  // A beam at maximum range hit nothing: it clears but marks no cell.
  costmap.updateObstacles(sensor, {{70.0, -1.75}}, 50.0);
  EXPECT_FALSE(costmap.isObstacle(40.0, -1.75));
  EXPECT_FALSE(costmap.isObstacle(70.0, -1.75));
}

TEST(Costmap, ABeamCrossingTheGridClearsTheCellsOnItsWayAndMarksItsHitInside) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  costmap.updateObstacles({40.0, -1.75}, {{50.0, -1.75}}, 100.0);
  costmap.updateObstacles({40.0, 1.75}, {{50.0, 1.75}}, 100.0);
  ASSERT_TRUE(costmap.isObstacle(50.0, -1.75));
  ASSERT_TRUE(costmap.isObstacle(50.0, 1.75));
  // From far off the grid on one side to far off it on the other, and from off the grid to
  // a hit inside it: the walk outside the grid marks and clears nothing.
  costmap.updateObstacles({50.0, -400.0}, {{50.0, 400.0}}, 1000.0);
  EXPECT_FALSE(costmap.isObstacle(50.0, -1.75));
  EXPECT_FALSE(costmap.isObstacle(50.0, 1.75));
  costmap.updateObstacles({-300.0, -1.75}, {{60.0, -1.75}}, 1000.0);
  EXPECT_TRUE(costmap.isObstacle(60.0, -1.75));
  EXPECT_FALSE(costmap.isObstacle(59.0, -1.75));
  EXPECT_FALSE(costmap.isObstacle(0.5, -1.75));
  // A beam that never meets the grid leaves it as it was.
  const std::uint64_t before = costmap.revision();
  costmap.updateObstacles({-300.0, 50.0}, {{300.0, 60.0}}, 1000.0);
  EXPECT_TRUE(costmap.isObstacle(60.0, -1.75));
  EXPECT_EQ(costmap.revision(), before);
}

TEST(Costmap, TheRevisionChangesWithLethalityAndPolicyButNotWithARepeatedScan) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  const Costmap twin = test::makeTwoLaneCostmap(road);
  EXPECT_NE(costmap.revision(), twin.revision()) << "revisions are unique across costmaps";
  const std::uint64_t empty = costmap.revision();
  const Eigen::Vector2d sensor(20.0, -1.75);
  costmap.updateObstacles(sensor, {{30.0, -1.75}}, 50.0, 1.0);
  const std::uint64_t marked = costmap.revision();
  EXPECT_NE(marked, empty);
  costmap.updateObstacles(sensor, {{30.0, -1.75}}, 50.0, 1.1);
  EXPECT_EQ(costmap.revision(), marked) << "the same scan again changes no cell's lethality";
  const Costmap copy = costmap;
  EXPECT_EQ(copy.revision(), marked);
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  EXPECT_NE(costmap.revision(), marked);
  EXPECT_EQ(copy.revision(), marked);
}

TEST(Costmap, ClearanceAfterScansEqualsTheClearanceComputedFromScratch) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap scanned = test::makeTwoLaneCostmap(road);
  scanned.setLanePolicy(LanePolicy::allow_oncoming);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(5.0, 95.0), y(-3.4, 3.4), near(-6.0, 6.0);
  // Short scans, so that each one changes a small part of the grid.
  for (int scan = 0; scan < 40; ++scan) {
    const Eigen::Vector2d sensor(x(rng), 0.2 * y(rng));
    std::vector<Eigen::Vector2d> points;
    for (int beam = 0; beam < 10; ++beam) points.emplace_back(sensor.x() + near(rng), y(rng));
    scanned.updateObstacles(sensor, points, 50.0);
  }
  Costmap fresh = test::makeTwoLaneCostmap(road);
  std::vector<Eigen::Vector2d> marked;
  const GridGeometry& grid = scanned.geometry();
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      if (scanned.isObstacle(grid.centerX(ix), grid.centerY(iy))) {
        marked.emplace_back(grid.centerX(ix), grid.centerY(iy));
      }
    }
  }
  ASSERT_GT(marked.size(), 100u);
  fresh.markObstacles(marked);
  // A policy change recomputes the whole field.
  fresh.setLanePolicy(LanePolicy::allow_oncoming);
  EXPECT_EQ(scanned.clearanceField(), fresh.clearanceField());
}

TEST(Costmap, ObstaclesNotSeenAgainDecayWhenDecayIsSet) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  CostmapSettings settings;
  settings.obstacle_decay_s = 3.0;
  Costmap costmap = makeRoadCostmap(road, 0.2, Footprint{}, settings);
  const Eigen::Vector2d sensor(20.0, -1.75);
  costmap.markBoxes({{{80.0, -1.75}, 0.0, 1.0, 1.0}});
  costmap.updateObstacles(sensor, {{30.0, 1.75}}, 50.0, 10.0);
  EXPECT_TRUE(costmap.isObstacle(30.0, 1.75));
  // A later scan looks elsewhere (the cell is in a shadow): kept for 3 s, then forgotten.
  costmap.updateObstacles(sensor, {{20.0, -3.0}}, 50.0, 12.9);
  EXPECT_TRUE(costmap.isObstacle(30.0, 1.75));
  costmap.updateObstacles(sensor, {{20.0, -3.0}}, 50.0, 13.1);
  EXPECT_FALSE(costmap.isObstacle(30.0, 1.75));
  EXPECT_TRUE(costmap.isObstacle(80.0, -1.75)) << "known boxes never decay";
}

TEST(Costmap, ACellMarkedAgainAfterABeamClearedItDecaysFromItsLastMark) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  CostmapSettings settings;
  settings.obstacle_decay_s = 3.0;
  Costmap costmap = makeRoadCostmap(road, 0.2, Footprint{}, settings);
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  const Eigen::Vector2d sensor(20.0, -1.75);
  const Eigen::Vector2d cell(30.0, 1.75);
  costmap.updateObstacles(sensor, {cell}, 50.0, 10.0);
  // A beam to a point beyond it passes through the cell and clears it.
  costmap.updateObstacles(sensor, {sensor + 1.5 * (cell - sensor)}, 50.0, 11.0);
  EXPECT_FALSE(costmap.isObstacle(cell.x(), cell.y()));
  costmap.updateObstacles(sensor, {cell}, 50.0, 12.0);
  costmap.updateObstacles(sensor, {{20.0, -3.0}}, 50.0, 14.9);
  EXPECT_TRUE(costmap.isObstacle(cell.x(), cell.y())) << "3 s after its last mark, not its first";
  EXPECT_LT(costmap.clearance(cell.x(), cell.y()), 0.1f);
  costmap.updateObstacles(sensor, {{20.0, -3.0}}, 50.0, 15.1);
  EXPECT_FALSE(costmap.isObstacle(cell.x(), cell.y()));
  EXPECT_GT(costmap.clearance(cell.x(), cell.y()), 1.0f) << "the clearance follows the decay";
}

TEST(Costmap, ClearObstaclesKeepsTheStaticLayer) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  costmap.markBoxes({{{60.0, -1.75}, 0.0, 10.0, 2.5}});
  EXPECT_TRUE(costmap.isObstacle(56.0, -1.0));
  EXPECT_FALSE(costmap.isFootprintFree({52.0, -1.75, 0.0}));
  costmap.clearObstacles();
  EXPECT_FALSE(costmap.isObstacle(56.0, -1.0));
  EXPECT_TRUE(costmap.isFootprintFree({52.0, -1.75, 0.0}));
  EXPECT_TRUE(costmap.isLethal(50.0, 1.75));
}

TEST(Costmap, ABlockedLaneDisconnectsTheFreeSpaceUntilTheOncomingLaneIsAllowed) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  const Pose2D start{10.0, -1.75, 0.0};
  const Pose2D beyond{90.0, -1.75, 0.0};
  EXPECT_TRUE(costmap.isConnected(start, beyond));
  costmap.markBoxes({{{60.0, -1.75}, 0.0, 10.0, 2.5}});
  EXPECT_FALSE(costmap.isConnected(start, beyond));
  EXPECT_FALSE(costmap.isConnected(beyond, start));
  EXPECT_TRUE(costmap.isConnected(start, {40.0, -1.75, 3.14159})) << "short of the truck";
  EXPECT_FALSE(costmap.isConnected(start, {60.0, -1.75, 0.0})) << "a goal on the truck";
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  EXPECT_TRUE(costmap.isConnected(start, beyond));
}

TEST(Costmap, InflationCostFallsFromInscribedToFreeWithDistance) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  costmap.markBoxes({{{60.0, 0.0}, 0.0, 1.0, 1.0}});
  EXPECT_EQ(costmap.cost(60.0, 0.0), kLethalCost);
  EXPECT_EQ(costmap.cost(61.2, 0.0), kInscribedCost);
  const std::uint8_t near = costmap.cost(63.0, 0.0);
  const std::uint8_t far = costmap.cost(64.0, 0.0);
  EXPECT_LT(near, kInscribedCost);
  EXPECT_LT(far, near);
}

TEST(Costmap, ClearanceNeverExceedsTheTrueDistanceToAnObstacleBox) {
  const world::Road road = test::makeTwoLaneRoad(100.0);
  Costmap costmap = test::makeTwoLaneCostmap(road);
  costmap.setLanePolicy(LanePolicy::allow_oncoming);
  const geometry::OrientedBox box{{50.0, 0.3}, 0.4, 3.0, 1.5};
  costmap.markBoxes({box});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(44.0, 56.0), y(-3.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    const geometry::Vec2 point(x(rng), y(rng));
    if (box.contains(point)) continue;
    // Distance from the point to the box, by dense sampling of the box outline.
    double distance = 1e9;
    const auto corners = box.corners();
    for (int side = 0; side < 4; ++side) {
      for (int k = 0; k <= 200; ++k) {
        const geometry::Vec2 on_box =
            corners[side] + (corners[(side + 1) % 4] - corners[side]) * (k / 200.0);
        distance = std::min(distance, (point - on_box).norm());
      }
    }
    EXPECT_LE(costmap.clearance(point.x(), point.y()), distance + 1e-6)
        << "at (" << point.x() << ", " << point.y() << ")";
  }
}

}  // namespace
}  // namespace p2p::planning
