// RoadPerception on its own: which LiDAR returns count as objects, lane names relative to the
// car in either direction of travel, the corridor ahead and behind, and the shoulder pose.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../planning/two_lane_road.hpp"
#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/nav/road_perception.hpp"

namespace p2p::nav {
namespace {

using geometry::Vec2;

// Where the scans of these tests are taken from: the LiDAR of a car at x = 20 in the ego lane.
const Vec2 kSensor(21.5, -1.75);
constexpr double kRange_m = 200.0;

constexpr double kShoulderInset_m = 1.5;

RoadPerception perceptionFor(world::LaneDirection own_direction, double road_length_m = 100.0) {
  return RoadPerception(planning::test::makeTwoLaneRoad(road_length_m), own_direction,
                        world::VehicleParams{}, kShoulderInset_m);
}

TEST(RoadPerception, KeepsReturnsOnTheCarriagewayOnly) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  // The road edges lie at y = -4.5 and 4.5; the curb margin is 0.3 m.
  perception.setScanHits(
      kSensor, {{40.0, -1.75}, {40.0, -4.4}, {40.0, 4.3}, {40.0, 6.0}, {40.0, 4.1}}, 0.0, kRange_m);
  ASSERT_EQ(perception.obstaclePoints().size(), 2u);
  EXPECT_DOUBLE_EQ(perception.obstaclePoints()[0].y(), -1.75);
  EXPECT_DOUBLE_EQ(perception.obstaclePoints()[1].y(), 4.1);
  perception.setScanHits(kSensor, {}, 0.1, kRange_m);
  EXPECT_TRUE(perception.obstaclePoints().empty()) << "a new scan replaces the old returns";
}

TEST(RoadPerception, NamesLanesFromTheCarsDirectionOfTravel) {
  const Pose2D forward_car{20.0, -1.75, 0.0};
  const RoadPerception forward = perceptionFor(world::LaneDirection::forward);
  EXPECT_EQ(forward.resolveLane("left", forward_car), std::optional<std::string>("oncoming"));
  EXPECT_EQ(forward.resolveLane("right", forward_car), std::nullopt);
  EXPECT_FALSE(forward.currentLane(forward_car)->is_oncoming);

  // Driving the other way in the other lane, "left" is the lane at negative offsets.
  const Pose2D backward_car{80.0, 1.75, geometry::kPi};
  const RoadPerception backward = perceptionFor(world::LaneDirection::backward);
  EXPECT_EQ(backward.resolveLane("left", backward_car), std::optional<std::string>("ego"));
  EXPECT_EQ(backward.resolveLane("right", backward_car), std::nullopt);
  EXPECT_EQ(backward.currentLane(backward_car)->id, "oncoming");
  EXPECT_FALSE(backward.currentLane(backward_car)->is_oncoming);
  EXPECT_EQ(backward.resolveLane("bus_lane", backward_car), std::nullopt);
}

TEST(RoadPerception, ShoulderPoseLiesInsideTheEdgeOnTheRightOfTravel) {
  const auto ahead = perceptionFor(world::LaneDirection::forward)
                         .lanePoseAhead("shoulder", 20.0, {20.0, -1.75, 0.0});
  ASSERT_TRUE(ahead.has_value());
  EXPECT_NEAR(ahead->x, 40.0, 1e-9);
  EXPECT_NEAR(ahead->y, -4.5 + kShoulderInset_m, 1e-9);
  EXPECT_NEAR(ahead->yaw, 0.0, 1e-9);

  const auto back = perceptionFor(world::LaneDirection::backward)
                        .lanePoseAhead("shoulder", 20.0, {80.0, 1.75, geometry::kPi});
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->x, 60.0, 1e-9);
  EXPECT_NEAR(back->y, 4.5 - kShoulderInset_m, 1e-9);
  EXPECT_NEAR(std::abs(back->yaw), geometry::kPi, 1e-9);
  EXPECT_EQ(perceptionFor(world::LaneDirection::backward)
                .lanePoseAhead("shoulder", 90.0, {80.0, 1.75, geometry::kPi}),
            std::nullopt)
      << "beyond the road's start";
}

