#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "prompts_to_pavement/sim/bicycle_model.hpp"
#include "prompts_to_pavement/sim/camera.hpp"
#include "prompts_to_pavement/sim/lidar.hpp"
#include "prompts_to_pavement/sim/localisation_error.hpp"
#include "prompts_to_pavement/sim/renderer.hpp"
#include "prompts_to_pavement/world/collision.hpp"
#include "prompts_to_pavement/world/scenario.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::sim {

struct SimulationConfig {
  double dt_s = 0.02;  ///< fixed integration step
  LidarConfig lidar;
  CameraModel camera;
  /// The error of the pose the stack is given (estimatedVehicle(), the scans' sensor pose);
  /// contacts and the run's record use the true pose.
  LocalisationNoise localisation;
  std::uint64_t seed = 0;  ///< LiDAR and localisation noise; equal seeds give equal runs
};

/// The simulated world: a scenario, the car in it and its sensors. Time advances in fixed
/// steps; obstacles move with time; a LiDAR scan is taken whenever a step crosses the next
/// scan time (LidarConfig::rate_hz); the camera renders on demand. Contacts are checked
/// after every step; collisionCount() counts contact onsets (a contact that persists over
/// many steps counts once) and collisionEvents() says when each began and with what.
class Simulation {
 public:
  Simulation(world::Scenario scenario, const world::VehicleParams& vehicle,
             const SimulationConfig& config = {});

  const world::Scenario& scenario() const { return scenario_; }
  const world::VehicleParams& vehicleParams() const { return model_.params(); }
  const SimulationConfig& config() const { return config_; }

  /// Back to t = 0: ego at the scenario start, spawned obstacles removed, no collisions, the
  /// LiDAR and localisation noise re-seeded; then the t = 0 scan is taken.
  void reset();

  /// Held until the next call; the model applies its limits.
  void setCommand(const VelocityCommand& command) { command_ = command; }
  const VelocityCommand& command() const { return command_; }

  /// Advances by one dt_s.
  void step();
  /// Advances by whole steps until at least `duration_s` has passed.
  void advance(double duration_s);

  double time() const { return time_s_; }
  /// The car's true state.
  const VehicleState& vehicle() const { return state_; }
  /// The car's state as the stack is given it: the true one with the localisation error.
  VehicleState estimatedVehicle() const;
  /// Teleports the car (tests, `~reset`); contacts are re-evaluated.
  void setVehicleState(const VehicleState& state);
  geometry::OrientedBox vehicleFootprint() const;

  /// Adds an obstacle at the current time: its pose is where it is now and its path times
  /// count from now. Returns its index.
  std::size_t spawnObstacle(world::Obstacle obstacle);
  /// Gives obstacle `index` a new timed path, times in sim time: a road user that reacts to
  /// the car from now on (the shadow rollouts' unseen traffic braking). Before its first
  /// waypoint it holds that waypoint, so the path starts at or before now.
  void setObstaclePath(std::size_t index, std::vector<world::TimedWaypoint> path);
  /// The scenario's obstacles followed by the spawned ones.
  const std::vector<world::Obstacle>& obstacles() const { return obstacles_; }
  std::vector<geometry::OrientedBox> obstacleFootprints() const;

  /// The newest LiDAR scan (scans are taken at t = k / rate_hz, the first at t = 0). Its
  /// beams are cast from the true sensor pose; its sensor_pose is the estimated one, so the
  /// stack places the returns as its pose estimate says.
  /// scanCount() tells consumers whether a new one has arrived.
  const std::optional<LidarScan>& latestScan() const { return latest_scan_; }
  std::uint64_t scanCount() const { return scan_count_; }
  /// Takes a scan right now, independent of the rate (does not replace latestScan()).
  LidarScan scanNow();

  /// The front-camera frame now (BGR).
  cv::Mat renderCamera() const;

  const std::vector<world::Collision>& contacts() const { return contacts_; }
  bool isColliding() const { return !contacts_.empty(); }
  int collisionCount() const { return static_cast<int>(collision_events_.size()); }
  /// The onset of each contact, in order.
  struct CollisionEvent {
    double time_s = 0.0;
    world::Collision contact;
  };
  const std::vector<CollisionEvent>& collisionEvents() const { return collision_events_; }

 private:
  void updateContacts();
  void takeScheduledScans();

  world::Scenario scenario_;
  std::vector<world::Obstacle> obstacles_;
  SimulationConfig config_;
  BicycleModel model_;
  Lidar lidar_;
  LocalisationError localisation_;
  CameraRenderer renderer_;
  VehicleState state_;
  VelocityCommand command_;
  double time_s_ = 0.0;
  std::int64_t step_count_ = 0;
  std::int64_t next_scan_index_ = 0;
  std::optional<LidarScan> latest_scan_;
  std::uint64_t scan_count_ = 0;
  std::vector<world::Collision> contacts_;
  std::vector<CollisionEvent> collision_events_;
};

}  // namespace p2p::sim
