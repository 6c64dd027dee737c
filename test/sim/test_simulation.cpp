#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/sim/simulation.hpp"

namespace p2p::sim {
namespace {

world::Scenario fireTruck() {
  auto result = world::loadScenario(std::string(P2P_SOURCE_DIR) +
                                    "/config/scenarios/fire_truck_blockage.yaml");
  if (!result.ok()) throw std::runtime_error(result.error());
  return std::move(result).value();
}

TEST(Simulation, StartsAtTheScenarioEgoWithAScanAtTimeZero) {
  const Simulation sim(fireTruck(), world::VehicleParams{});
  EXPECT_DOUBLE_EQ(sim.vehicle().pose.x, 10.0);
  EXPECT_DOUBLE_EQ(sim.vehicle().pose.y, -1.75);
  EXPECT_EQ(sim.scanCount(), 1u);
  ASSERT_TRUE(sim.latestScan().has_value());
  EXPECT_DOUBLE_EQ(sim.latestScan()->stamp_s, 0.0);
  EXPECT_FALSE(sim.isColliding());
}

TEST(Simulation, TakesLidarScansAtItsRate) {
  Simulation sim(fireTruck(), world::VehicleParams{});
  sim.advance(1.0);
  EXPECT_NEAR(sim.time(), 1.0, 1e-9);
  EXPECT_EQ(sim.scanCount(), 11u);  // t = 0, 0.1, ..., 1.0
  EXPECT_NEAR(sim.latestScan()->stamp_s, 1.0, 1e-9);
}

TEST(Simulation, ObstaclesMoveWithSimTime) {
  Simulation sim(fireTruck(), world::VehicleParams{});
  sim.advance(2.5);
  const auto footprints = sim.obstacleFootprints();
  ASSERT_EQ(footprints.size(), 2u);
  EXPECT_NEAR(footprints[0].center.x(), 60.0, 1e-9);
  EXPECT_NEAR(footprints[1].center.x(), 130.0, 1e-3);
}

TEST(Simulation, CountsACollisionOnceWhileTheContactLasts) {
  Simulation sim(fireTruck(), world::VehicleParams{});
  sim.setVehicleState({{45.0, -1.75, 0.0}, 3.0, 0.0});
  sim.setCommand({3.0, 0.0});
  sim.advance(1.5);  // front from 48.8 m to 53.3 m: still clear of the truck at 55 m
  EXPECT_EQ(sim.collisionCount(), 0);
  sim.advance(2.0);  // into the truck and on through it
  EXPECT_TRUE(sim.isColliding());
  EXPECT_EQ(sim.collisionCount(), 1);
  ASSERT_EQ(sim.contacts().size(), 1u);
  EXPECT_EQ(sim.contacts()[0].kind, world::Collision::Kind::obstacle);
  EXPECT_EQ(sim.contacts()[0].obstacle_index, 0u);
}

TEST(Simulation, DrivesOffTheRoadEdgeAsACollision) {
  Simulation sim(fireTruck(), world::VehicleParams{});
  sim.setVehicleState({{20.0, -1.75, -0.5}, 5.0, 0.0});
  sim.setCommand({5.0, 0.0});
  sim.advance(2.0);
  EXPECT_EQ(sim.collisionCount(), 1);
  EXPECT_EQ(sim.contacts().back().kind, world::Collision::Kind::road_edge);
}

TEST(Simulation, SpawnedObstacleStartsWhereItIsPutNow) {
  Simulation sim(fireTruck(), world::VehicleParams{});
  sim.advance(5.0);
  const world::Obstacle cyclist{
      world::ObstacleType::cyclist, {30.0, -3.0, 0.0}, 1.8, 0.6, 1.7, 4.0, {}};
  const std::size_t index = sim.spawnObstacle(cyclist);
  EXPECT_EQ(index, 2u);
  EXPECT_NEAR(sim.obstacleFootprints()[index].center.x(), 30.0, 1e-9);
  sim.advance(1.0);
  EXPECT_NEAR(sim.obstacleFootprints()[index].center.x(), 34.0, 1e-9);
  sim.reset();
  EXPECT_EQ(sim.obstacles().size(), 2u);
  EXPECT_DOUBLE_EQ(sim.time(), 0.0);
}

TEST(Simulation, AnObstacleGivenANewPathFollowsItFromNow) {
  Simulation sim(fireTruck(), world::VehicleParams{});
  sim.advance(2.5);  // the oncoming car is at x = 130 m, driving at 8 m/s
  sim.setObstaclePath(1, {{130.0, 1.75, 2.5}, {126.0, 1.75, 4.5}});
  sim.advance(1.0);
  EXPECT_NEAR(sim.obstacleFootprints()[1].center.x(), 128.0, 1e-3);
  sim.advance(2.0);
  EXPECT_NEAR(sim.obstacleFootprints()[1].center.x(), 126.0, 1e-9) << "it holds its last waypoint";
  sim.reset();
  EXPECT_NEAR(sim.obstacleFootprints()[1].center.x(), 150.0, 1e-9) << "reset restores the scenario";
}

TEST(Simulation, IsDeterministicForASeed) {
  SimulationConfig config;
  config.lidar.noise_std_m = 0.05;
  config.seed = 42;
  Simulation first(fireTruck(), world::VehicleParams{}, config);
  Simulation second(fireTruck(), world::VehicleParams{}, config);
  for (Simulation* sim : {&first, &second}) {
    sim->setCommand({6.0, 0.1});
    sim->advance(3.0);
  }
  EXPECT_EQ(first.vehicle().pose.x, second.vehicle().pose.x);
  EXPECT_EQ(first.vehicle().pose.yaw, second.vehicle().pose.yaw);
  EXPECT_EQ(first.latestScan()->ranges, second.latestScan()->ranges);
  first.reset();
  second.reset();
  EXPECT_EQ(first.latestScan()->ranges, second.latestScan()->ranges);
}

TEST(Simulation, CameraFrameHasTheConfiguredSize) {
  SimulationConfig config;
  config.camera = CameraModel::withResolution(1280, 720);
  const Simulation sim(fireTruck(), world::VehicleParams{}, config);
  const cv::Mat frame = sim.renderCamera();
  EXPECT_EQ(frame.cols, 1280);
  EXPECT_EQ(frame.rows, 720);
}

TEST(Simulation, TheStackIsGivenThePoseWithTheLocalisationErrorAndTheScanPlacedByIt) {
  SimulationConfig config;
  config.localisation = {0.05, 0.5 * geometry::kPi / 180.0, 2.0};
  config.seed = 7;
  Simulation noisy(fireTruck(), world::VehicleParams{}, config);
  Simulation exact(fireTruck(), world::VehicleParams{});
  double largest_m = 0.0, smallest_m = 1.0;
  for (int second = 0; second < 30; ++second) {
    for (Simulation* sim : {&noisy, &exact}) {
      sim->setCommand({5.0, 0.0});
      sim->advance(1.0);
    }
    EXPECT_EQ(noisy.vehicle().pose.x, exact.vehicle().pose.x) << "the truth has no error";
    const geometry::Pose2D estimate = noisy.estimatedVehicle().pose;
    const double error_m =
        std::hypot(estimate.x - exact.vehicle().pose.x, estimate.y - exact.vehicle().pose.y);
    largest_m = std::max(largest_m, error_m);
    smallest_m = std::min(smallest_m, error_m);
    EXPECT_LT(std::abs(estimate.yaw - exact.vehicle().pose.yaw), 4 * 0.5 * geometry::kPi / 180.0);
    const geometry::Pose2D sensor = noisy.latestScan()->sensor_pose;
    EXPECT_NEAR(sensor.yaw, estimate.yaw, 0.02) << "the scan is placed where the stack thinks";
  }
  EXPECT_GT(largest_m, 0.02) << "the estimate is off by a localiser's few centimetres";
  EXPECT_LT(largest_m, 0.25) << "and never by a lane's width";
  EXPECT_GT(largest_m - smallest_m, 0.01) << "the error drifts";
  EXPECT_EQ(exact.estimatedVehicle().pose.x, exact.vehicle().pose.x) << "no noise, no error";
}

TEST(Simulation, DroppedReturnsAreLostBeamsOfAnOtherwiseEqualScan) {
  SimulationConfig config;
  config.lidar.dropout_probability = 0.25;
  Simulation dropping(fireTruck(), world::VehicleParams{}, config);
  const Simulation exact(fireTruck(), world::VehicleParams{});
  const auto& lossy = dropping.latestScan()->ranges;
  const auto& full = exact.latestScan()->ranges;
  ASSERT_EQ(lossy.size(), full.size());
  int returned = 0, lost = 0;
  for (std::size_t i = 0; i < full.size(); ++i) {
    if (!std::isfinite(full[i])) {
      EXPECT_FALSE(std::isfinite(lossy[i])) << "a beam that met nothing stays empty";
      continue;
    }
    ++returned;
    if (std::isfinite(lossy[i])) {
      EXPECT_EQ(lossy[i], full[i]) << "a kept return is unchanged without range noise";
    } else {
      ++lost;
    }
  }
  ASSERT_GT(returned, 100);
  EXPECT_NEAR(static_cast<double>(lost) / returned, 0.25, 0.08);
}

}  // namespace
}  // namespace p2p::sim
