#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "prompts_to_pavement/control/collision_monitor.hpp"
#include "prompts_to_pavement/control/mppi_settings.hpp"
#include "prompts_to_pavement/nav/navigation_settings.hpp"
#include "prompts_to_pavement/nav/road_perception.hpp"
#include "prompts_to_pavement/nav/services.hpp"
#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/planning/planner.hpp"
#include "prompts_to_pavement/sim/simulation.hpp"
#include "prompts_to_pavement/world/scenario.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::nav {

/// The simulation at 40 Hz: whole steps per control period (20 Hz) and per tick (10 Hz).
inline sim::SimulationConfig inProcessSimulationConfig() {
  sim::SimulationConfig config;
  config.dt_s = 0.025;
  return config;
}

/// `simulation` with the LiDAR and localisation noise of `noise` (none when it is disabled).
sim::SimulationConfig withSensingNoise(sim::SimulationConfig simulation, const SensingNoise& noise);

struct InProcessSettings {
  world::VehicleParams vehicle;
  sim::SimulationConfig simulation = inProcessSimulationConfig();
  planning::PlannerSettings planner;
  /// The FollowPath controller; its `vehicle` is replaced by `vehicle` above.
  control::MppiSettings mppi;
  /// How often the controller (MPPI, drive primitives) computes a command, sim time.
  double control_rate_hz = 20.0;
  PerceptionSettings perception;
  /// Between every command (controller, drive primitives) and the car.
  control::CollisionMonitorSettings collision_monitor;
  /// The direction of the car's own lanes; unset: the lane it starts in
  /// (world::egoLaneDirection). A world that starts with the car mid-pass, in the other
  /// direction's lane, sets it.
  std::optional<world::LaneDirection> own_direction;
  /// The costmap of the road before any scan, as roadCostmap() makes it for the same road,
  /// cell size and settings: many runs on one road (the verifier's copies) make it once.
  /// Unset: made from the scenario.
  std::shared_ptr<const planning::Costmap> road_costmap;
};

/// The costmap of `scenario`'s road that InProcessServices starts from: its surfaces, for the
/// car's footprint and perception's costmap settings, before any scan.
planning::Costmap roadCostmap(const world::Scenario& scenario, const InProcessSettings& settings);

/// Settings with the car of `<config_dir>/vehicle.yaml`, the controller of
/// `<config_dir>/mppi.yaml`, the collision monitor of `<config_dir>/collision_monitor.yaml`,
/// the perception of `<config_dir>/perception.yaml`, and the planner and control rate of
/// `<config_dir>/navigation.yaml`; errors name the file, line and field.
world::Result<InProcessSettings> loadInProcessSettings(const std::string& config_dir);

/// Services over the simulator, the planner and the controller in one process. Nothing runs
/// on its own: `step()` advances the simulation and runs the controller at its rate, so a
/// caller interleaves ticks of the tree with steps of sim time; runs are deterministic and
/// faster than real time. Perception queries use the LiDAR scans and the costmap marked
/// from them, plus the road map (which a car has as its HD map); never the obstacle list.
/// Every command reaches the car through the collision monitor, which no tree can switch off.
class InProcessServices : public Services {
 public:
  /// Throws std::invalid_argument when `settings.mppi` or `settings.collision_monitor` is
  /// invalid (load them with loadInProcessSettings, which reports file and line).
  explicit InProcessServices(world::Scenario scenario, const InProcessSettings& settings = {});
  ~InProcessServices() override;

  /// Sets the goal that goal() reports.
  void setGoal(const Pose2D& goal);
  /// Advances sim time by `duration_s` (whole simulation steps).
  void step(double duration_s);

  const sim::Simulation& simulation() const;
  sim::Simulation& simulation();
  /// The planner's costmap (plan, isPathValid) and the controller's (FollowPath).
  const planning::Costmap& globalCostmap() const;
  const planning::Costmap& localCostmap() const;
  const InProcessSettings& settings() const;
  /// Each time the collision monitor changed the commands, in order.
  const std::vector<control::Intervention>& interventions() const;
  /// The road, scan returns and tracks the perception queries answer from.
  const RoadPerception& perception() const;
  /// The path the controller follows, when a FollowPath motion is running.
  std::optional<Path> activePath() const;

  PlanResult plan(const Pose2D& goal, const std::string& planner_id) override;
  bool isPathValid(const Path& path) override;
  MotionId follow(const Path& path, const std::string& controller_id) override;
  MotionId drive(const DriveRequest& request) override;
  MotionId wait(double duration_s) override;
  MotionState motionState(MotionId id) const override;
  void cancelMotion(MotionId id) override;
  void stop() override;
  void clearCostmap() override;
  void clearGlobalCostmap() override;
  void clearLocalCostmap() override;
  void setLanePolicy(LanePolicy policy) override;
  LanePolicy lanePolicy() const override;
  void setSpeedLimit(double speed_m_s) override;
  std::optional<double> speedLimit() const override;
  std::optional<LaneInfo> currentLane() const override;
  std::optional<std::string> resolveLane(const std::string& lane) const override;
  std::optional<LaneClearance> isLaneClear(const std::string& lane, double ahead_m, double behind_m,
                                           double time_needed_s) const override;
  std::vector<perception::Track> tracks() const override;
  bool isObstacleAhead(double distance_m) const override;
  std::optional<Pose2D> lanePoseAhead(const std::string& lane, double ahead_m) const override;
  std::optional<LaneBlockage> laneBlockage(const std::string& lane, double from_m,
                                           double to_m) const override;
  std::optional<double> laneSeenFree(const std::string& lane, double from_m,
                                     double to_m) const override;
  Pose2D pose() const override;
  Velocity velocity() const override;
  std::optional<Pose2D> goal() const override;
  void requestOperator(const std::string& message) override;
  std::optional<OperatorRequest> operatorRequest() const override;
  double now() const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace p2p::nav
