#pragma once

// Sim + costmap + planner + MPPI in one loop, without ROS: the car senses with the
// simulated LiDAR, replans every second and is driven by the controller at 20 Hz.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "prompts_to_pavement/control/controller.hpp"
#include "prompts_to_pavement/planning/planner.hpp"
#include "prompts_to_pavement/planning/road_costmap.hpp"
#include "prompts_to_pavement/sim/simulation.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::control::test {

inline world::Scenario loadScenarioOrDie(const std::string& name) {
  world::Result<world::Scenario> scenario =
      world::loadScenario(std::string(P2P_SOURCE_DIR) + "/config/scenarios/" + name);
  EXPECT_TRUE(scenario.ok()) << (scenario.ok() ? "" : scenario.error());
  return std::move(scenario).value();
}

inline MppiSettings loadSettingsOrDie() {
  world::Result<MppiSettings> settings =
      loadMppiSettings(std::string(P2P_SOURCE_DIR) + "/config/mppi.yaml");
  EXPECT_TRUE(settings.ok()) << (settings.ok() ? "" : settings.error());
  world::Result<world::VehicleParams> vehicle =
      world::loadVehicleParams(std::string(P2P_SOURCE_DIR) + "/config/vehicle.yaml");
  EXPECT_TRUE(vehicle.ok()) << (vehicle.ok() ? "" : vehicle.error());
  settings->vehicle = vehicle.value();
  return std::move(settings).value();
}

class ClosedLoop {
 public:
  static constexpr double kControlPeriod_s = 0.05;
  static constexpr double kReplanPeriod_s = 1.0;

  ClosedLoop(world::Scenario scenario, const MppiSettings& settings)
      : sim_(std::move(scenario), settings.vehicle, simulationConfig()),
        costmap_(planning::makeRoadCostmap(sim_.scenario().road, sim_.scenario().grid_resolution_m,
                                           planning::footprintOf(settings.vehicle),
                                           costmapSettings())),
        planner_(planning::PlannerSettings{}, &sim_.scenario().road) {
    auto controller = Controller::create(settings);
    EXPECT_TRUE(controller.ok()) << (controller.ok() ? "" : controller.error());
    controller_ = std::move(controller).value();
  }

  sim::Simulation& sim() { return sim_; }
  planning::Costmap& costmap() { return costmap_; }
  Controller& controller() { return *controller_; }

  /// Plans from the car to the scenario goal; on success the controller follows the path.
  planning::PlanResult replan() {
    last_plan_time_s_ = sim_.time();
    planning::PlanResult result =
        planner_.plan(sim_.vehicle().pose, sim_.scenario().goal, costmap_);
    if (result.ok()) controller_->setPath(result.path());
    return result;
  }

  /// Feeds a new LiDAR scan into the costmap: returns mark, beams clear what they cross.
  void senseIfScanned() {
    if (sim_.scanCount() == sensed_scans_ || !sim_.latestScan()) return;
    sensed_scans_ = sim_.scanCount();
    const sim::LidarScan& scan = *sim_.latestScan();
    std::vector<Eigen::Vector2d> beam_ends;
    for (size_t i = 0; i < scan.ranges.size(); ++i) {
      const double angle = scan.sensor_pose.yaw + scan.angle_min_rad + i * scan.angle_increment_rad;
      const double range = std::isfinite(scan.ranges[i]) ? scan.ranges[i] : scan.range_max_m;
      beam_ends.push_back(geometry::position(scan.sensor_pose) +
                          range * geometry::headingVector(angle));
    }
    costmap_.updateObstacles(geometry::position(scan.sensor_pose), beam_ends, scan.range_max_m,
                             scan.stamp_s);
  }

  /// One control period: sense, replan when due (a failed replan keeps the current path),
  /// compute and apply the command, advance the simulation.
  ControllerOutput step(bool replan_periodically = true) {
    senseIfScanned();
    if (replan_periodically && sim_.time() - last_plan_time_s_ >= kReplanPeriod_s) replan();
    const sim::VehicleState& state = sim_.vehicle();
    const ControllerOutput output =
        controller_->computeCommand(state.pose, state.speed_m_s, costmap_, sim_.time());
    sim_.setCommand({output.command.v_m_s, output.command.omega_rad_s});
    sim_.advance(kControlPeriod_s);
    return output;
  }

  double distanceToGoal() const {
    const geometry::Pose2D& pose = sim_.vehicle().pose;
    return std::hypot(pose.x - sim_.scenario().goal.x, pose.y - sim_.scenario().goal.y);
  }

 private:
  // Marks in the truck's shadow (the oncoming car that drove through it) are forgotten.
  static planning::CostmapSettings costmapSettings() {
    planning::CostmapSettings settings;
    settings.obstacle_decay_s = 3.0;
    return settings;
  }

  static sim::SimulationConfig simulationConfig() {
    sim::SimulationConfig config;
    config.dt_s = 0.025;
    return config;
  }

  sim::Simulation sim_;
  planning::Costmap costmap_;
  planning::Planner planner_;
  std::unique_ptr<Controller> controller_;
  std::uint64_t sensed_scans_ = 0;
  double last_plan_time_s_ = -1e9;
};

}  // namespace p2p::control::test