// Left-hand traffic: our lane ("near", forward) left of the centerline, the oncoming one
// ("far") right of it; the lanes' directions, not their sides, place the overtaking lane
// and our shoulder.
RoadPerception leftHandTraffic() {
  return RoadPerception(world::Road(geometry::Polyline({{0.0, 0.0}, {100.0, 0.0}}),
                                    {{"far", -1.75, 3.5, world::LaneDirection::backward},
                                     {"near", 1.75, 3.5, world::LaneDirection::forward}},
                                    1.0),
                        world::LaneDirection::forward, world::VehicleParams{}, kShoulderInset_m);
}

TEST(RoadPerception, TheOvertakingLaneLiesTowardTheOncomingLanesInEitherTraffic) {
  const Pose2D right_hand_car{20.0, -1.75, 0.0};
  EXPECT_EQ(perceptionFor(world::LaneDirection::forward).resolveLane("overtaking", right_hand_car),
            std::optional<std::string>("oncoming"));
  const Pose2D backward_car{80.0, 1.75, geometry::kPi};
  EXPECT_EQ(perceptionFor(world::LaneDirection::backward).resolveLane("overtaking", backward_car),
            std::optional<std::string>("ego"));
  const Pose2D left_hand_car{20.0, 1.75, 0.0};
  EXPECT_EQ(leftHandTraffic().resolveLane("overtaking", left_hand_car),
            std::optional<std::string>("far"));
  EXPECT_EQ(leftHandTraffic().resolveLane("left", left_hand_car), std::nullopt);
}

TEST(RoadPerception, InLeftHandTrafficTheShoulderIsOnTheLeftOfTravel) {
  const auto ahead = leftHandTraffic().lanePoseAhead("shoulder", 20.0, {20.0, 1.75, 0.0});
  ASSERT_TRUE(ahead.has_value());
  EXPECT_NEAR(ahead->x, 40.0, 1e-9);
  EXPECT_NEAR(ahead->y, 4.5 - kShoulderInset_m, 1e-9);
}

TEST(RoadPerception, CorridorLooksAheadOfTheFrontOrBehindTheRear) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  const Pose2D car{20.0, -1.75, 0.0};
  // Default car: rear axle to front bumper 3.8 m, to rear bumper 0.9 m; half width 0.95 m
  // plus the 0.3 m corridor margin.
  perception.setScanHits(kSensor, {{30.0, -1.75}}, 0.0, kRange_m);
  EXPECT_TRUE(perception.isCorridorBlocked(car, 6.5, false));
  EXPECT_FALSE(perception.isCorridorBlocked(car, 6.0, false));
  EXPECT_FALSE(perception.isCorridorBlocked(car, 50.0, true));
  perception.setScanHits(kSensor, {{15.0, -1.75}}, 0.1, kRange_m);
  EXPECT_TRUE(perception.isCorridorBlocked(car, 4.5, true));
  EXPECT_FALSE(perception.isCorridorBlocked(car, 4.0, true));
  perception.setScanHits(kSensor, {{30.0, -1.75 + 1.3}}, 0.2, kRange_m);
  EXPECT_FALSE(perception.isCorridorBlocked(car, 50.0, false)) << "beside the corridor";
  EXPECT_FALSE(perception.isLaneClear("ego", 50.0, 5.0, 0.0, car)->clear);
}

TEST(RoadPerception, LaneIsClearUnlessAReturnLiesInItWithinTheStations) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  const Pose2D car{20.0, -1.75, 0.0};
  perception.setScanHits(kSensor, {{30.0, 1.75}}, 0.0, kRange_m);
  EXPECT_TRUE(perception.isLaneClear("ego", 50.0, 5.0, 0.0, car)->clear);
  const auto oncoming = perception.isLaneClear("oncoming", 50.0, 5.0, 0.0, car);
  ASSERT_TRUE(oncoming.has_value());
  EXPECT_FALSE(oncoming->clear);
  EXPECT_EQ(oncoming->reason,
            "lane 'oncoming' is not clear: an untracked return 10.0 m ahead is in the stretch "
            "from 5.0 m behind to 50.0 m ahead");
  EXPECT_TRUE(perception.isLaneClear("oncoming", 5.0, 5.0, 0.0, car)->clear);
  EXPECT_TRUE(perception.isLaneClear("oncoming", 5.0, 12.0, 0.0, car)->clear)
      << "ahead of the car, not behind it";
  EXPECT_EQ(perception.isLaneClear("bus_lane", 50.0, 5.0, 0.0, car), std::nullopt);
}

