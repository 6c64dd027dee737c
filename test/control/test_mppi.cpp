#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "../planning/two_lane_road.hpp"
#include "prompts_to_pavement/control/controller.hpp"
#include "prompts_to_pavement/control/critic_registry.hpp"
#include "prompts_to_pavement/control/critics/obstacle_critic.hpp"
#include "prompts_to_pavement/control/critics/prefer_forward_critic.hpp"
#include "prompts_to_pavement/control/motion_model.hpp"
#include "prompts_to_pavement/control/optimizer.hpp"
#include "prompts_to_pavement/planning/road_costmap.hpp"

namespace p2p::control {
namespace {

using geometry::Pose2D;

std::string writeTempYaml(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

planning::Path straightPath(double from_x, double to_x, double y) {
  planning::Path path;
  for (double x = from_x; x <= to_x + 1e-9; x += 0.25) path.poses.push_back({x, y, 0.0});
  return path;
}

const std::vector<MovingObstacle> kNoMovingObstacles;

// Smaller batches keep the unit tests quick; the benchmark uses the shipped settings.
MppiSettings smallSettings() {
  MppiSettings settings;
  settings.batch_size = 300;
  return settings;
}

TEST(MppiSettings, LoadsTheShippedFile) {
  const world::Result<MppiSettings> settings =
      loadMppiSettings(std::string(P2P_SOURCE_DIR) + "/config/mppi.yaml");
  ASSERT_TRUE(settings.ok()) << settings.error();
  EXPECT_EQ(settings->batch_size, 1500);
  EXPECT_EQ(settings->time_steps, 56);
  EXPECT_DOUBLE_EQ(settings->model_dt, 0.05);
  EXPECT_EQ(settings->critics.size(), 8u);
  EXPECT_GE(settings->checks.stop_clearance_m, 1.0);
  EXPECT_DOUBLE_EQ(settings->critic_settings.at("obstacle")["near_goal_distance"].as<double>(),
                   8.0);
}

TEST(MppiSettings, UnknownKeyIsAnErrorNamingFileLineAndField) {
  const std::string path =
      writeTempYaml("mppi_unknown.yaml", "batch_size: 100\ngoal:\n  weight: 2\n  wieght: 3\n");
  const world::Result<MppiSettings> settings = loadMppiSettings(path);
  ASSERT_FALSE(settings.ok());
  EXPECT_EQ(settings.error(),
            path +
                ":4: goal.wieght: unknown key (expected one of: weight, overshoot_weight, "
                "activation_distance)");
}

TEST(MppiSettings, StopClearanceBelowOneMetreIsRejected) {
  const std::string path = writeTempYaml("mppi_clearance.yaml", "checks: {stop_clearance: 0.5}\n");
  const world::Result<MppiSettings> settings = loadMppiSettings(path);
  ASSERT_FALSE(settings.ok());
  EXPECT_NE(settings.error().find(":1: checks.stop_clearance: expected a number of metres >= 1"),
            std::string::npos)
      << settings.error();
}

TEST(MppiSettings, WrongTypeIsRejected) {
  const std::string path = writeTempYaml("mppi_type.yaml", "batch_size: many\n");
  const world::Result<MppiSettings> settings = loadMppiSettings(path);
  ASSERT_FALSE(settings.ok());
  EXPECT_EQ(settings.error(), path + ":1: batch_size: expected a positive integer");
}

TEST(Optimizer, UnknownCriticNameIsAnError) {
  MppiSettings settings = smallSettings();
  settings.critics = {"obstacle", "lane_keeping"};
  const auto optimizer = Optimizer::create(settings);
  ASSERT_FALSE(optimizer.ok());
  EXPECT_NE(optimizer.error().find("unknown MPPI critic 'lane_keeping'"), std::string::npos);
}

TEST(Optimizer, ShiftDropsTheFirstStepsAndRepeatsTheLast) {
  auto optimizer = Optimizer::create(smallSettings());
  ASSERT_TRUE(optimizer.ok());
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  const planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  PathTracker tracker(straightPath(10.0, 90.0, -1.75));
  OptimizerInput input{{20.0, -1.75, 0.0}, 5.0, &costmap, &tracker, tracker.length(), 8.0};
  const ControlSequence before = optimizer.value()->optimize(input);
  optimizer.value()->shiftControlSequence(2);
  const ControlSequence& after = optimizer.value()->controlSequence();
  const int n = static_cast<int>(before.v.size());
  EXPECT_FLOAT_EQ(after.v[0], before.v[2]);
  EXPECT_FLOAT_EQ(after.w[n - 3], before.w[n - 1]);
  EXPECT_FLOAT_EQ(after.v[n - 1], before.v[n - 1]);
}

TEST(BicycleMotionModel, LimitsSpeedAccelerationAndYawRate) {
  const world::VehicleParams vehicle;
  const BicycleMotionModel model(vehicle);
  ControlSamples controls;
  controls.resize(2, 3);
  controls.v << 20.0f, 20.0f, 20.0f, -10.0f, -10.0f, -10.0f;
  controls.w.setConstant(5.0f);
  model.applyLimits(controls, 11.9, 0.05);
  EXPECT_FLOAT_EQ(controls.v(0, 0), 12.0f) << "capped at the top speed";
  EXPECT_NEAR(controls.v(1, 0), 11.9 - 0.15, 1e-5) << "braking at 3 m/s^2 for one step";
  EXPECT_NEAR(controls.v(1, 2), 11.9 - 0.45, 1e-5);
  EXPECT_NEAR(controls.w(0, 0), model.maxYawRate(12.0), 1e-5);
}

TEST(BicycleMotionModel, StraightRolloutCoversSpeedTimesTime) {
  const BicycleMotionModel model{world::VehicleParams{}};
  ControlSamples controls;
  controls.resize(1, 20);
  controls.v.setConstant(4.0f);
  controls.w.setZero();
  Trajectories trajectories;
  trajectories.resize(1, 20);
  model.rollout(controls, {1.0, 2.0, 0.5}, 0.05, trajectories);
  EXPECT_NEAR(trajectories.x(0, 19), 1.0 + 4.0 * std::cos(0.5), 1e-4);
  EXPECT_NEAR(trajectories.y(0, 19), 2.0 + 4.0 * std::sin(0.5), 1e-4);
  EXPECT_NEAR(trajectories.yaw(0, 19), 0.5, 1e-6);
}

TEST(BicycleMotionModel, TurningRolloutMatchesTheMidStepHeadingIntegration) {
  const BicycleMotionModel model{world::VehicleParams{}};
  ControlSamples controls;
  controls.resize(2, 56);
  controls.v.setConstant(9.0f);
  controls.w.row(0).setConstant(static_cast<float>(model.maxYawRate(9.0)));
  controls.w.row(1).setConstant(-0.7f);
  Trajectories trajectories;
  trajectories.resize(2, 56);
  const Pose2D start{3.0, -1.0, 2.5};
  model.rollout(controls, start, 0.05, trajectories);
  for (int row = 0; row < 2; ++row) {
    double x = start.x, y = start.y, yaw = start.yaw;
    for (int t = 0; t < 56; ++t) {
      const double turn = controls.w(row, t) * 0.05;
      const double mid = yaw + 0.5 * turn;
      x += 9.0 * 0.05 * std::cos(mid);
      y += 9.0 * 0.05 * std::sin(mid);
      yaw += turn;
      EXPECT_NEAR(trajectories.cos_yaw(row, t), std::cos(mid), 1e-5) << row << ", " << t;
      EXPECT_NEAR(trajectories.sin_yaw(row, t), std::sin(mid), 1e-5) << row << ", " << t;
    }
    EXPECT_NEAR(trajectories.x(row, 55), x, 1e-3);
    EXPECT_NEAR(trajectories.y(row, 55), y, 1e-3);
    EXPECT_NEAR(trajectories.yaw(row, 55), yaw, 1e-4);
  }
}

TEST(ObstacleCritic, GivesTheCollisionCostOnlyToTheSampleDrivingIntoTheBox) {
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  costmap.setLanePolicy(planning::LanePolicy::allow_oncoming);
  costmap.markBoxes({{{30.0, -1.75}, 0.0, 2.0, 2.0}});
  MppiSettings settings = smallSettings();
  ControlSamples controls;
  controls.resize(2, 40);
  controls.v.setConstant(5.0f);
  controls.w.setZero();
  Trajectories trajectories;
  trajectories.resize(2, 40);
  const BicycleMotionModel model(settings.vehicle);
  Trajectories second;
  second.resize(1, 40);
  model.rollout(controls, {15.0, -1.75, 0.0}, 0.05, trajectories);  // into the box
  ControlSamples one;
  one.resize(1, 40);
  one.v.setConstant(5.0f);
  one.w.setZero();
  model.rollout(one, {15.0, 1.75, 0.0}, 0.05, second);  // the free lane beside it
  for (Eigen::ArrayXXf Trajectories::*field :
       {&Trajectories::x, &Trajectories::y, &Trajectories::yaw, &Trajectories::cos_yaw,
        &Trajectories::sin_yaw}) {
    (trajectories.*field).row(1) = (second.*field).row(0);
  }
  PathTracker tracker(straightPath(10.0, 90.0, -1.75));
  Eigen::ArrayXf costs = Eigen::ArrayXf::Zero(2);
  const Pose2D pose{15.0, -1.75, 0.0};
  CriticData data{controls, trajectories,       pose, 5.0, costmap, tracker, tracker.length(), 8.0,
                  0.05,     kNoMovingObstacles, costs};
  createCritic("obstacle", settings)->score(data);
  EXPECT_GE(costs[0], ObstacleSettings{}.collision_cost);
  EXPECT_LT(costs[1], ObstacleSettings{}.collision_cost);
}

/// The obstacle cost of one sample standing still at `pose` while the car follows `path`.
float standingObstacleCost(const MppiSettings& settings, const planning::Costmap& costmap,
                           const Pose2D& pose, const planning::Path& path) {
  ControlSamples controls;
  controls.resize(1, 40);
  controls.v.setZero();
  controls.w.setZero();
  Trajectories trajectories;
  trajectories.resize(1, 40);
  BicycleMotionModel(settings.vehicle).rollout(controls, pose, 0.05, trajectories);
  PathTracker tracker(path);
  Eigen::ArrayXf costs = Eigen::ArrayXf::Zero(1);
  CriticData data{controls, trajectories,       pose, 0.0, costmap, tracker, tracker.length(), 8.0,
                  0.05,     kNoMovingObstacles, costs};
  createCritic("obstacle", settings)->score(data);
  return costs[0];
}

TEST(ObstacleCritic, RepelsFromTheLaneEdgeExceptNearThePathsEnd) {
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  const planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  MppiSettings settings = smallSettings();
  settings.critic_settings["obstacle"] = YAML::Load("{near_goal_distance: 5.0}");
  // 0.55 m off the lane centre, towards the lethal shoulder: free, but inside the repulsion.
  const Pose2D pose{20.0, -2.3, 0.0};
  const float far_from_goal =
      standingObstacleCost(settings, costmap, pose, straightPath(10.0, 90.0, -2.3));
  EXPECT_GT(far_from_goal, 0.0f);
  EXPECT_LT(far_from_goal, ObstacleSettings{}.collision_cost);
  EXPECT_EQ(standingObstacleCost(settings, costmap, pose, straightPath(10.0, 24.0, -2.3)), 0.0f)
      << "4 m from the path's end";
  settings.critic_settings["obstacle"] = YAML::Load("{near_goal_distance: 3.0}");
  EXPECT_EQ(standingObstacleCost(settings, costmap, pose, straightPath(10.0, 24.0, -2.3)),
            far_from_goal)
      << "outside a 3 m near-goal distance the repulsion is back";
}

TEST(PreferForwardCritic, PenalisesOnlyReverseSpeed) {
  MppiSettings settings = smallSettings();
  ControlSamples controls;
  controls.resize(2, 10);
  controls.v.row(0).setConstant(2.0f);
  controls.v.row(1).setConstant(-2.0f);
  controls.w.setZero();
  Trajectories trajectories;
  trajectories.resize(2, 10);
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  const planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  PathTracker tracker(straightPath(10.0, 90.0, -1.75));
  Eigen::ArrayXf costs = Eigen::ArrayXf::Zero(2);
  const Pose2D pose{15.0, -1.75, 0.0};
  CriticData data{controls, trajectories,       pose, 0.0, costmap, tracker, tracker.length(), 8.0,
                  0.05,     kNoMovingObstacles, costs};
  createCritic("prefer_forward", settings)->score(data);
  EXPECT_FLOAT_EQ(costs[0], 0.0f);
  EXPECT_FLOAT_EQ(costs[1], static_cast<float>(PreferForwardSettings{}.weight * 2.0));
}

TEST(ProgressChecker, FailsAfterTheAllowanceWithoutMovingAndResetsOnProgress) {
  ProgressChecker checker(0.5, 8.0);
  checker.reset({0.0, 0.0, 0.0}, 0.0);
  EXPECT_TRUE(checker.check({0.3, 0.0, 0.0}, 7.9));
  EXPECT_FALSE(checker.check({0.3, 0.0, 0.0}, 8.1));
  EXPECT_TRUE(checker.check({0.6, 0.0, 0.0}, 8.2)) << "moving on counts as progress";
  EXPECT_TRUE(checker.check({0.6, 0.0, 0.0}, 16.1));
  EXPECT_FALSE(checker.check({0.6, 0.0, 0.0}, 16.3));
}

TEST(GoalChecker, NeedsPositionHeadingAndStandstill) {
  const GoalChecker checker(0.5, 0.3, 0.1);
  const Pose2D goal{10.0, 0.0, 0.0};
  EXPECT_TRUE(checker.isGoalReached({10.3, 0.2, 0.2}, 0.05, goal));
  EXPECT_FALSE(checker.isGoalReached({10.6, 0.0, 0.0}, 0.0, goal));
  EXPECT_FALSE(checker.isGoalReached({10.0, 0.0, 0.4}, 0.0, goal));
  EXPECT_FALSE(checker.isGoalReached({10.0, 0.0, 0.0}, 0.5, goal));
}

TEST(Controller, WithoutAPathReportsNoPathAndCommandsStop) {
  auto controller = Controller::create(smallSettings());
  ASSERT_TRUE(controller.ok());
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  const planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  const ControllerOutput output =
      controller.value()->computeCommand({10.0, -1.75, 0.0}, 0.0, costmap, 0.0);
  EXPECT_EQ(output.status, ControllerStatus::no_path);
  EXPECT_EQ(output.command.v_m_s, 0.0);
  EXPECT_EQ(output.message, "no path to follow");
}

TEST(Controller, StandingBeforeABlockedPathReportsBlockedAfterTheBlockedTime) {
  auto controller = Controller::create(smallSettings());
  ASSERT_TRUE(controller.ok());
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  // Box 2 m ahead of the bumper (rear axle at 20, bumper at 23.8).
  costmap.markBoxes({{{26.8, -1.75}, 0.0, 2.0, 2.0}});
  controller.value()->setPath(straightPath(20.0, 90.0, -1.75));
  const Pose2D pose{20.0, -1.75, 0.0};
  ControllerOutput output;
  for (double t = 0.0; t <= 0.9; t += 0.05) {
    output = controller.value()->computeCommand(pose, 0.0, costmap, t);
    EXPECT_NE(output.status, ControllerStatus::blocked) << "at t = " << t;
    EXPECT_LT(output.free_distance_m, 3.0);
  }
  output = controller.value()->computeCommand(pose, 0.0, costmap, 1.05);
  EXPECT_EQ(output.status, ControllerStatus::blocked) << output.message;
  EXPECT_EQ(output.command.v_m_s, 0.0);

  controller.value()->setPath(straightPath(20.0, 90.0, -1.75));
  EXPECT_NE(controller.value()->computeCommand(pose, 0.0, costmap, 1.1).status,
            ControllerStatus::blocked)
      << "a new path starts a new blockage timer";
}

TEST(Controller, ControllersOfOneSeedCommandAlikeWhetherTheyShareTheirNoiseOrNot) {
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  const planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  const auto commandOf = [&](Controller& controller) {
    controller.setPath(straightPath(20.0, 90.0, -1.75));
    ControllerOutput output;
    for (double t = 0.0; t < 0.5; t += 0.05) {
      output = controller.computeCommand({20.0, -1.75, 0.0}, 2.0, costmap, t);
    }
    return output.command;
  };
  auto first = Controller::create(smallSettings());
  auto second = Controller::create(smallSettings());  // shares the first's noise pool
  ASSERT_TRUE(first.ok());
  ASSERT_TRUE(second.ok());
  const Command a = commandOf(*first.value());
  const Command b = commandOf(*second.value());
  first.value().reset();
  second.value().reset();
  auto third = Controller::create(smallSettings());  // draws the pool again
  ASSERT_TRUE(third.ok());
  const Command c = commandOf(*third.value());
  EXPECT_GT(a.v_m_s, 0.0);
  EXPECT_EQ(a.v_m_s, b.v_m_s);
  EXPECT_EQ(a.omega_rad_s, b.omega_rad_s);
  EXPECT_EQ(a.v_m_s, c.v_m_s);
  EXPECT_EQ(a.omega_rad_s, c.omega_rad_s);
}

TEST(Controller, ACarWhoseFootprintIsAlreadyBlockedIsToldSoNotThatTheBlockIsAhead) {
  auto controller = Controller::create(smallSettings());
  ASSERT_TRUE(controller.ok());
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  // Box 0.1 m ahead of the bumper (rear axle at 20, bumper at 23.8): within the cover.
  costmap.markBoxes({{{24.4, -1.75}, 0.0, 1.0, 2.0}});
  ASSERT_FALSE(costmap.isFootprintFree({20.0, -1.75, 0.0}));
  controller.value()->setPath(straightPath(20.0, 90.0, -1.75));
  ControllerOutput output;
  for (double t = 0.0; t <= 1.1 && output.status != ControllerStatus::blocked; t += 0.05) {
    output = controller.value()->computeCommand({20.0, -1.75, 0.0}, 0.0, costmap, t);
  }
  ASSERT_EQ(output.status, ControllerStatus::blocked) << output.message;
  EXPECT_EQ(output.message,
            "blocked: the path is obstructed where the car stands, at (20.0, -1.8): its footprint "
            "reaches an obstacle or the margin of a surface the lane policy forbids; back up, "
            "replan or change the lane policy");
  EXPECT_EQ(output.command.v_m_s, 0.0);
}

TEST(Controller, ReplannedPathsToTheSameGoalKeepTheBlockageTimer) {
  auto controller = Controller::create(smallSettings());
  ASSERT_TRUE(controller.ok());
  const world::Road road = planning::test::makeTwoLaneRoad(100.0);
  planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  costmap.markBoxes({{{26.8, -1.75}, 0.0, 2.0, 2.0}});
  const Pose2D pose{20.0, -1.75, 0.0};
  controller.value()->setPath(straightPath(20.0, 90.0, -1.75));
  // The tree replans every 0.3 s: the same goal, a path starting a little further on.
  ControllerOutput output;
  for (double t = 0.0; t <= 0.95; t += 0.05) {
    if (std::fmod(t + 1e-9, 0.3) < 0.05) {
      controller.value()->updatePath(straightPath(20.0 + t, 90.0, -1.75));
    }
    output = controller.value()->computeCommand(pose, 0.0, costmap, t);
    EXPECT_NE(output.status, ControllerStatus::blocked) << "at t = " << t;
  }
  output = controller.value()->computeCommand(pose, 0.0, costmap, 1.05);
  EXPECT_EQ(output.status, ControllerStatus::blocked) << output.message;

  // An update toward another goal is a new path: a new timer.
  controller.value()->updatePath(straightPath(20.0, 80.0, -1.75));
  EXPECT_NE(controller.value()->computeCommand(pose, 0.0, costmap, 1.1).status,
            ControllerStatus::blocked);
  EXPECT_EQ(controller.value()->computeCommand(pose, 0.0, costmap, 2.15).status,
            ControllerStatus::blocked);
}

}  // namespace
}  // namespace p2p::control
