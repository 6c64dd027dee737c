#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/perception/clustering.hpp"
#include "prompts_to_pavement/sim/lidar.hpp"
#include "scan_world.hpp"

namespace p2p::perception {
namespace {

using geometry::Vec2;

std::vector<Cluster> clustersSeenFrom(const world::Scenario& scene,
                                      const ClusterSettings& settings = {}) {
  sim::Lidar lidar(sim::LidarConfig{});
  std::vector<geometry::OrientedBox> boxes;
  for (const world::Obstacle& obstacle : scene.obstacles) {
    boxes.push_back(
        {geometry::position(obstacle.pose), obstacle.pose.yaw, obstacle.length, obstacle.width});
  }
  const geometry::Pose2D sensor = geometry::offsetPose(scene.ego, 1.5);
  const sim::LidarScan scan = lidar.scan(sensor, scene.road, boxes, 0.0);
  return clusterReturns(scene.road, geometry::position(sensor),
                        test::objectReturns(scan, scene.road), settings);
}

TEST(Clustering, TwoCarsSideBySideInNeighbouringLanesAreTwoClusters) {
  const world::Scenario scene = test::twoLaneScene(
      200.0, 10.0, -1.75,
      {"{type: car, x: 30, y: -1.75, yaw: 0, length: 4.5, width: 1.8, height: 1.5}",
       "{type: car, x: 30, y: 1.75, yaw: 0, length: 4.5, width: 1.8, height: 1.5}"});
  std::vector<Cluster> clusters = clustersSeenFrom(scene);
  ASSERT_EQ(clusters.size(), 2u);
  std::sort(clusters.begin(), clusters.end(),
            [](const Cluster& a, const Cluster& b) { return a.lateral_min_m < b.lateral_min_m; });
  for (const Cluster& cluster : clusters) {
    // Both rear faces show (x = 27.75); the one in the other lane its right side too.
    EXPECT_NEAR(cluster.station_min_m, 27.75, 0.01);
    EXPECT_LE(cluster.width_m(), 1.8 + 1e-6);
    EXPECT_GT(cluster.point_count, 3);
  }
  EXPECT_LT(clusters[0].lateral_max_m, 0.0);
  EXPECT_GT(clusters[1].lateral_min_m, 0.0);
  EXPECT_NEAR(clusters[0].center.y(), -1.75, 0.1);
  EXPECT_NEAR(clusters[0].range_m, 27.75 - 11.5, 0.01);
}

TEST(Clustering, ATrucksSideSeenAtAGrazingAngleIsOneClusterWithItsRearFace) {
  // From the oncoming lane 20 m behind it, the truck's left side returns a point every few
  // metres.
  const world::Scenario scene = test::twoLaneScene(
      200.0, 38.0, 1.75,
      {"{type: fire_truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}"});
  ClusterSettings one_metre_only;
  one_metre_only.beam_spacing_rad = 0.0;
  EXPECT_GT(clustersSeenFrom(scene, one_metre_only).size(), 1u);
  const std::vector<Cluster> clusters = clustersSeenFrom(scene);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_NEAR(clusters[0].station_min_m, 55.0, 0.01);
  EXPECT_GT(clusters[0].length_m(), 5.0);
  EXPECT_NEAR(clusters[0].lateral_max_m, -0.5, 0.01);
}

TEST(Clustering, ObjectsAheadOfAndBehindTheCarInItsLaneAreNeverJoined) {
  // The car stands in its lane between a truck 100 m behind and a bus just ahead: both faces
  // it sees lie in its own lateral band, which no beam grazes.
  const world::Scenario scene = test::twoLaneScene(
      300.0, 168.0, -1.75,
      {"{type: truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}",
       "{type: bus, x: 180, y: -1.75, yaw: 0, length: 12, width: 2.55, height: 3.2}"});
  std::vector<Cluster> clusters = clustersSeenFrom(scene);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].station_max_m, 65.0, 0.01) << "the truck's front face";
  EXPECT_NEAR(clusters[1].station_min_m, 174.0, 0.01) << "the bus's rear face";
}

TEST(Clustering, TwoFacesOneBehindTheOtherOnTheSensorsLineAreTwoClusters) {
  // Two cyclists' backs 9 m apart in the car's line: beams at 30 m fall 15 m apart on a
  // surface 1 m to the side, but these faces are seen head on.
  const world::Road road = test::twoLaneScene(200.0, 10.0, -1.75, {}).road;
  const std::vector<Vec2> backs = {{31.1, -1.5}, {31.1, -1.75}, {31.1, -2.0},
                                   {40.1, -1.5}, {40.1, -1.75}, {40.1, -2.0}};
  EXPECT_EQ(clusterReturns(road, {11.5, -1.75}, backs, ClusterSettings{}).size(), 2u);
}

