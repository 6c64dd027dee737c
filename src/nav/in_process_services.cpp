#include "prompts_to_pavement/nav/in_process_services.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include "prompts_to_pavement/control/controller.hpp"
#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/planning/road_costmap.hpp"

namespace p2p::nav {

using geometry::Vec2;

namespace {

/// Planner and controller names accepted besides "" (Nav2's defaults, so its trees load).
constexpr const char* kPlannerId = "GridBased";
constexpr const char* kControllerId = "FollowPath";
/// A straight drive is complete within this distance of its end.
constexpr double kDriveTolerance_m = 0.02;

PlanError toPlanError(planning::PlanFailureKind kind) {
  switch (kind) {
    case planning::PlanFailureKind::start_in_collision:
      return PlanError::start_in_collision;
    case planning::PlanFailureKind::goal_in_collision:
      return PlanError::goal_in_collision;
    case planning::PlanFailureKind::goal_off_drivable_area:
      return PlanError::goal_off_drivable_area;
    case planning::PlanFailureKind::no_path_within_budget:
      return PlanError::no_path_within_budget;
  }
  return PlanError::no_path_within_budget;
}

world::LaneDirection ownDirection(const world::Scenario& scenario,
                                  const InProcessSettings& settings) {
  return settings.own_direction.value_or(world::egoLaneDirection(scenario));
}

planning::Costmap startingCostmap(const world::Scenario& scenario,
                                  const InProcessSettings& settings) {
  if (!settings.road_costmap) return roadCostmap(scenario, settings);
  if (settings.road_costmap->geometry().resolution != scenario.grid_resolution_m) {
    throw std::invalid_argument("InProcessSettings::road_costmap has cells of " +
                                std::to_string(settings.road_costmap->geometry().resolution) +
                                " m, the scenario " + std::to_string(scenario.grid_resolution_m) +
                                " m: it was made for another scenario");
  }
  return *settings.road_costmap;
}

}  // namespace

planning::Costmap roadCostmap(const world::Scenario& scenario, const InProcessSettings& settings) {
  return planning::makeRoadCostmap(
      scenario.road, scenario.grid_resolution_m, planning::footprintOf(settings.vehicle),
      costmapSettings(settings.perception), ownDirection(scenario, settings));
}

MotionStatus toMotionStatus(control::ControllerStatus status) {
  switch (status) {
    case control::ControllerStatus::following:
      return MotionStatus::running;
    case control::ControllerStatus::goal_reached:
      return MotionStatus::succeeded;
    case control::ControllerStatus::blocked:
      return MotionStatus::blocked;
    case control::ControllerStatus::no_progress:
      return MotionStatus::no_progress;
    case control::ControllerStatus::no_path:
      return MotionStatus::failed;
  }
  return MotionStatus::failed;
}

std::unique_ptr<control::Controller> makeController(const InProcessSettings& settings) {
  control::MppiSettings mppi = settings.mppi;
  mppi.vehicle = settings.vehicle;
  auto controller = control::Controller::create(mppi);
  if (!controller) throw std::invalid_argument("MPPI settings: " + controller.error());
  return std::move(controller).value();
}

struct Motion {
  enum class Kind { follow, drive, wait };

  MotionId id = kNoMotion;
  Kind kind = Kind::wait;
  MotionState state{MotionStatus::running, ""};
  double start_time_s = 0.0;
  Pose2D start_pose;
  Path path;
  std::optional<StraightDrive> drive;
  double wait_s = 0.0;
};

struct InProcessServices::Impl {
  Impl(world::Scenario scenario, const InProcessSettings& s)
      : settings(s),
        sim(std::move(scenario), s.vehicle, s.simulation),
        global_costmap(startingCostmap(sim.scenario(), s)),
        planner(s.planner, &sim.scenario().road),
        controller(makeController(s)),
        monitor(s.collision_monitor, s.vehicle),
        perception(sim.scenario().road, ownDirection(sim.scenario(), s), s.vehicle,
                   shoulderInset(global_costmap), s.perception) {}

  /// What the stack knows of the car: its estimated state, never the simulator's truth.
  sim::VehicleState vehicle() const { return sim.estimatedVehicle(); }
  Pose2D pose() const { return vehicle().pose; }

