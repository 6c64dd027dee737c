// Observes the full stack from outside, as a user would, and checks how a scenario ends.
// Parameters (private) pick the expectations, so one executable serves every .test file:
//   ~scenario             scenario file (goal and time limit)
//   ~expect               goal_reached | operator
//   ~expect_bt_failure    true: at least one /bt/failure; false: never one
//   ~expect_swaps         exact number of hot swaps (new /bt/tree after the baseline)
//   ~max_pipeline_runs    upper bound on /agents/report messages (-1: no bound)
//   ~min_pipeline_runs    lower bound on /agents/report messages
//   ~replan_instruction   published on /agents/replan once the car drives faster than
//                         ~replan_at_speed m/s; with ~expect stopped_on_shoulder the car
//                         must then stop after a swap with its right side over the edge of
//                         the lane it started in (the test scenarios run along +x)
//   ~vehicle              vehicle file (the car's width), for stopped_on_shoulder
#include <cmath>
#include <mutex>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Int32.h>
#include <std_msgs/String.h>

#include "prompts_to_pavement/BtFailure.h"
#include "prompts_to_pavement/world/scenario.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace {

struct Observed {
  std::mutex mutex;
  std::optional<nav_msgs::Odometry> odom;
  int collisions = 0;
  int bt_failures = 0;
  int trees = 0;  // the latched baseline counts as the first
  int reports = 0;
  std::string status;
  std::optional<std::string> operator_request;
};

class StackOutcome : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle nh;
    subs_.push_back(nh.subscribe<nav_msgs::Odometry>("odom", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.odom = *msg;
    }));
    subs_.push_back(nh.subscribe<std_msgs::Int32>("sim/collisions", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.collisions = msg->data;
    }));
    subs_.push_back(
        nh.subscribe<prompts_to_pavement::BtFailure>("bt/failure", 10, [this](const auto&) {
          std::lock_guard<std::mutex> lock(seen_.mutex);
          ++seen_.bt_failures;
        }));
    subs_.push_back(nh.subscribe<std_msgs::String>("bt/tree", 10, [this](const auto&) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      ++seen_.trees;
    }));
    subs_.push_back(nh.subscribe<std_msgs::String>("agents/report", 10, [this](const auto&) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      ++seen_.reports;
    }));
    subs_.push_back(nh.subscribe<std_msgs::String>("bt/status", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.status = msg->data.substr(0, msg->data.find('\n'));
    }));
    subs_.push_back(nh.subscribe<std_msgs::String>("operator_request", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.operator_request = msg->data;
    }));
    replan_pub_ = nh.advertise<std_msgs::String>("agents/replan", 1);
    spinner_.start();
  }

  ros::AsyncSpinner spinner_{2};
  std::vector<ros::Subscriber> subs_;
  ros::Publisher replan_pub_;
  Observed seen_;
};

TEST_F(StackOutcome, EndsAsTheScenarioExpects) {
  ros::NodeHandle private_nh("~");
  std::string scenario_path;
  ASSERT_TRUE(private_nh.getParam("scenario", scenario_path));
  const auto scenario = p2p::world::loadScenario(scenario_path);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const std::string expect = private_nh.param<std::string>("expect", "goal_reached");
  const bool expect_bt_failure = private_nh.param("expect_bt_failure", false);
  const int expect_swaps = private_nh.param("expect_swaps", 0);
  const int max_runs = private_nh.param("max_pipeline_runs", -1);
  const int min_runs = private_nh.param("min_pipeline_runs", 0);
  const std::string instruction = private_nh.param<std::string>("replan_instruction", "");
  const double replan_at_speed = private_nh.param("replan_at_speed", 3.0);
  // Where a pulled-over car's centre must end: right of the start lane's edge by more than
  // half the car's width.
  double shoulder_line_y = -1e9;
  if (expect == "stopped_on_shoulder") {
    std::string vehicle_path;
    ASSERT_TRUE(private_nh.getParam("vehicle", vehicle_path));
    const auto vehicle = p2p::world::loadVehicleParams(vehicle_path);
    ASSERT_TRUE(vehicle.ok()) << vehicle.error();
    const auto lane = scenario->road.laneAt({scenario->ego.x, scenario->ego.y});
    ASSERT_TRUE(lane.has_value());
    shoulder_line_y = lane->lane->rightEdge() + 0.5 * vehicle->width_m;
  }

  while (ros::ok() && ros::Time::now().isZero()) ros::WallDuration(0.05).sleep();
  const double start_s = ros::Time::now().toSec();
  const double limit_s = scenario->time_limit_s;
  bool instructed = false;
  bool finished = false;
  while (ros::ok() && ros::Time::now().toSec() - start_s < limit_s) {
    {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      if (!instruction.empty() && !instructed && seen_.odom &&
          seen_.odom->twist.twist.linear.x > replan_at_speed) {
        std_msgs::String msg;
        msg.data = instruction;
        replan_pub_.publish(msg);
        instructed = true;
      }
      const bool stopped = seen_.odom && std::abs(seen_.odom->twist.twist.linear.x) < 0.05;
      if (expect == "goal_reached" && seen_.status.rfind("GOAL REACHED", 0) == 0) finished = true;
      if (expect == "operator" && seen_.operator_request && stopped) finished = true;
      if (expect == "stopped_on_shoulder" && instructed && seen_.trees >= 2 && stopped &&
          seen_.status.rfind("GOAL REACHED", 0) != 0 && seen_.odom &&
          seen_.odom->pose.pose.position.y < shoulder_line_y) {
        finished = true;
      }
    }
    if (finished) break;
    {
      // An operator request or a reached goal ends every other expectation early (and
      // fails it below).
      std::lock_guard<std::mutex> lock(seen_.mutex);
      if (expect != "operator" && seen_.operator_request) break;
      if (expect != "goal_reached" && seen_.status.rfind("GOAL REACHED", 0) == 0) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  // Let late messages (a swap, a collision) arrive before judging.
  ros::WallDuration(1.0).sleep();

  std::lock_guard<std::mutex> lock(seen_.mutex);
  ASSERT_TRUE(seen_.odom.has_value());
  const auto& position = seen_.odom->pose.pose.position;
  ROS_INFO("ended after %.1f s of sim time with the car at (%.2f, %.2f); last status: %s",
           ros::Time::now().toSec() - start_s, position.x, position.y, seen_.status.c_str());
  EXPECT_TRUE(finished) << "did not end as '" << expect << "' within " << limit_s
                        << " s of sim time; last status: " << seen_.status << "; car at ("
                        << position.x << ", " << position.y << ")";
  EXPECT_EQ(seen_.collisions, 0);
  if (expect == "goal_reached") {
    EXPECT_LE(std::hypot(position.x - scenario->goal.x, position.y - scenario->goal.y), 1.0);
  }
  if (expect_bt_failure) {
    EXPECT_GE(seen_.bt_failures, 1);
  } else {
    EXPECT_EQ(seen_.bt_failures, 0);
  }
  EXPECT_EQ(seen_.trees - 1, expect_swaps);
  EXPECT_GE(seen_.reports, min_runs);
  if (max_runs >= 0) EXPECT_LE(seen_.reports, max_runs);
  if (expect == "operator") EXPECT_TRUE(seen_.operator_request.has_value());
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_stack_outcome");
  return RUN_ALL_TESTS();
}
