#include <gtest/gtest.h>

#include <stdexcept>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/geometry/polyline.hpp"

namespace p2p::geometry {
namespace {

TEST(Angles, NormalizeWrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(normalizeAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(normalizeAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(normalizeAngle(2.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(normalizeAngle(-0.25), -0.25, 1e-12);
  EXPECT_NEAR(angleDifference(-3.0, 3.0), 2.0 * kPi - 6.0, 1e-12);
}

TEST(Frames, LocalAndWorldAreInverse) {
  const Pose2D frame{2.0, -1.0, 0.7};
  const Vec2 world = toWorld(frame, Vec2(3.0, 1.5));
  const Vec2 local = toLocal(frame, world);
  EXPECT_NEAR(local.x(), 3.0, 1e-12);
  EXPECT_NEAR(local.y(), 1.5, 1e-12);
  const Pose2D ahead = offsetPose({0.0, 0.0, kPi / 2}, 2.0, 1.0);
  EXPECT_NEAR(ahead.x, -1.0, 1e-12);
  EXPECT_NEAR(ahead.y, 2.0, 1e-12);
}

TEST(Polyline, RejectsFewerThanTwoDistinctPoints) {
  EXPECT_THROW(Polyline({Vec2(1, 1), Vec2(1, 1)}), std::invalid_argument);
}

TEST(Polyline, StationsPointsAndHeadingsAlongAnLShape) {
  const Polyline line({Vec2(0, 0), Vec2(10, 0), Vec2(10, 5)});
  EXPECT_DOUBLE_EQ(line.length(), 15.0);
  EXPECT_TRUE(line.pointAt(12.0).isApprox(Vec2(10, 2)));
  EXPECT_TRUE(line.pointAt(-3.0).isApprox(Vec2(0, 0)));
  EXPECT_TRUE(line.pointAt(99.0).isApprox(Vec2(10, 5)));
  EXPECT_NEAR(line.headingAt(4.0), 0.0, 1e-12);
  EXPECT_NEAR(line.headingAt(11.0), kPi / 2, 1e-12);
  EXPECT_TRUE(line.offsetPoint(4.0, 2.0).isApprox(Vec2(4, 2)));
}

TEST(Polyline, ProjectionGivesStationSignedLateralAndHeading) {
  const Polyline line({Vec2(0, 0), Vec2(10, 0), Vec2(10, 5)});
  const PolylineProjection left = line.project(Vec2(3, 2));
  EXPECT_NEAR(left.station_m, 3.0, 1e-12);
  EXPECT_NEAR(left.lateral_m, 2.0, 1e-12);
  EXPECT_NEAR(left.heading_rad, 0.0, 1e-12);
  const PolylineProjection right = line.project(Vec2(12, 3));
  EXPECT_NEAR(right.station_m, 13.0, 1e-12);
  EXPECT_NEAR(right.lateral_m, -2.0, 1e-12);
  EXPECT_NEAR(right.heading_rad, kPi / 2, 1e-12);
}

TEST(Polyline, OffsetKeepsDistanceAtACorner) {
  const Polyline line({Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)});
  const Polyline outer = line.offset(-1.0);
  ASSERT_EQ(outer.points().size(), 3u);
  EXPECT_TRUE(outer.points()[1].isApprox(Vec2(11, -1)));
  EXPECT_NEAR(line.project(outer.pointAt(5.0)).lateral_m, -1.0, 1e-9);
}

TEST(OrientedBox, CornersAndContainment) {
  const OrientedBox box{Vec2(1, 1), kPi / 2, 4.0, 2.0};
  const auto corners = box.corners();
  EXPECT_TRUE(corners[0].isApprox(Vec2(0, 3)));  // front-left of a box facing +y
  EXPECT_TRUE(corners[2].isApprox(Vec2(2, -1)));
  EXPECT_TRUE(box.contains(Vec2(1.9, 2.9)));
  EXPECT_FALSE(box.contains(Vec2(2.1, 1.0)));
}

TEST(OrientedBox, SeparatingAxisTestFindsRotatedGaps) {
  const OrientedBox a{Vec2(0, 0), 0.0, 4.0, 2.0};
  EXPECT_TRUE(overlaps(a, {Vec2(3.9, 0), 0.0, 4.0, 2.0}));
  EXPECT_FALSE(overlaps(a, {Vec2(4.1, 0), 0.0, 4.0, 2.0}));
  // A diamond whose bounding box overlaps `a` but which stays clear of its corner.
  EXPECT_FALSE(overlaps(a, {Vec2(3.0, 2.0), kPi / 4, 1.0, 1.0}));
  EXPECT_TRUE(overlaps(a, {Vec2(2.5, 1.2), kPi / 4, 1.0, 1.0}));
}

TEST(OrientedBox, RayHitsNearFaceAndMissesBeside) {
  const OrientedBox box{Vec2(10, 0), 0.0, 2.0, 2.0};
  const auto hit = intersectRay(box, Vec2(0, 0), Vec2(1, 0), 50.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit, 9.0, 1e-12);
  EXPECT_FALSE(intersectRay(box, Vec2(0, 0), Vec2(0, 1), 50.0).has_value());
  EXPECT_FALSE(intersectRay(box, Vec2(0, 0), Vec2(1, 0), 8.0).has_value());
  EXPECT_NEAR(*intersectRay(box, Vec2(10, 0), Vec2(1, 0), 50.0), 0.0, 1e-12);
}

TEST(OrientedBox, RaySegmentCrossing) {
  const auto t = intersectRaySegment(Vec2(0, 0), Vec2(0, 1), Vec2(-1, 3), Vec2(1, 3), 10.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 3.0, 1e-12);
  EXPECT_FALSE(intersectRaySegment(Vec2(0, 0), Vec2(0, -1), Vec2(-1, 3), Vec2(1, 3), 10.0));
}

TEST(BoxFootprint, PlacesTheBoxAheadOfTheRearAxle) {
  const BoxFootprint footprint{4.7, 1.9, 1.45};
  EXPECT_NEAR(footprint.frontOffset(), 3.8, 1e-12);
  EXPECT_NEAR(footprint.rearOffset(), 0.9, 1e-12);
  const OrientedBox box = footprint.at({10.0, 0.0, kPi});
  EXPECT_TRUE(box.center.isApprox(Vec2(8.55, 0.0)));
}

TEST(Pose2D, DescribesItselfToTheCentimetreForMessages) {
  EXPECT_EQ(describe(Pose2D{72.99999955989807, 1.75, -0.004}), "(73.00, 1.75, yaw -0.00)");
}

}  // namespace
}  // namespace p2p::geometry