  MotionId start(Motion motion) {
    if (current && current->state.status == MotionStatus::running) {
      finish(MotionStatus::preempted, "replaced by motion " + std::to_string(next_id));
    }
    motion.id = next_id++;
    motion.start_time_s = sim.time();
    motion.start_pose = pose();
    current = std::move(motion);
    return current->id;
  }

  void finish(MotionStatus status, const std::string& message) {
    current->state = {status, message};
    history[current->id] = current->state;
  }

  /// Marks the costmap with each new scan and gives its obstacle returns to perception.
  void applyNewScan() {
    if (sim.scanCount() == scans_applied || !sim.latestScan()) return;
    scans_applied = sim.scanCount();
    const sim::LidarScan& scan = *sim.latestScan();
    std::vector<Vec2> beam_ends;
    std::vector<Vec2> hits;
    beam_ends.reserve(scan.ranges.size());
    const Vec2 origin = geometry::position(scan.sensor_pose);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double angle = scan.sensor_pose.yaw + scan.angle_min_rad +
                           static_cast<double>(i) * scan.angle_increment_rad;
      const bool hit = std::isfinite(scan.ranges[i]);
      const double range = hit ? static_cast<double>(scan.ranges[i]) : scan.range_max_m;
      const Vec2 end = origin + range * geometry::headingVector(angle);
      beam_ends.push_back(end);
      if (hit) hits.push_back(end);
    }
    perception.setScanHits(origin, hits, scan.stamp_s, scan.range_max_m);
    scan_points = std::move(hits);
    // Both costmaps share the grid (the controller's, once apart, is a copy of the planner's).
    const std::vector<int> traced = global_costmap.traceBeams(origin, beam_ends, scan.range_max_m);
    global_costmap.applyBeams(traced, scan.stamp_s);
    if (local_apart) local_apart->applyBeams(traced, scan.stamp_s);
  }

  double speedCap() const {
    const double vehicle_max = settings.vehicle.max_speed_m_s;
    return speed_limit ? std::min(*speed_limit, vehicle_max) : vehicle_max;
  }

  sim::VelocityCommand controlDrive(Motion& motion) {
    const StraightDrive& drive = *motion.drive;
    const DriveRequest& request = drive.request();
    const double remaining = request.distance_m - drive.travelled(sim.scenario().road, pose());
    if (remaining <= kDriveTolerance_m) {
      finish(MotionStatus::succeeded,
             "drove " + std::to_string(request.distance_m - remaining) + " m");
      return {};
    }
    if (sim.time() - motion.start_time_s > request.time_allowance_s) {
      finish(MotionStatus::failed, "time allowance of " + std::to_string(request.time_allowance_s) +
                                       " s exceeded with " + std::to_string(remaining) +
                                       " m to go");
      return {};
    }
    const double speed_now = sim.vehicle().speed_m_s;
    const double check_m = drive.corridorToCheck(
        speed_now, remaining, settings.vehicle.max_decel_m_s2, 1.0 / settings.control_rate_hz);
    if (perception.isCorridorBlocked(pose(), check_m, drive.backwards())) {
      finish(MotionStatus::blocked, std::string("obstacle ") +
                                        (drive.backwards() ? "behind" : "ahead") + " within " +
                                        std::to_string(check_m) + " m");
      return {};
    }
    controller->setSpeedLimit(std::min(speedCap(), std::abs(request.speed_m_s)));
    const control::ControllerOutput output =
        controller->computeCommand(pose(), speed_now, localCostmap(), sim.time());
    const MotionStatus status = toMotionStatus(output.status);
    if (status != MotionStatus::running) {
      finish(status, output.message);
      return {};
    }
    return {output.command.v_m_s, output.command.omega_rad_s};
  }

  sim::VelocityCommand controlWait(Motion& motion) {
    if (sim.time() - motion.start_time_s >= motion.wait_s) {
      finish(MotionStatus::succeeded, "waited " + std::to_string(motion.wait_s) + " s");
    }
    return {};
  }

  sim::VelocityCommand controlFollow() {
    controller->setSpeedLimit(speedCap());
    const control::ControllerOutput output =
        controller->computeCommand(pose(), sim.vehicle().speed_m_s, localCostmap(), sim.time());
    const MotionStatus status = toMotionStatus(output.status);
    if (status != MotionStatus::running) {
      finish(status, output.message);
      return {};
    }
    return {output.command.v_m_s, output.command.omega_rad_s};
  }

