#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../planning/two_lane_road.hpp"
#include "prompts_to_pavement/control/controller.hpp"
#include "prompts_to_pavement/control/critic_registry.hpp"
#include "prompts_to_pavement/control/critics/dynamic_obstacle_critic.hpp"
#include "prompts_to_pavement/control/motion_model.hpp"

namespace p2p::control {
namespace {

using geometry::Pose2D;

constexpr double kPi = 3.14159265358979323846;
constexpr int kSteps = 56;
constexpr double kDt_s = 0.05;

/// A car of the default size at `position`, heading `yaw_rad`, moving at `velocity`.
MovingObstacle car(geometry::Vec2 position, geometry::Vec2 velocity, double yaw_rad) {
  return MovingObstacle{position, velocity, 4.7, 1.9, yaw_rad};
}

planning::Path straightPath(double from_x, double to_x, double y) {
  planning::Path path;
  for (double x = from_x; x <= to_x + 1e-9; x += 0.25) path.poses.push_back({x, y, 0.0});
  return path;
}

/// Samples at constant (speed, yaw rate), one per entry, rolled out from `start`.
struct Samples {
  ControlSamples controls;
  Trajectories trajectories;

  Samples(const Pose2D& start, const std::vector<std::pair<float, float>>& commands) {
    const int batch = static_cast<int>(commands.size());
    controls.resize(batch, kSteps);
    trajectories.resize(batch, kSteps);
    for (int i = 0; i < batch; ++i) {
      controls.v.row(i).setConstant(commands[i].first);
      controls.w.row(i).setConstant(commands[i].second);
    }
    BicycleMotionModel(world::VehicleParams{}).rollout(controls, start, kDt_s, trajectories);
  }
};

/// The dynamic_obstacle critic's cost of each sample, with the shipped defaults.
Eigen::ArrayXf dynamicObstacleCosts(const Samples& samples, const Pose2D& pose,
                                    const std::vector<MovingObstacle>& obstacles) {
  const world::Road road = planning::test::makeTwoLaneRoad(150.0);
  const planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  const PathTracker tracker(straightPath(0.0, 140.0, -1.75));
  Eigen::ArrayXf costs = Eigen::ArrayXf::Constant(samples.controls.v.rows(), 3.25f);
  CriticData data{samples.controls,
                  samples.trajectories,
                  pose,
                  8.0,
                  costmap,
                  tracker,
                  tracker.length(),
                  8.0,
                  kDt_s,
                  obstacles,
                  costs};
  createCritic("dynamic_obstacle", MppiSettings{})->score(data);
  return costs - 3.25f;
}

TEST(DynamicObstacleCritic, SteeringIntoAnOncomingCarsPathCostsMoreThanWaitingInLane) {
  const Pose2D start{20.0, -1.75, 0.0};
  // 0: full speed into the oncoming lane; 1: standing in the own lane.
  const Samples samples(start, {{8.0f, 0.35f}, {0.0f, 0.0f}});
  const std::vector<MovingObstacle> oncoming = {car({50.0, 1.75}, {-8.0, 0.0}, kPi)};
  const Eigen::ArrayXf costs = dynamicObstacleCosts(samples, start, oncoming);
  // They meet about 1.4 s into the 2.8 s horizon: half the collision cost.
  EXPECT_GT(costs[0], 0.4 * DynamicObstacleSettings{}.collision_cost);
  EXPECT_EQ(costs[1], 0.0f) << "oncoming traffic in its own lane does not come alongside "
                               "within the horizon";
}

TEST(DynamicObstacleCritic, ScoresWhereTheObstacleWillBeNotWhereItIs) {
  const Pose2D start{20.0, -1.75, 0.0};
  // 0: on at 8 m/s, at x = 36..42 after about 2 s; 1: standing.
  const Samples samples(start, {{8.0f, 0.0f}, {0.0f, 0.0f}});
  // A car crossing the road at x = 40, 6 m to the right of the lane now, there in 2 s.
  const std::vector<MovingObstacle> crossing = {car({40.0, -7.75}, {0.0, 3.0}, kPi / 2.0)};
  const Eigen::ArrayXf costs = dynamicObstacleCosts(samples, start, crossing);
  EXPECT_GT(costs[0], 0.3 * DynamicObstacleSettings{}.collision_cost) << "contact after 1.8 s";
  EXPECT_EQ(costs[1], 0.0f);

  const std::vector<MovingObstacle> standing = {car({40.0, -7.75}, {0.0, 0.0}, kPi / 2.0)};
  EXPECT_EQ(dynamicObstacleCosts(samples, start, standing)[0], 0.0f)
      << "the same car standing where it is now is never reached";
}

TEST(DynamicObstacleCritic, MeetingTheObstacleLaterCostsLess) {
  const Pose2D start{20.0, -1.75, 0.0};
  // Both meet the crossing car; the slower one a few tenths of a second later.
  const Samples samples(start, {{8.0f, 0.0f}, {7.0f, 0.0f}});
  const std::vector<MovingObstacle> crossing = {car({40.0, -7.75}, {0.0, 3.0}, kPi / 2.0)};
  const Eigen::ArrayXf costs = dynamicObstacleCosts(samples, start, crossing);
  EXPECT_GT(costs[1], 0.1 * DynamicObstacleSettings{}.collision_cost);
  EXPECT_LT(costs[1], costs[0] - 100.0f);
}

TEST(DynamicObstacleCritic, RepelsWithinTheBandWithoutTheCollisionCost) {
  const Pose2D start{20.0, -1.75, 0.0};
  const Samples samples(start, {{0.0f, 0.0f}});
  // Passing 0.4 m closer than a car centred in the oncoming lane: a margin of about 1 m.
  const std::vector<MovingObstacle> close = {car({40.0, 0.9}, {-8.0, 0.0}, kPi)};
  const float cost = dynamicObstacleCosts(samples, start, close)[0];
  EXPECT_GT(cost, 0.0f);
  EXPECT_LT(cost, DynamicObstacleSettings{}.collision_cost);
  const std::vector<MovingObstacle> closer = {car({40.0, 0.5}, {-8.0, 0.0}, kPi)};
  EXPECT_GT(dynamicObstacleCosts(samples, start, closer)[0], cost);
}

TEST(DynamicObstacleCritic, WithoutMovingObstaclesTheOptimizerIsUnchanged) {
  MppiSettings with_critic;
  with_critic.batch_size = 400;
  MppiSettings without_critic = with_critic;
  without_critic.critics.erase(
      std::find(without_critic.critics.begin(), without_critic.critics.end(), "dynamic_obstacle"));
  ASSERT_EQ(without_critic.critics.size() + 1, with_critic.critics.size());
  auto first = Optimizer::create(with_critic);
  auto second = Optimizer::create(without_critic);
  ASSERT_TRUE(first.ok() && second.ok());
  const world::Road road = planning::test::makeTwoLaneRoad(150.0);
  planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  costmap.markBoxes({{{60.0, -1.75}, 0.0, 10.0, 2.5}});
  PathTracker tracker(straightPath(20.0, 120.0, -1.75));
  const std::vector<MovingObstacle> none;
  const OptimizerInput input{{30.0, -1.6, 0.02}, 8.0, &costmap, &tracker,
                             tracker.length(),   8.0, &none};
  for (int cycle = 0; cycle < 3; ++cycle) {
    first.value()->optimize(input);
    second.value()->optimize(input);
  }
  EXPECT_TRUE((first.value()->sampleCosts() == second.value()->sampleCosts()).all());
  EXPECT_TRUE((first.value()->controlSequence().v == second.value()->controlSequence().v).all());
  EXPECT_TRUE((first.value()->controlSequence().w == second.value()->controlSequence().w).all());
}

/// Whether the car's footprint at `pose` (heading about +x) overlaps the box of `crossing`
/// (heading +y) `time_s` from now.
bool overlaps(const Pose2D& pose, const MovingObstacle& crossing, double time_s) {
  const world::VehicleParams vehicle;
  const geometry::Vec2 centre = crossing.predictedPosition(time_s);
  const double rear = pose.x - vehicle.rear_overhang_m;
  const double front = rear + vehicle.length_m;
  return front > centre.x() - 0.5 * crossing.width_m &&
         rear < centre.x() + 0.5 * crossing.width_m &&
         pose.y + 0.5 * vehicle.width_m > centre.y() - 0.5 * crossing.length_m &&
         pose.y - 0.5 * vehicle.width_m < centre.y() + 0.5 * crossing.length_m;
}

struct CrossingRun {
  bool collided = false;
  double min_speed_m_s = 1e9;
  double final_x = 0.0;
};

/// 8 s of following the ego lane at 8 m/s toward a car that crosses the road about 17 m ahead
/// of the bumper, through the ego lane between 1.3 s and 3.5 s; the car does what the
/// controller commands, within its braking limit.
CrossingRun driveTowardACrossingCar(const MppiSettings& settings) {
  auto controller = Controller::create(settings);
  EXPECT_TRUE(controller.ok());
  const world::Road road = planning::test::makeTwoLaneRoad(150.0);
  const planning::Costmap costmap = planning::test::makeTwoLaneCostmap(road);
  controller.value()->setPath(straightPath(10.0, 140.0, -1.75));
  Pose2D pose{20.0, -1.75, 0.0};
  double speed = 8.0;
  CrossingRun run;
  for (double t = 0.0; t < 8.0; t += kDt_s) {
    const MovingObstacle crossing = car({42.0, -9.0 + 3.0 * t}, {0.0, 3.0}, kPi / 2.0);
    controller.value()->setMovingObstacles({crossing});
    const ControllerOutput output = controller.value()->computeCommand(pose, speed, costmap, t);
    // A safety stop commands 0 at once; the car brakes at its limit.
    const double speed_step = settings.vehicle.max_decel_m_s2 * kDt_s;
    speed = std::clamp(output.command.v_m_s, speed - speed_step, speed + speed_step);
    pose.yaw += output.command.omega_rad_s * kDt_s;
    pose.x += speed * kDt_s * std::cos(pose.yaw);
    pose.y += speed * kDt_s * std::sin(pose.yaw);
    run.collided = run.collided || overlaps(pose, crossing, kDt_s);
    run.min_speed_m_s = std::min(run.min_speed_m_s, speed);
  }
  run.final_x = pose.x;
  return run;
}

TEST(Controller, YieldsToACarCrossingAheadAndDrivesOnAfterIt) {
  world::Result<MppiSettings> shipped =
      loadMppiSettings(std::string(P2P_SOURCE_DIR) + "/config/mppi.yaml");
  ASSERT_TRUE(shipped.ok()) << shipped.error();
  MppiSettings settings = shipped.value();
  const CrossingRun run = driveTowardACrossingCar(settings);
  EXPECT_FALSE(run.collided);
  EXPECT_LT(run.min_speed_m_s, 5.0) << "slowed down for the crossing car";
  EXPECT_GT(run.final_x, 48.0) << "and drove on once it had passed";

  settings.critics.erase(
      std::find(settings.critics.begin(), settings.critics.end(), "dynamic_obstacle"));
  EXPECT_TRUE(driveTowardACrossingCar(settings).collided)
      << "without the critic the car drives into the crossing car: the scene tests something";
}

}  // namespace
}  // namespace p2p::control
