// planner_server plans on the state a goal names, whichever message arrives first: the
// costmap clear it names counts though the /costmap/clear message has not come (or never
// does), and a goal sent before the scan due at its state_stamp waits for that scan. Scans come
// from this test (a wall across the whole road 25 m ahead of the car), through a static tf, so
// every stamp is the test's own. ~scenario: the planner's scenario file (a straight road along x).
#include <cmath>
#include <limits>
#include <string>

#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Header.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "prompts_to_pavement/ComputePathToPoseAction.h"
#include "prompts_to_pavement/world/scenario.hpp"

namespace {

using PlanClient = actionlib::SimpleActionClient<prompts_to_pavement::ComputePathToPoseAction>;

constexpr char kSensorFrame[] = "planner_state_lidar";
constexpr double kScanPeriod_s = 0.1;
constexpr double kWallAhead_m = 25.0;
constexpr double kWallHalfLength_m = 8.0;  // beyond both road edges

geometry_msgs::PoseStamped poseStamped(double x, double y, double yaw) {
  geometry_msgs::PoseStamped pose;
  pose.header.frame_id = "map";
  pose.pose.position.x = x;
  pose.pose.position.y = y;
  pose.pose.orientation.z = std::sin(yaw / 2.0);
  pose.pose.orientation.w = std::cos(yaw / 2.0);
  return pose;
}

class PlannerState : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle private_nh("~");
    const auto scenario = p2p::world::loadScenario(private_nh.param<std::string>("scenario", ""));
    ASSERT_TRUE(scenario.ok()) << scenario.error();
    ego_ = scenario.value().ego;
    goal_ = scenario.value().goal;

    geometry_msgs::TransformStamped sensor;
    sensor.header.frame_id = "map";
    sensor.child_frame_id = kSensorFrame;
    sensor.transform.translation.x = ego_.x;
    sensor.transform.translation.y = ego_.y;
    sensor.transform.rotation.w = 1.0;
    tf_broadcaster_.sendTransform(sensor);

    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 5);
    clear_pub_ = nh_.advertise<std_msgs::Header>("costmap/clear", 5);
    ASSERT_TRUE(client_.waitForServer(ros::Duration(60.0))) << "compute_path_to_pose is not up";
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
    while ((scan_pub_.getNumSubscribers() == 0 || clear_pub_.getNumSubscribers() == 0) &&
           ros::WallTime::now() < deadline) {
      ros::WallDuration(0.05).sleep();
    }
    ASSERT_GT(scan_pub_.getNumSubscribers(), 0u);
    ASSERT_GT(clear_pub_.getNumSubscribers(), 0u);
  }

  /// A scan from the car's start, with the wall across the road or with nothing in range.
  void publishScan(double stamp_s, bool wall) {
    sensor_msgs::LaserScan scan;
    scan.header.stamp = ros::Time(stamp_s);
    scan.header.frame_id = kSensorFrame;
    scan.angle_min = static_cast<float>(-M_PI / 2.0);
    scan.angle_increment = static_cast<float>(M_PI / 720.0);
    scan.angle_max = static_cast<float>(M_PI / 2.0);
    scan.scan_time = static_cast<float>(kScanPeriod_s);
    scan.range_max = 100.0F;
    for (int i = 0; i <= 720; ++i) {
      const double angle = scan.angle_min + i * static_cast<double>(scan.angle_increment);
      const double range = std::cos(angle) > 1e-3 ? kWallAhead_m / std::cos(angle) : 1e9;
      const bool on_wall = wall && std::abs(range * std::sin(angle)) <= kWallHalfLength_m;
      scan.ranges.push_back(on_wall ? static_cast<float>(range)
                                    : std::numeric_limits<float>::infinity());
    }
    scan_pub_.publish(scan);
  }

  void publishClear(double stamp_s) {
    std_msgs::Header clear;
    clear.stamp = ros::Time(stamp_s);
    clear_pub_.publish(clear);
  }

  void sendGoal(double state_stamp_s, double cleared_at_s) {
    prompts_to_pavement::ComputePathToPoseGoal goal;
    goal.goal = poseStamped(goal_.x, goal_.y, goal_.yaw);
    goal.use_start = true;
    goal.start = poseStamped(ego_.x, ego_.y, ego_.yaw);
    goal.state_stamp = ros::Time(state_stamp_s);
    goal.cleared_at = ros::Time(cleared_at_s);
    client_.sendGoal(goal);
  }

  /// The result's error code (0: a path) once the goal is done.
  int awaitErrorCode() {
    EXPECT_TRUE(client_.waitForResult(ros::Duration(120.0))) << "no answer";
    const auto result = client_.getResult();
    EXPECT_TRUE(result);
    return result ? result->error_code : -1;
  }

  /// Whether the planner has answered by now (with a goal waiting for its state it must not).
  bool answered() { return client_.getState().isDone(); }

  ros::NodeHandle nh_;
  tf2_ros::StaticTransformBroadcaster tf_broadcaster_;
  ros::Publisher scan_pub_, clear_pub_;
  PlanClient client_{nh_, "compute_path_to_pose", /*spin_thread=*/true};
  p2p::geometry::Pose2D ego_, goal_;
};

TEST_F(PlannerState, AGoalIsPlannedOnTheClearAndTheScansItNames) {
  publishScan(1.0, /*wall=*/true);
  sendGoal(1.0, 0.0);
  EXPECT_EQ(awaitErrorCode(), 4) << "the wall across the road leaves no path";

  // The clear the goal names counts though its /costmap/clear never came.
  sendGoal(1.0, 1.05);
  EXPECT_EQ(awaitErrorCode(), 0) << "the clear of 1.05 s took the wall away";

  // A scan from before the clear that arrives after it shows nothing the clear forgot.
  publishScan(1.0, /*wall=*/true);
  sendGoal(1.0, 1.05);
  EXPECT_EQ(awaitErrorCode(), 0) << "the late scan of 1.0 s put the wall back";

  // Sent before the scan due at its state_stamp (the wall seen again): planned with it.
  sendGoal(1.1, 1.05);
  ros::WallDuration(0.5).sleep();
  EXPECT_FALSE(answered()) << "planned before the scan of 1.1 s arrived";
  publishScan(1.1, /*wall=*/true);
  EXPECT_EQ(awaitErrorCode(), 4) << "the scan of 1.1 s shows the wall again";

  // Asked again for the state it has: answered at once, alike.
  sendGoal(1.1, 1.05);
  EXPECT_EQ(awaitErrorCode(), 4);

  // A clear sent by hand, without a stamp, is for now.
  publishClear(0.0);
  int error_code = 4;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (error_code != 0 && ros::WallTime::now() < deadline) {
    sendGoal(1.1, 0.0);
    error_code = awaitErrorCode();
  }
  EXPECT_EQ(error_code, 0) << "the /costmap/clear without a stamp did not clear";
}

TEST_F(PlannerState, AStateThatNeverArrivesIsWaitedForOnlyUpToTheSafetyNet) {
  publishScan(2.0, /*wall=*/false);
  const ros::WallTime sent = ros::WallTime::now();
  sendGoal(9.0, 0.0);
  EXPECT_EQ(awaitErrorCode(), 0) << "planned on the free road it has";
  EXPECT_GE((ros::WallTime::now() - sent).toSec(), 0.9) << "the net is ~state_wait_s (1 s)";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_state");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