  void control() {
    applyNewScan();
    moving_obstacles = perception.movingObstacles(sim.time());
    controller->setMovingObstacles(moving_obstacles);
    sim::VelocityCommand command;
    if (current && current->state.status == MotionStatus::running) {
      switch (current->kind) {
        case Motion::Kind::follow:
          command = controlFollow();
          break;
        case Motion::Kind::drive:
          command = controlDrive(*current);
          break;
        case Motion::Kind::wait:
          command = controlWait(*current);
          break;
      }
    }
    sim.setCommand(monitored(command));
  }

  /// What the collision monitor lets through of `command`.
  sim::VelocityCommand monitored(const sim::VelocityCommand& command) {
    control::MonitorInput input;
    input.pose = pose();
    input.speed_m_s = sim.vehicle().speed_m_s;
    input.steering_rad = sim.vehicle().steering_rad;
    input.command = {command.v_m_s, command.omega_rad_s};
    input.time_s = sim.time();
    input.scan_points = scan_points;
    input.moving_obstacles = moving_obstacles;
    const control::Command limited = monitor.limit(input);
    return {limited.v_m_s, limited.omega_rad_s};
  }

  InProcessSettings settings;
  sim::Simulation sim;
  /// The controller's costmap.
  const planning::Costmap& localCostmap() const {
    return local_apart ? *local_apart : global_costmap;
  }
  /// The controller's costmap as a costmap of its own, split from the planner's.
  planning::Costmap& splitLocalCostmap() {
    if (!local_apart) local_apart = global_costmap;
    return *local_apart;
  }

  // The planner's and the controller's costmaps, as Nav2 keeps them: the tree clears the
  // planner's to replan without stale marks while the controller keeps seeing the obstacle.
  // Both take every scan and lane policy alike, so until one of them alone is cleared they
  // are one costmap: one beam update and one clearance field per scan, not two.
  planning::Costmap global_costmap;
  std::optional<planning::Costmap> local_apart;
  planning::Planner planner;
  std::unique_ptr<control::Controller> controller;
  control::CollisionMonitor monitor;
  RoadPerception perception;
  /// Every return of the latest scan, the curb included: the collision monitor's input.
  std::vector<Vec2> scan_points;
  /// The moving tracks at the current control time: the critic's and the monitor's input.
  std::vector<control::MovingObstacle> moving_obstacles;

  std::optional<Motion> current;
  std::map<MotionId, MotionState> history;
  MotionId next_id = 1;
  std::uint64_t scans_applied = 0;
  double next_control_time_s = 0.0;
  std::optional<Pose2D> goal;
  std::optional<double> speed_limit;
  std::optional<OperatorRequest> operator_request;
};

sim::SimulationConfig withSensingNoise(sim::SimulationConfig simulation,
                                       const SensingNoise& noise) {
  const bool on = noise.enabled;
  simulation.lidar.noise_std_m = on ? noise.range_std_m : 0.0;
  simulation.lidar.dropout_probability = on ? noise.dropout_probability : 0.0;
  simulation.localisation.position_std_m = on ? noise.position_std_m : 0.0;
  simulation.localisation.heading_std_rad = on ? noise.heading_std_rad : 0.0;
  simulation.localisation.correlation_time_s = noise.correlation_time_s;
  return simulation;
}

world::Result<InProcessSettings> loadInProcessSettings(const std::string& config_dir) {
  auto vehicle = world::loadVehicleParams(config_dir + "/vehicle.yaml");
  if (!vehicle) return world::Error{vehicle.error()};
  auto mppi = control::loadMppiSettings(config_dir + "/mppi.yaml");
  if (!mppi) return world::Error{mppi.error()};
  auto monitor = control::loadCollisionMonitorSettings(config_dir + "/collision_monitor.yaml");
  if (!monitor) return world::Error{monitor.error()};
  auto perception = loadPerceptionSettings(config_dir + "/perception.yaml");
  if (!perception) return world::Error{perception.error()};
  auto navigation = loadNavigationSettings(config_dir + "/navigation.yaml");
  if (!navigation) return world::Error{navigation.error()};
  InProcessSettings settings;
  settings.planner = navigation->planner;
  settings.control_rate_hz = navigation->control_rate_hz;
  settings.vehicle = vehicle.value();
  settings.mppi = mppi.value();
  settings.collision_monitor = monitor.value();
  settings.perception = perception.value();
  settings.simulation = withSensingNoise(settings.simulation, settings.perception.sensing_noise);
  return settings;
}

