#include "prompts_to_pavement/sim/simulation.hpp"

#include <algorithm>
#include <cmath>

namespace p2p::sim {
namespace {

/// The localisation error's own stream: it must not shift the LiDAR's noise.
std::uint64_t localisationSeed(std::uint64_t seed) {
  return seed ^ 0x9e3779b97f4a7c15ull;
}

}  // namespace

Simulation::Simulation(world::Scenario scenario, const world::VehicleParams& vehicle,
                       const SimulationConfig& config)
    : scenario_(std::move(scenario)),
      config_(config),
      model_(vehicle),
      lidar_(config.lidar, config.seed),
      localisation_(config.localisation, localisationSeed(config.seed)),
      renderer_(config.camera) {
  reset();
}

void Simulation::reset() {
  obstacles_ = scenario_.obstacles;
  lidar_ = Lidar(config_.lidar, config_.seed);
  localisation_ = LocalisationError(config_.localisation, localisationSeed(config_.seed));
  state_ = VehicleState{scenario_.ego, scenario_.ego_speed_m_s, 0.0};
  command_ = VelocityCommand{};
  time_s_ = 0.0;
  step_count_ = 0;
  next_scan_index_ = 0;
  latest_scan_.reset();
  scan_count_ = 0;
  contacts_.clear();
  collision_events_.clear();
  updateContacts();
  takeScheduledScans();
}

void Simulation::step() {
  state_ = model_.step(state_, command_, config_.dt_s);
  localisation_.advance(config_.dt_s);
  ++step_count_;
  // Time from the step count so long runs do not accumulate rounding.
  time_s_ = static_cast<double>(step_count_) * config_.dt_s;
  updateContacts();
  takeScheduledScans();
}

void Simulation::advance(double duration_s) {
  const double end = time_s_ + duration_s - 1e-9;
  while (time_s_ < end) step();
}

void Simulation::setVehicleState(const VehicleState& state) {
  state_ = state;
  updateContacts();
}

geometry::OrientedBox Simulation::vehicleFootprint() const {
  return model_.params().footprint().at(state_.pose);
}

std::size_t Simulation::spawnObstacle(world::Obstacle obstacle) {
  // Re-express the motion so that poseAt(now) is the given pose and path times count from now.
  obstacle.pose = geometry::offsetPose(obstacle.pose, -obstacle.speed * time_s_);
  for (world::TimedWaypoint& waypoint : obstacle.path) waypoint.t += time_s_;
  obstacles_.push_back(std::move(obstacle));
  updateContacts();
  return obstacles_.size() - 1;
}

void Simulation::setObstaclePath(std::size_t index, std::vector<world::TimedWaypoint> path) {
  world::Obstacle& obstacle = obstacles_.at(index);
  obstacle.speed = 0.0;
  obstacle.path = std::move(path);
  updateContacts();
}

std::vector<geometry::OrientedBox> Simulation::obstacleFootprints() const {
  std::vector<geometry::OrientedBox> footprints;
  footprints.reserve(obstacles_.size());
  for (const world::Obstacle& obstacle : obstacles_)
    footprints.push_back(obstacle.footprintAt(time_s_));
  return footprints;
}

VehicleState Simulation::estimatedVehicle() const {
  VehicleState estimated = state_;
  estimated.pose = localisation_.estimate(state_.pose);
  return estimated;
}

LidarScan Simulation::scanNow() {
  const double mount = config_.lidar.mount_forward_m;
  LidarScan scan = lidar_.scan(geometry::offsetPose(state_.pose, mount), scenario_.road,
                               obstacleFootprints(), time_s_);
  scan.sensor_pose = geometry::offsetPose(localisation_.estimate(state_.pose), mount);
  return scan;
}

cv::Mat Simulation::renderCamera() const {
  return renderer_.render(scenario_.road, obstacles_, time_s_, state_.pose);
}

void Simulation::updateContacts() {
  std::vector<world::Collision> now =
      world::findCollisions(vehicleFootprint(), obstacles_, scenario_.road, time_s_);
  for (const world::Collision& contact : now) {
    const bool is_new = std::none_of(contacts_.begin(), contacts_.end(), [&](const auto& old) {
      return old.kind == contact.kind && old.obstacle_index == contact.obstacle_index;
    });
    if (is_new) collision_events_.push_back({time_s_, contact});
  }
  contacts_ = std::move(now);
}

void Simulation::takeScheduledScans() {
  if (config_.lidar.rate_hz <= 0.0) return;
  const double period = 1.0 / config_.lidar.rate_hz;
  if (time_s_ + 1e-9 < static_cast<double>(next_scan_index_) * period) return;
  latest_scan_ = scanNow();
  ++scan_count_;
  // A step longer than the scan period takes one scan, not a burst.
  next_scan_index_ = static_cast<std::int64_t>(std::floor((time_s_ + 1e-9) / period)) + 1;
}

}  // namespace p2p::sim
