// Goals as users send them (rviz 2D Nav Goal, rostopic pub): accepted in the map frame,
// refused with a clear reason otherwise; the tracks as rviz markers. No roscore needed.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "../planning/two_lane_road.hpp"
#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/ros/convert.hpp"

namespace p2p::ros_nodes {
namespace {

geometry_msgs::PoseStamped goalMsg(const std::string& frame, double x, double y,
                                   const geometry_msgs::Quaternion& orientation) {
  geometry_msgs::PoseStamped msg;
  msg.header.frame_id = frame;
  msg.pose.position.x = x;
  msg.pose.position.y = y;
  msg.pose.orientation = orientation;
  return msg;
}

constexpr auto kForward = world::LaneDirection::forward;

TEST(GoalFromMsg, AcceptsAGoalOnTheRoadInTheMapFrame) {
  const world::Road road = planning::test::makeTwoLaneRoad(200.0);
  const auto goal =
      goalFromMsg(goalMsg("map", 120.0, -1.75, quaternionFromYaw(0.3)), road, kForward);
  ASSERT_TRUE(goal.ok()) << goal.error();
  EXPECT_DOUBLE_EQ(goal->x, 120.0);
  EXPECT_DOUBLE_EQ(goal->y, -1.75);
  EXPECT_NEAR(goal->yaw, 0.3, 1e-12);
  EXPECT_TRUE(goalFromMsg(goalMsg("", 50.0, -4.2, quaternionFromYaw(0.0)), road, kForward).ok())
      << "no frame counts as map; the shoulder beside our lane is on the road";
  EXPECT_TRUE(goalFromMsg(goalMsg("map", 50.0, 1.75, quaternionFromYaw(geometry::kPi)), road,
                          world::LaneDirection::backward)
                  .ok())
      << "for a car that drives the other way, the other lane is its own";
}

TEST(GoalFromMsg, NormalisesAQuaternionOfAnotherLength) {
  geometry_msgs::Quaternion doubled = quaternionFromYaw(1.0);
  doubled.z *= 2.0;
  doubled.w *= 2.0;
  const auto goal = goalFromMsg(goalMsg("map", 100.0, -1.75, doubled),
                                planning::test::makeTwoLaneRoad(200.0), kForward);
  ASSERT_TRUE(goal.ok()) << goal.error();
  EXPECT_NEAR(goal->yaw, 1.0, 1e-12);
}

TEST(GoalFromMsg, RefusesWithTheReason) {
  const world::Road road = planning::test::makeTwoLaneRoad(200.0);
  EXPECT_EQ(goalFromMsg(goalMsg("base_link", 120.0, -1.75, quaternionFromYaw(0.0)), road, kForward)
                .error(),
            "goal frame 'base_link' is not 'map'; transform the goal into the map frame first");
  EXPECT_EQ(goalFromMsg(goalMsg("map", 120.0, -1.75, geometry_msgs::Quaternion()), road, kForward)
                .error(),
            "goal orientation is a zero quaternion, which is no rotation; e.g. orientation: "
            "{w: 1} for heading along +x");
  EXPECT_EQ(goalFromMsg(goalMsg("map", std::numeric_limits<double>::quiet_NaN(), -1.75,
                                quaternionFromYaw(0.0)),
                        road, kForward)
                .error(),
            "goal has a coordinate that is not finite");
  EXPECT_EQ(goalFromMsg(goalMsg("map", 120.0, 9.0, quaternionFromYaw(0.0)), road, kForward).error(),
            "goal (120.00, 9.00) is off the road (expected a point on a lane or shoulder)");
  EXPECT_FALSE(
      goalFromMsg(goalMsg("map", 250.0, -1.75, quaternionFromYaw(0.0)), road, kForward).ok())
      << "beyond the road's end";
}

TEST(GoalFromMsg, RefusesGoalsTheLaneRulesMakeUnreachable) {
  const world::Road road = planning::test::makeTwoLaneRoad(200.0);
  EXPECT_EQ(
      goalFromMsg(goalMsg("map", 120.0, 1.75, quaternionFromYaw(geometry::kPi)), road, kForward)
          .error(),
      "goal (120.00, 1.75) lies in lane 'oncoming', which runs against our direction "
      "(forward); the lane rules never let the car stop there");
  EXPECT_EQ(goalFromMsg(goalMsg("map", 120.0, 4.2, quaternionFromYaw(0.0)), road, kForward).error(),
            "goal (120.00, 4.20) lies on the shoulder beside lane 'oncoming', which runs against "
            "our direction (forward); the lane rules never let the car stop there");
  EXPECT_EQ(
      goalFromMsg(goalMsg("map", 120.0, -1.75, quaternionFromYaw(3.0)), road, kForward).error(),
      "goal (120.00, -1.75) faces backwards: its heading 3.00 rad is 3.00 rad off the "
      "lane's direction of travel (0.00 rad there); the car may not drive against it");
  EXPECT_TRUE(
      goalFromMsg(goalMsg("map", 120.0, -1.75, quaternionFromYaw(1.5)), road, kForward).ok())
      << "across the lane is not against it";
}

TEST(TransformPose, PutsAGoalGivenInTheCarsFrameIntoTheMap) {
  geometry_msgs::TransformStamped map_from_car;
  map_from_car.header.frame_id = "map";
  map_from_car.child_frame_id = "base_link";
  map_from_car.transform.translation.x = 100.0;
  map_from_car.transform.translation.y = -1.75;
  map_from_car.transform.rotation = quaternionFromYaw(0.5 * geometry::kPi);
  geometry_msgs::PoseStamped ahead = goalMsg("base_link", 20.0, 0.0, quaternionFromYaw(0.25));
  ahead.header.stamp = ros::Time(12.5);
  const geometry_msgs::PoseStamped in_map = transformPose(map_from_car, ahead);
  EXPECT_EQ(in_map.header.frame_id, "map");
  EXPECT_EQ(in_map.header.stamp, ros::Time(12.5));
  EXPECT_NEAR(in_map.pose.position.x, 100.0, 1e-9);
  EXPECT_NEAR(in_map.pose.position.y, 18.25, 1e-9);
  EXPECT_NEAR(yawOf(in_map.pose.orientation), 0.5 * geometry::kPi + 0.25, 1e-9);
}

TEST(TrackMarkers, ABoxAVelocityArrowAndALabelPerTrackAfterADeleteAll) {
  perception::Track track;
  track.id = 4;
  track.position = {80.0, 1.75};
  track.velocity = {-8.0, 0.0};
  track.length_m = 4.5;
  track.width_m = 0.1;
  track.heading_rad = 0.0;
  const auto markers = toTrackMarkers({track}, ros::Time(12.5));
  ASSERT_EQ(markers.markers.size(), 4u);
  EXPECT_EQ(markers.markers[0].action, visualization_msgs::Marker::DELETEALL);
  const auto& box = markers.markers[1];
  EXPECT_EQ(box.ns, "tracks");
  EXPECT_EQ(box.id, 4);
  EXPECT_EQ(box.header.frame_id, kMapFrame);
  EXPECT_DOUBLE_EQ(box.header.stamp.toSec(), 12.5);
  EXPECT_DOUBLE_EQ(box.pose.position.x, 80.0);
  EXPECT_DOUBLE_EQ(box.scale.x, 4.5);
  EXPECT_DOUBLE_EQ(box.scale.y, 0.3) << "a face seen edge-on still shows";
  const auto& arrow = markers.markers[2];
  EXPECT_EQ(arrow.ns, "track_velocity");
  ASSERT_EQ(arrow.points.size(), 2u);
  EXPECT_DOUBLE_EQ(arrow.points[1].x - arrow.points[0].x, -8.0);
  EXPECT_EQ(markers.markers[3].text, "T4 8.0 m/s");
}

TEST(MovingObstaclesMsg, ArePredictedFromTheirStampToTheTimeOfUseAndDroppedWhenStale) {
  control::MovingObstacle car;
  car.track_id = 7;
  car.position = {80.0, 1.75};
  car.velocity = {-10.0, 0.5};
  car.length_m = 4.5;
  car.width_m = 1.8;
  car.yaw_rad = M_PI;
  const auto msg = toMovingObstaclesMsg({car}, ros::Time(20.0));
  EXPECT_EQ(msg.header.frame_id, "map");
  ASSERT_EQ(msg.obstacles.size(), 1u);

  const auto later = fromMovingObstaclesMsg(msg, ros::Time(20.4), 1.0);
  ASSERT_EQ(later.size(), 1u);
  EXPECT_EQ(later[0].track_id, 7);
  EXPECT_NEAR(later[0].position.x(), 76.0, 1e-9);
  EXPECT_NEAR(later[0].position.y(), 1.95, 1e-9);
  EXPECT_EQ(later[0].velocity, car.velocity);
  EXPECT_EQ(later[0].length_m, 4.5);
  EXPECT_EQ(later[0].width_m, 1.8);
  EXPECT_EQ(later[0].yaw_rad, M_PI);
  EXPECT_TRUE(fromMovingObstaclesMsg(msg, ros::Time(21.5), 1.0).empty());
}

TEST(LaserScanMsg, CarriesTheStampTheBeamsAndTheTimeToTheNextScan) {
  sim::LidarScan scan;
  scan.stamp_s = 3.2;
  scan.angle_min_rad = -1.0;
  scan.angle_increment_rad = 0.5;
  scan.range_max_m = 250.0;
  scan.period_s = 0.1;
  scan.ranges = {4.0F, std::numeric_limits<float>::infinity(), 7.5F};
  const auto msg = toLaserScanMsg(scan, ros::Time(13.2));
  EXPECT_EQ(msg.header.stamp, ros::Time(13.2));
  EXPECT_EQ(msg.header.frame_id, kLaserFrame);
  EXPECT_FLOAT_EQ(msg.scan_time, 0.1F) << "the planner knows from it which scan is due next";
  EXPECT_FLOAT_EQ(msg.angle_max, 0.0F);
  EXPECT_FLOAT_EQ(msg.range_max, 250.0F);
  ASSERT_EQ(msg.ranges.size(), 3u);
  EXPECT_TRUE(std::isinf(msg.ranges[1]));
}

}  // namespace
}  // namespace p2p::ros_nodes