// Scans of a car's front face in the oncoming lane, `first_x` at t = 0, coming at 8 m/s.
void scanOncomingCar(RoadPerception& perception, double first_x, int scans) {
  for (int scan = 0; scan < scans; ++scan) {
    const double x = first_x - 0.8 * scan;
    std::vector<Vec2> face;
    for (int i = 0; i <= 17; ++i) face.push_back({x, 0.9 + 0.1 * i});
    perception.setScanHits(kSensor, face, 0.1 * scan, kRange_m);
  }
}

TEST(RoadPerception, ALaneIsNotClearWhenATrackedCarWillEnterTheStretchWithinTheTimeNeeded) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward, 200.0);
  const Pose2D car{20.0, -1.75, 0.0};
  // After 1 s of scans the car's front is 80 m ahead of the car, 30 m beyond the stretch.
  scanOncomingCar(perception, 108.0, 11);
  ASSERT_EQ(perception.tracks().size(), 1u);
  EXPECT_NEAR(perception.tracks()[0].station_rate_m_s, -8.0, 0.5);
  const auto eight_seconds = perception.isLaneClear("oncoming", 50.0, 10.0, 8.0, car);
  ASSERT_TRUE(eight_seconds.has_value());
  EXPECT_FALSE(eight_seconds->clear);
  EXPECT_EQ(eight_seconds->reason,
            "lane 'oncoming' is not clear: track 1 (0.0 x 1.7 m, in lane 'oncoming') 80.0 m "
            "ahead, driving against our direction at 8.0 m/s, enters the stretch from 10.0 m "
            "behind to 50.0 m ahead in 3.8 s, within the 8.0 s needed");
  EXPECT_TRUE(perception.isLaneClear("oncoming", 50.0, 10.0, 2.0, car)->clear);
  EXPECT_TRUE(perception.isLaneClear("ego", 50.0, 10.0, 8.0, car)->clear) << "it stays in its lane";
}

TEST(RoadPerception, AnApproachingCarIsAMovingObstaclePredictedToTheControlTime) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward, 200.0);
  scanOncomingCar(perception, 108.0, 7);
  EXPECT_TRUE(perception.movingObstacles(0.6).empty()) << "7 scans: not yet held long enough";
  perception = perceptionFor(world::LaneDirection::forward, 200.0);
  scanOncomingCar(perception, 108.0, 11);
  const auto moving = perception.movingObstacles(1.5);
  ASSERT_EQ(moving.size(), 1u);
  // The last scan, at t = 1.0 s, saw the face at x = 100; the box centre lies half its length
  // beyond the face, and 0.5 s later 4 m nearer.
  const perception::Track& track = perception.tracks()[0];
  EXPECT_NEAR(moving[0].position.x(), track.position.x() - 4.0, 0.3);
  EXPECT_NEAR(moving[0].velocity.x(), -8.0, 0.5);
  EXPECT_NEAR(moving[0].width_m, 1.7, 1e-9);
  EXPECT_NEAR(moving[0].yaw_rad, 0.0, 1e-9);
}

