#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "prompts_to_pavement/perception/tracker.hpp"
#include "scan_world.hpp"

namespace p2p::perception {
namespace {

using test::ScanWorld;
using test::twoLaneScene;

constexpr const char* kFireTruck =
    "{type: fire_truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}";

TEST(Tracker, AnOncomingCarAt8MetresPerSecondIsTrackedWithinHalfAMetrePerSecondAfterOneSecond) {
  ScanWorld world(twoLaneScene(
      200.0, 10.0, -1.75,
      {"{type: car, x: 55, y: 1.75, yaw: 3.14159265, length: 4.5, width: 1.8, height: 1.5, "
       "speed: 8}"}));
  world.run(1.0);
  const std::vector<Track> tracks = world.tracker().tracks();
  ASSERT_EQ(tracks.size(), 1u);
  const Track& car = tracks[0];
  EXPECT_NEAR(car.speed(), 8.0, 0.5);
  EXPECT_NEAR(car.station_rate_m_s, -8.0, 0.5);
  EXPECT_NEAR(car.lateral_rate_m_s, 0.0, 0.3);
  EXPECT_EQ(car.lane, "oncoming");
  EXPECT_NEAR(car.position.x(), 47.0, 0.5);
  EXPECT_NEAR(car.position.y(), 1.75, 0.3);
  EXPECT_NEAR(car.age_s, 1.0, 1e-9);
  EXPECT_EQ(car.hits, 11);
}

TEST(Tracker, ACarAheadIsTrackedWhileTheCarItselfDrives) {
  // The returns are world points: the car's own motion must not show in the track.
  ScanWorld world(twoLaneScene(
      300.0, 10.0, -1.75,
      {"{type: car, x: 45, y: -1.75, yaw: 0, length: 4.5, width: 1.8, height: 1.5, speed: 8}"},
      6.0));
  world.run(1.0, 6.0);
  const std::vector<Track> tracks = world.tracker().tracks();
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_NEAR(tracks[0].station_rate_m_s, 8.0, 0.5);
  EXPECT_EQ(tracks[0].lane, "ego");
}

TEST(Tracker, AStaticFireTruckIsTrackedBelowPointTwoMetresPerSecondWhileTheCarApproaches) {
  ScanWorld world(twoLaneScene(200.0, 15.0, -1.75, {kFireTruck}, 8.0));
  double fastest = 0.0;
  int scans = 0;
  world.onEachScan([&] {
    for (const Track& track : world.tracker().tracks()) fastest = std::max(fastest, track.speed());
    ++scans;
  });
  // From 38 m behind the truck's rear to 8 m behind it.
  world.run(3.5, 8.0);
  const std::vector<Track> tracks = world.tracker().tracks();
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT(fastest, 0.2);
  EXPECT_EQ(tracks[0].lane, "ego");
  EXPECT_NEAR(tracks[0].position.y(), -1.75, 0.3);
  EXPECT_EQ(tracks[0].hits, scans + 1);
}

TEST(Tracker, AStaticFireTruckStaysStillWhileTheCarPassesItInTheNextLane) {
  // Alongside, more and more of the truck's side comes into view; the box grows from its rear
  // face instead of moving.
  ScanWorld world(twoLaneScene(200.0, 20.0, 1.75, {kFireTruck}, 8.0));
  double fastest = 0.0;
  world.onEachScan([&] {
    for (const Track& track : world.tracker().tracks()) fastest = std::max(fastest, track.speed());
  });
  world.run(7.0, 8.0);
  const std::vector<Track> tracks = world.tracker().tracks();
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT(fastest, 0.2);
  EXPECT_NEAR(tracks[0].position.x(), 60.0, 0.5);
  EXPECT_NEAR(tracks[0].length_m, 10.0, 0.3);
}

TEST(Tracker, TwoCarsSideBySideGetTwoTracksWithTheirOwnIdsAndLanes) {
  ScanWorld world(twoLaneScene(
      200.0, 10.0, -1.75,
      {"{type: car, x: 40, y: -1.75, yaw: 0, length: 4.5, width: 1.8, height: 1.5, speed: 4}",
       "{type: car, x: 42, y: 1.75, yaw: 3.14159265, length: 4.5, width: 1.8, height: 1.5, "
       "speed: 4}"}));
  world.run(1.5);
  std::vector<Track> tracks = world.tracker().tracks();
  ASSERT_EQ(tracks.size(), 2u);
  std::sort(tracks.begin(), tracks.end(),
            [](const Track& a, const Track& b) { return a.lateral_m < b.lateral_m; });
  EXPECT_NE(tracks[0].id, tracks[1].id);
  EXPECT_EQ(tracks[0].lane, "ego");
  EXPECT_EQ(tracks[1].lane, "oncoming");
  EXPECT_NEAR(tracks[0].station_rate_m_s, 4.0, 0.5);
  EXPECT_NEAR(tracks[1].station_rate_m_s, -4.0, 0.5);
}

TEST(Tracker, ATrackIsReportedFromItsThirdScanOn) {
  ScanWorld world(twoLaneScene(200.0, 10.0, -1.75, {kFireTruck}));
  EXPECT_TRUE(world.tracker().tracks().empty()) << "one scan";
  world.run(0.1);
  EXPECT_TRUE(world.tracker().tracks().empty()) << "two scans";
  world.run(0.1);
  ASSERT_EQ(world.tracker().tracks().size(), 1u);
  EXPECT_EQ(world.tracker().tracks()[0].hits, 3);
}

TEST(Tracker, ATrackIsDroppedAfterItsObjectHasLeft) {
  // The car drives off the road's end at x = 200 after about 2.7 s.
  ScanWorld world(
      twoLaneScene(200.0, 165.0, -1.75,
                   {"{type: car, x: 175, y: -1.75, yaw: 0, length: 4.5, width: 1.8, height: 1.5, "
                    "speed: 10}"}));
  world.run(1.0);
  ASSERT_EQ(world.tracker().tracks().size(), 1u);
  const int id = world.tracker().tracks()[0].id;
  world.run(1.4);
  ASSERT_EQ(world.tracker().tracks().size(), 1u);
  EXPECT_EQ(world.tracker().tracks()[0].id, id);
  world.run(1.5);
  EXPECT_TRUE(world.tracker().tracks().empty());
}

TEST(Tracker, ATrackCoastsThroughAFewScansWithoutReturns) {
  Tracker tracker(twoLaneScene(100.0, 10.0, -1.75, {}).road);
  const geometry::Vec2 sensor(10.0, -1.75);
  for (int scan = 0; scan < 10; ++scan) {
    const double x = 40.0 + 0.5 * scan;
    tracker.update(sensor, {{x, -1.5}, {x, -2.0}}, 0.1 * scan);
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_NEAR(tracker.tracks()[0].station_rate_m_s, 5.0, 0.05);
  for (int scan = 10; scan < 15; ++scan) tracker.update(sensor, {}, 0.1 * scan);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].misses, 5);
  EXPECT_NEAR(tracker.tracks()[0].position.x(), 40.0 + 0.5 * 14, 0.1);
  tracker.update(sensor, {}, 1.5);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, PredictsAlongItsVelocity) {
  Track track;
  track.position = {10.0, 2.0};
  track.velocity = {-8.0, 0.5};
  const geometry::Vec2 later = predictedPosition(track, 2.0);
  EXPECT_DOUBLE_EQ(later.x(), -6.0);
  EXPECT_DOUBLE_EQ(later.y(), 3.0);
}

TEST(Tracker, RejectsAScanOlderThanThePreviousOne) {
  Tracker tracker(twoLaneScene(100.0, 10.0, -1.75, {}).road);
  tracker.update({10.0, -1.75}, {}, 2.0);
  try {
    tracker.update({10.0, -1.75}, {}, 1.5);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "Tracker::update: scan at 1.500000 s is older than the previous one at "
                 "2.000000 s");
  }
}

TEST(Tracker, RejectsSettingsOutOfRange) {
  TrackerSettings settings;
  settings.hits_to_confirm = 0;
  EXPECT_THROW(Tracker(twoLaneScene(100.0, 10.0, -1.75, {}).road, settings), std::invalid_argument);
}

}  // namespace
}  // namespace p2p::perception