InProcessServices::InProcessServices(world::Scenario scenario, const InProcessSettings& settings)
    : impl_(std::make_unique<Impl>(std::move(scenario), settings)) {}

InProcessServices::~InProcessServices() = default;

void InProcessServices::setGoal(const Pose2D& goal) {
  impl_->goal = goal;
}

void InProcessServices::step(double duration_s) {
  const double end = impl_->sim.time() + duration_s - 1e-9;
  const double control_period = 1.0 / impl_->settings.control_rate_hz;
  while (impl_->sim.time() < end) {
    if (impl_->sim.time() >= impl_->next_control_time_s - 1e-9) {
      impl_->control();
      impl_->next_control_time_s += control_period;
    }
    impl_->sim.step();
  }
}

const sim::Simulation& InProcessServices::simulation() const {
  return impl_->sim;
}
sim::Simulation& InProcessServices::simulation() {
  return impl_->sim;
}
const planning::Costmap& InProcessServices::globalCostmap() const {
  return impl_->global_costmap;
}
const planning::Costmap& InProcessServices::localCostmap() const {
  return impl_->localCostmap();
}
const InProcessSettings& InProcessServices::settings() const {
  return impl_->settings;
}
const RoadPerception& InProcessServices::perception() const {
  return impl_->perception;
}

const std::vector<control::Intervention>& InProcessServices::interventions() const {
  return impl_->monitor.interventions();
}

std::optional<Path> InProcessServices::activePath() const {
  const auto& current = impl_->current;
  if (!current || current->kind != Motion::Kind::follow ||
      current->state.status != MotionStatus::running) {
    return std::nullopt;
  }
  return current->path;
}

PlanResult InProcessServices::plan(const Pose2D& goal, const std::string& planner_id) {
  if (!planner_id.empty() && planner_id != kPlannerId) {
    return {{},
            PlanError::unknown_planner,
            "planner_id '" + planner_id + "' is unknown; use '' or '" + kPlannerId + "'"};
  }
  impl_->applyNewScan();
  const planning::PlanResult result =
      impl_->planner.plan(impl_->pose(), goal, impl_->global_costmap);
  if (!result.ok()) return {{}, toPlanError(result.failure().kind), result.failure().message};
  return {result.path(), PlanError::none, ""};
}

bool InProcessServices::isPathValid(const Path& path) {
  impl_->applyNewScan();
  return std::all_of(path.poses.begin(), path.poses.end(), [&](const Pose2D& pose) {
    return impl_->global_costmap.isFootprintFree(pose);
  });
}

MotionId InProcessServices::follow(const Path& path, const std::string& controller_id) {
  // A path sent while a follow is running is a replan (the tree replans every second): the
  // controller takes it as an update, which keeps its timers when the goal is the same.
  const auto& current = impl_->current;
  const bool is_replan = current && current->kind == Motion::Kind::follow &&
                         current->state.status == MotionStatus::running;
  Motion motion;
  motion.kind = Motion::Kind::follow;
  motion.path = path;
  const MotionId id = impl_->start(std::move(motion));
  if (!controller_id.empty() && controller_id != kControllerId) {
    impl_->finish(MotionStatus::failed, "controller_id '" + controller_id +
                                            "' is unknown; use '' or '" + kControllerId + "'");
  } else if (path.empty()) {
    impl_->finish(MotionStatus::failed, "the path is empty");
  } else if (is_replan) {
    impl_->controller->updatePath(path);
  } else {
    impl_->controller->setPath(path);
  }
  return id;
}

MotionId InProcessServices::drive(const DriveRequest& request) {
  Motion motion;
  motion.kind = Motion::Kind::drive;
  motion.drive.emplace(impl_->sim.scenario().road, impl_->pose(), request);
  const Path path = motion.drive->path();
  const MotionId id = impl_->start(std::move(motion));
  if (request.distance_m <= 0.0 || request.speed_m_s == 0.0) {
    impl_->finish(MotionStatus::failed, "a drive needs a positive distance and a non-zero speed");
  } else {
    impl_->controller->setPath(path);
  }
  return id;
}