TEST(RoadPerception, StandingObjectsAndSingleReturnsAreNoMovingObstacles) {
  RoadPerception standing = perceptionFor(world::LaneDirection::forward);
  for (int scan = 0; scan < 20; ++scan) {
    standing.setScanHits(kSensor, {{45.0, -2.0}, {45.0, -1.5}}, 0.1 * scan, kRange_m);
  }
  ASSERT_EQ(standing.tracks().size(), 1u);
  EXPECT_TRUE(standing.movingObstacles(2.0).empty());
  // One return per scan, stepping 1.5 m along a truck's side each scan as a grazing beam's
  // hit does while the car drives: it looks like 15 m/s.
  RoadPerception grazing = perceptionFor(world::LaneDirection::forward);
  for (int scan = 0; scan < 20; ++scan) {
    grazing.setScanHits(kSensor, {{45.0 + 1.5 * scan, -0.5}}, 0.1 * scan, kRange_m);
  }
  ASSERT_EQ(grazing.tracks().size(), 1u);
  EXPECT_GT(grazing.tracks()[0].speed(), 10.0);
  EXPECT_TRUE(grazing.movingObstacles(2.0).empty());
}

TEST(RoadPerception, AClockThatGoesBackStartsTheTracksAfresh) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  for (int scan = 0; scan < 5; ++scan) {
    perception.setScanHits(kSensor, {{45.0, -2.0}, {45.0, -1.5}}, 10.0 + 0.1 * scan, kRange_m);
  }
  ASSERT_EQ(perception.tracks().size(), 1u);
  perception.setScanHits(kSensor, {{45.0, -2.0}, {45.0, -1.5}}, 0.0, kRange_m);
  EXPECT_TRUE(perception.tracks().empty()) << "one scan of the new run";
  EXPECT_EQ(perception.obstaclePoints().size(), 2u);
}

TEST(RoadPerception, AStandingObjectInTheStretchIsReportedAsTracked) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  const Pose2D car{20.0, -1.75, 0.0};
  for (int scan = 0; scan < 5; ++scan) {
    perception.setScanHits(kSensor, {{45.0, -2.0}, {45.0, -1.5}}, 0.1 * scan, kRange_m);
  }
  const auto ego = perception.isLaneClear("ego", 50.0, 10.0, 8.0, car);
  ASSERT_TRUE(ego.has_value());
  EXPECT_EQ(ego->reason,
            "lane 'ego' is not clear: track 1 (0.0 x 0.5 m, in lane 'ego') 25.0 m ahead, "
            "standing, is in the stretch from 10.0 m behind to 50.0 m ahead");
  EXPECT_TRUE(perception.isLaneClear("ego", 20.0, 10.0, 8.0, car)->clear);
}

TEST(RoadPerception, LaneBlockageSpansTheReturnsCloserThanTheMergeGap) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  const Pose2D car{20.0, -1.75, 0.0};
  // Two returns of one car 3 m apart, a truck 27 m on (more than the 15 m merge gap), and a
  // return in the oncoming lane.
  perception.setScanHits(kSensor, {{30.0, -1.75}, {33.0, -1.5}, {60.0, -1.75}, {40.0, 1.75}}, 0.0,
                         kRange_m);
  const auto first = perception.laneBlockage("ego", 0.0, 50.0, car);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->lane, "ego");
  EXPECT_NEAR(first->near_m, 10.0, 1e-9);
  EXPECT_NEAR(first->far_m, 13.0, 1e-9);
  const auto second = perception.laneBlockage("ego", 14.0, 50.0, car);
  ASSERT_TRUE(second.has_value());
  EXPECT_NEAR(second->near_m, 40.0, 1e-9);
  EXPECT_NEAR(second->far_m, 40.0, 1e-9);
  const auto left = perception.laneBlockage("left", 0.0, 50.0, car);
  ASSERT_TRUE(left.has_value());
  EXPECT_EQ(left->lane, "oncoming");
  EXPECT_NEAR(left->near_m, 20.0, 1e-9);
  EXPECT_EQ(perception.laneBlockage("oncoming", 21.0, 50.0, car), std::nullopt);
  EXPECT_EQ(perception.laneBlockage("bus_lane", 0.0, 50.0, car), std::nullopt);
}