TEST(Clustering, FacesOneBehindTheOtherJustOffTheSensorsLineStayApartWhenTrackedApart) {
  // The same backs seen from 0.6 m left of their line: the gap hides behind the nearer back,
  // so one scan takes them for one surface at a grazing angle; two road users the tracker
  // follows there stay two clusters.
  const world::Road road = test::twoLaneScene(200.0, 10.0, -1.75, {}).road;
  const std::vector<Vec2> backs = {{31.1, -1.5}, {31.1, -1.75}, {31.1, -2.0},
                                   {40.1, -1.5}, {40.1, -1.75}, {40.1, -2.0}};
  const Vec2 sensor(11.5, -1.15);
  ASSERT_EQ(clusterReturns(road, sensor, backs, ClusterSettings{}).size(), 1u);
  const std::vector<KnownExtent> cyclists = {{31.0, 32.8, -2.1, -1.4}, {40.0, 41.8, -2.1, -1.4}};
  const std::vector<Cluster> clusters = clusterReturns(road, sensor, backs, {}, cyclists);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].station_max_m, 31.1, 1e-9);
  EXPECT_NEAR(clusters[1].station_min_m, 40.1, 1e-9);
  // Known extents of one road user do not keep its own parts apart.
  EXPECT_EQ(clusterReturns(road, sensor, backs, {}, {{31.0, 41.0, -2.1, -1.4}}).size(), 1u);
}

TEST(Clustering, AFarGroupIsNotJoinedToTheSideTheCarPasses) {
  // From the oncoming lane beside a truck's rear, its left side and a bus's rear face 109 m on
  // share a lateral band; beams at the bus's range fall that far apart, but the gap starts
  // right beside the car, where they fall close: they cross it, and the two stay apart.
  const world::Road road = test::twoLaneScene(300.0, 10.0, -1.75, {}).road;
  std::vector<Vec2> points;
  for (double x = 55.0; x <= 65.0; x += 0.5) points.push_back({x, -0.5});
  for (double y = -3.0; y <= -0.5; y += 0.25) points.push_back({174.0, y});
  const std::vector<Cluster> clusters = clusterReturns(road, {55.0, 1.75}, points);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].station_max_m, 65.0, 1e-9);
  EXPECT_NEAR(clusters[1].station_min_m, 174.0, 1e-9);
}

TEST(Clustering, PointsFartherApartThanTheGapAcrossTheRoadStayApart) {
  const world::Road road = test::twoLaneScene(100.0, 10.0, -1.75, {}).road;
  const std::vector<Cluster> clusters =
      clusterReturns(road, {10.0, -1.75}, {{40.0, -1.0}, {40.0, -0.5}, {40.0, 0.6}, {40.2, 1.0}});
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].point_count, 2);
  EXPECT_EQ(clusters[1].point_count, 2);
  EXPECT_NEAR(clusters[0].centroid.y(), -0.75, 1e-9);
  EXPECT_NEAR(clusters[1].center.x(), 40.1, 1e-9);
  EXPECT_NEAR(clusters[1].center.y(), 0.8, 1e-9);
}

TEST(Clustering, RejectsANonPositiveGap) {
  const world::Road road = test::twoLaneScene(100.0, 10.0, -1.75, {}).road;
  ClusterSettings settings;
  settings.gap_m = 0.0;
  try {
    clusterReturns(road, {0.0, 0.0}, {}, settings);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "ClusterSettings: gap_m must be positive and beam_spacing_rad not negative");
  }
}

TEST(CarriagewayReturns, TheCurbMarginGrowsWithRangeAsAHeadingErrorMovesFarReturnsSideways) {
  const world::Scenario scene = test::twoLaneScene(200.0, 20.0, -1.75, {});
  const world::Road& road = scene.road;
  const Vec2 sensor(21.5, -1.75);
  // 0.6 m inside the right edge: near the car an object, 80 m ahead where a curb return lands
  // under a heading error of 1 degree.
  const Vec2 near_edge(31.5, road.edgeRight() + 0.6);
  const Vec2 far_edge(101.5, road.edgeRight() + 0.6);
  const Vec2 far_lane(101.5, -1.75);
  const std::vector<Vec2> points{near_edge, far_edge, far_lane};

  EXPECT_EQ(carriagewayReturns(road, sensor, points, {0.3, 0.0}), points)
      << "with an exact pose, only the fixed margin counts";
  const std::vector<Vec2> kept =
      carriagewayReturns(road, sensor, points, {0.3, std::tan(1.5 * geometry::kPi / 180.0)});
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0], near_edge) << "10 m away the margin is 0.56 m";
  EXPECT_EQ(kept[1], far_lane) << "a return in the lane's middle stays an object at any range";
}

}  // namespace
}  // namespace p2p::perception