MotionId InProcessServices::wait(double duration_s) {
  Motion motion;
  motion.kind = Motion::Kind::wait;
  motion.wait_s = duration_s;
  return impl_->start(std::move(motion));
}

MotionState InProcessServices::motionState(MotionId id) const {
  if (impl_->current && impl_->current->id == id) return impl_->current->state;
  const auto it = impl_->history.find(id);
  if (it != impl_->history.end()) return it->second;
  return {MotionStatus::unknown, "motion " + std::to_string(id) + " was never started"};
}

void InProcessServices::cancelMotion(MotionId id) {
  auto& current = impl_->current;
  if (!current || current->id != id || current->state.status != MotionStatus::running) return;
  impl_->finish(MotionStatus::cancelled, "cancelled");
  impl_->sim.setCommand({});
}

void InProcessServices::stop() {
  auto& current = impl_->current;
  if (current && current->state.status == MotionStatus::running) {
    impl_->finish(MotionStatus::cancelled, "stopped");
  }
  impl_->sim.setCommand({});
}

void InProcessServices::clearCostmap() {
  impl_->global_costmap.clearObstacles();
  if (impl_->local_apart) impl_->local_apart->clearObstacles();
}

void InProcessServices::clearGlobalCostmap() {
  impl_->splitLocalCostmap();
  impl_->global_costmap.clearObstacles();
}

void InProcessServices::clearLocalCostmap() {
  impl_->splitLocalCostmap().clearObstacles();
}

void InProcessServices::setLanePolicy(LanePolicy policy) {
  impl_->global_costmap.setLanePolicy(policy);
  if (impl_->local_apart) impl_->local_apart->setLanePolicy(policy);
}
LanePolicy InProcessServices::lanePolicy() const {
  return impl_->global_costmap.lanePolicy();
}

void InProcessServices::setSpeedLimit(double speed_m_s) {
  impl_->speed_limit = speed_m_s > 0.0 ? std::optional<double>(speed_m_s) : std::nullopt;
}
std::optional<double> InProcessServices::speedLimit() const {
  return impl_->speed_limit;
}

std::optional<LaneInfo> InProcessServices::currentLane() const {
  return impl_->perception.currentLane(impl_->pose());
}

std::optional<std::string> InProcessServices::resolveLane(const std::string& lane) const {
  return impl_->perception.resolveLane(lane, impl_->pose());
}

std::optional<LaneClearance> InProcessServices::isLaneClear(const std::string& lane, double ahead_m,
                                                            double behind_m,
                                                            double time_needed_s) const {
  return impl_->perception.isLaneClear(lane, ahead_m, behind_m, time_needed_s, impl_->pose());
}

std::vector<perception::Track> InProcessServices::tracks() const {
  return impl_->perception.tracks();
}

bool InProcessServices::isObstacleAhead(double distance_m) const {
  return impl_->perception.isCorridorBlocked(impl_->pose(), distance_m, false);
}

std::optional<Pose2D> InProcessServices::lanePoseAhead(const std::string& lane,
                                                       double ahead_m) const {
  return impl_->perception.lanePoseAhead(lane, ahead_m, impl_->pose());
}

std::optional<LaneBlockage> InProcessServices::laneBlockage(const std::string& lane, double from_m,
                                                            double to_m) const {
  return impl_->perception.laneBlockage(lane, from_m, to_m, impl_->pose());
}

std::optional<double> InProcessServices::laneSeenFree(const std::string& lane, double from_m,
                                                      double to_m) const {
  return impl_->perception.laneSeenFree(lane, from_m, to_m, impl_->pose());
}

Pose2D InProcessServices::pose() const {
  return impl_->pose();
}

Velocity InProcessServices::velocity() const {
  const sim::VehicleState& state = impl_->sim.vehicle();
  return {state.speed_m_s,
          state.speed_m_s * std::tan(state.steering_rad) / impl_->settings.vehicle.wheelbase_m};
}

std::optional<Pose2D> InProcessServices::goal() const {
  return impl_->goal;
}

void InProcessServices::requestOperator(const std::string& message) {
  impl_->operator_request = OperatorRequest{message, impl_->sim.time()};
  stop();
}

std::optional<OperatorRequest> InProcessServices::operatorRequest() const {
  return impl_->operator_request;
}

double InProcessServices::now() const {
  return impl_->sim.time();
}

}  // namespace p2p::nav