TEST(RoadPerception, SeesALaneFreeUpToWhatHidesItOrTheSensorsRange) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward, 300.0);
  const Pose2D car{20.0, -1.75, 0.0};
  perception.setScanHits(kSensor, {}, 0.0, kRange_m);
  EXPECT_EQ(perception.laneSeenFree("oncoming", 0.0, 150.0, car), std::optional<double>(150.0));
  // The sensor at x = 21.5 sees 200 m: to about x = 221.
  const auto open = perception.laneSeenFree("oncoming", 0.0, 250.0, car);
  ASSERT_TRUE(open.has_value());
  EXPECT_NEAR(*open, 201.0, 1.0);
  const RoadPerception short_road = [] {
    RoadPerception perception = perceptionFor(world::LaneDirection::forward, 150.0);
    perception.setScanHits(kSensor, {}, 0.0, kRange_m);
    return perception;
  }();
  EXPECT_EQ(short_road.laneSeenFree("oncoming", 0.0, 250.0, car), std::optional<double>(250.0))
      << "nothing comes from beyond the end of the mapped road, 130 m ahead";

  // A truck's rear face in the ego lane 10 m ahead, over y = -3 .. -0.5: the lines of sight
  // to the oncoming lane's centre beyond x = 40.7 pass within 0.3 m of it.
  std::vector<Vec2> face;
  for (int i = 0; i <= 25; ++i) face.push_back({30.0, -3.0 + 0.1 * i});
  perception.setScanHits(kSensor, face, 0.1, kRange_m);
  const auto behind_truck = perception.laneSeenFree("oncoming", 0.0, 150.0, car);
  ASSERT_TRUE(behind_truck.has_value());
  EXPECT_DOUBLE_EQ(*behind_truck, 20.0);

  // A car in the oncoming lane 60 m ahead ends the view at its face.
  std::vector<Vec2> oncoming_face;
  for (int i = 0; i <= 17; ++i) oncoming_face.push_back({80.0, 0.9 + 0.1 * i});
  perception.setScanHits(kSensor, oncoming_face, 0.2, kRange_m);
  const auto to_car = perception.laneSeenFree("oncoming", 0.0, 150.0, car);
  ASSERT_TRUE(to_car.has_value());
  EXPECT_NEAR(*to_car, 60.0, 1.0);
  EXPECT_EQ(perception.laneSeenFree("no_such_lane", 0.0, 150.0, car), std::nullopt);
}

TEST(PerceptionSettings, TheShippedFileHoldsTheDocumentedSensingNoise) {
  const auto settings =
      loadPerceptionSettings(std::string(P2P_SOURCE_DIR) + "/config/perception.yaml");
  ASSERT_TRUE(settings) << settings.error();
  const SensingNoise& noise = settings->sensing_noise;
  EXPECT_FALSE(noise.enabled) << "off until the suite passes with it";
  EXPECT_DOUBLE_EQ(noise.range_std_m, 0.025);
  EXPECT_DOUBLE_EQ(noise.dropout_probability, 0.01);
  EXPECT_DOUBLE_EQ(noise.position_std_m, 0.05);
  EXPECT_NEAR(noise.heading_std_rad, 0.5 * geometry::kPi / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(noise.correlation_time_s, 2.0);
}

TEST(PerceptionSettings, ADropoutThatIsNoProbabilityIsRefusedWithItsLine) {
  const std::string path = ::testing::TempDir() + "/perception_bad_dropout.yaml";
  std::ofstream(path) << "curb_margin: 0.3\nsensing_noise:\n  enabled: true\n  dropout: 1.5\n";
  const auto settings = loadPerceptionSettings(path);
  ASSERT_FALSE(settings);
  EXPECT_NE(settings.error().find(path + ":4"), std::string::npos) << settings.error();
  EXPECT_NE(settings.error().find("a probability from 0 to 1"), std::string::npos)
      << settings.error();
}

TEST(PerceptionSettings, WithoutASensingNoiseSectionSensingIsExact) {
  const std::string path = ::testing::TempDir() + "/perception_exact.yaml";
  std::ofstream(path) << "curb_margin: 0.3\n";
  const auto settings = loadPerceptionSettings(path);
  ASSERT_TRUE(settings) << settings.error();
  EXPECT_FALSE(settings->sensing_noise.enabled);
}

}  // namespace
}  // namespace p2p::nav
