#include <gtest/gtest.h>

#include <cmath>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/sim/lidar.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::sim {
namespace {

using geometry::kPi;
using geometry::Vec2;

const world::Road& straightRoad() {
  static const world::Road road(geometry::Polyline({Vec2(0, 0), Vec2(200, 0)}),
                                {{"ego", -1.75, 3.5, world::LaneDirection::forward},
                                 {"oncoming", 1.75, 3.5, world::LaneDirection::backward}},
                                1.0);
  return road;
}

// Beam index of `angle` in a 360-beam full-circle scan (angle_min = -pi, 1 degree apart).
std::size_t beamAt(double angle_rad) {
  return static_cast<std::size_t>(std::lround((angle_rad + kPi) / (2 * kPi / 360)));
}

constexpr double kCellM = 0.2;

TEST(Lidar, BeamTowardABoxReturnsItsNearFace) {
  Lidar lidar{LidarConfig{}};
  const geometry::OrientedBox truck{Vec2(30.0, -1.75), 0.0, 10.0, 2.5};
  const LidarScan scan = lidar.scan({10.0, -1.75, 0.0}, straightRoad(), {truck}, 0.0);
  ASSERT_EQ(scan.ranges.size(), 360u);
  EXPECT_NEAR(scan.angle_min_rad, -kPi, 1e-12);
  EXPECT_NEAR(scan.ranges[beamAt(0.0)], 15.0, kCellM);
  // 4 degrees to the left the beam still hits the rear face (at 15 m it spans +-4.8 deg).
  const double left = 4.0 * kPi / 180.0;
  EXPECT_NEAR(scan.ranges[beamAt(left)], 15.0 / std::cos(left), kCellM);
  // 5 degrees to the left it passes beside it, on to the left road edge (y = 4.5).
  EXPECT_NEAR(scan.ranges[beamAt(5.0 * kPi / 180.0)], 6.25 / std::sin(5.0 * kPi / 180.0), kCellM);
  EXPECT_DOUBLE_EQ(scan.period_s, 0.1) << "10 Hz: the next scan is due 0.1 s later";
}

TEST(Lidar, BeamTowardARotatedBoxHitsItsCorner) {
  Lidar lidar{LidarConfig{}};
  // A 2 x 2 m box turned 45 deg at 20 m: its nearest corner is sqrt(2) m closer.
  const geometry::OrientedBox box{Vec2(30.0, -1.75), kPi / 4, 2.0, 2.0};
  const LidarScan scan = lidar.scan({10.0, -1.75, 0.0}, straightRoad(), {box}, 0.0);
  EXPECT_NEAR(scan.ranges[beamAt(0.0)], 20.0 - std::sqrt(2.0), kCellM);
}

TEST(Lidar, SeesTheRoadEdgesAndNothingBeyondRange) {
  LidarConfig config;
  config.max_range_m = 50.0;
  Lidar lidar{config};
  const LidarScan scan = lidar.scan({10.0, -1.75, 0.0}, straightRoad(), {}, 0.0);
  EXPECT_NEAR(scan.ranges[beamAt(-kPi / 2)], 2.75, kCellM);  // right edge at y = -4.5
  EXPECT_NEAR(scan.ranges[beamAt(kPi / 2)], 6.25, kCellM);   // left edge at y = 4.5
  EXPECT_TRUE(std::isinf(scan.ranges[beamAt(0.0)]));         // along the road: no return
  // 3.2 deg to the right the right edge is just within 50 m.
  EXPECT_TRUE(std::isinf(scan.ranges[beamAt(-3 * kPi / 180)]));
  EXPECT_NEAR(scan.ranges[beamAt(-4 * kPi / 180)], 2.75 / std::sin(4 * kPi / 180), kCellM);
}

TEST(Lidar, SeesAVehicleBeyondTheCurb) {
  Lidar lidar{LidarConfig{}};
  // A car off the road's left edge (y = 4.5), beside the road at y = 8: the beam straight
  // left crosses the curb at 6.25 m and returns the car's near side at 8 - 0.9 + 1.75 m.
  const geometry::OrientedBox parked{Vec2(10.0, 8.0), 0.0, 4.5, 1.8};
  const LidarScan scan = lidar.scan({10.0, -1.75, 0.0}, straightRoad(), {parked}, 0.0);
  EXPECT_NEAR(scan.ranges[beamAt(kPi / 2)], 8.85, kCellM);
  EXPECT_NEAR(scan.ranges[beamAt(-kPi / 2)], 2.75, kCellM) << "the curb where no car stands";
}

TEST(Lidar, HitPointsLieOnTheGeometry) {
  Lidar lidar{LidarConfig{}};
  const geometry::OrientedBox truck{Vec2(30.0, -1.75), 0.0, 10.0, 2.5};
  const LidarScan scan = lidar.scan({10.0, -1.75, 0.3}, straightRoad(), {truck}, 1.5);
  EXPECT_DOUBLE_EQ(scan.stamp_s, 1.5);
  for (const Vec2& point : scan.hitPoints()) {
    const bool on_edge = std::abs(std::abs(point.y()) - 4.5) < 1e-6;
    const bool on_truck = truck.contains(point + 1e-6 * (truck.center - point).normalized());
    EXPECT_TRUE(on_edge || on_truck) << point.transpose();
  }
}

TEST(Lidar, NoiseIsSeededAndBounded) {
  LidarConfig config;
  config.noise_std_m = 0.05;
  const geometry::OrientedBox truck{Vec2(30.0, -1.75), 0.0, 10.0, 2.5};
  Lidar first{config, 7};
  Lidar second{config, 7};
  Lidar other{config, 8};
  const LidarScan a = first.scan({10.0, -1.75, 0.0}, straightRoad(), {truck}, 0.0);
  const LidarScan b = second.scan({10.0, -1.75, 0.0}, straightRoad(), {truck}, 0.0);
  const LidarScan c = other.scan({10.0, -1.75, 0.0}, straightRoad(), {truck}, 0.0);
  EXPECT_EQ(a.ranges, b.ranges);
  EXPECT_NE(a.ranges, c.ranges);
  EXPECT_NEAR(a.ranges[beamAt(0.0)], 15.0, 0.3);
}

TEST(Lidar, LimitedFieldOfViewSpansItSymmetrically) {
  LidarConfig config;
  config.beam_count = 181;
  config.fov_rad = kPi;
  Lidar lidar{config};
  const LidarScan scan = lidar.scan({10.0, -1.75, 0.0}, straightRoad(), {}, 0.0);
  EXPECT_NEAR(scan.angle_min_rad, -kPi / 2, 1e-12);
  EXPECT_NEAR(scan.angle_increment_rad, kPi / 180, 1e-12);
  EXPECT_NEAR(scan.ranges.front(), 2.75, kCellM);  // straight right
  EXPECT_NEAR(scan.ranges.back(), 6.25, kCellM);   // straight left
}

}  // namespace
}  // namespace p2p::sim
