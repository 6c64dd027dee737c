#include "prompts_to_pavement/control/controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::control {
namespace {

std::vector<geometry::Pose2D> trajectoryRow(const Trajectories& trajectories, int row) {
  std::vector<geometry::Pose2D> poses;
  for (int t = 0; t < trajectories.x.cols(); ++t) {
    poses.push_back({trajectories.x(row, t), trajectories.y(row, t), trajectories.yaw(row, t)});
  }
  return poses;
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  const int length = std::snprintf(nullptr, 0, pattern, a, b, c);
  std::string text(static_cast<std::size_t>(std::max(length, 0)), '\0');
  std::snprintf(text.data(), text.size() + 1, pattern, a, b, c);
  return text;
}

}  // namespace

const char* toString(ControllerStatus status) {
  switch (status) {
    case ControllerStatus::following:
      return "following";
    case ControllerStatus::goal_reached:
      return "goal_reached";
    case ControllerStatus::blocked:
      return "blocked";
    case ControllerStatus::no_progress:
      return "no_progress";
    case ControllerStatus::no_path:
      return "no_path";
  }
  return "no_path";
}

world::Result<std::unique_ptr<Controller>> Controller::create(const MppiSettings& settings) {
  world::Result<std::unique_ptr<Optimizer>> optimizer = Optimizer::create(settings);
  if (!optimizer) return world::Error{optimizer.error()};
  return std::unique_ptr<Controller>(new Controller(std::move(optimizer).value()));
}

Controller::Controller(std::unique_ptr<Optimizer> optimizer)
    : optimizer_(std::move(optimizer)),
      progress_(settings().checks.progress_radius_m, settings().checks.progress_time_s),
      goal_checker_(settings().checks.goal_xy_tolerance_m, settings().checks.goal_yaw_tolerance_rad,
                    settings().checks.stopped_speed_m_s),
      speed_limit_m_s_(settings().reference_speed_m_s) {}

void Controller::setPath(planning::Path path) {
  tracker_ = PathTracker(std::move(path));
  is_blocked_ = false;
  stopped_at_blockage_since_s_.reset();
  needs_progress_reset_ = true;
}

void Controller::updatePath(planning::Path path) {
  const ControllerCheckSettings& checks = settings().checks;
  const bool same_goal =
      !tracker_.empty() && !path.poses.empty() &&
      geometry::planarDistance(tracker_.goal(), path.poses.back()) <= checks.goal_xy_tolerance_m &&
      std::abs(geometry::angleDifference(tracker_.goal().yaw, path.poses.back().yaw)) <=
          checks.goal_yaw_tolerance_rad;
  if (!same_goal) {
    setPath(std::move(path));
    return;
  }
  tracker_ = PathTracker(std::move(path));
}

void Controller::clearPath() {
  tracker_ = PathTracker();
  optimizer_->reset();
  is_blocked_ = false;
  stopped_at_blockage_since_s_.reset();
}

void Controller::setSpeedLimit(double speed_m_s) {
  speed_limit_m_s_ = std::clamp(speed_m_s, 0.0, settings().reference_speed_m_s);
}

void Controller::setMovingObstacles(std::vector<MovingObstacle> obstacles) {
  moving_obstacles_ = std::move(obstacles);
}

ControllerOutput Controller::computeCommand(const geometry::Pose2D& pose, double speed_m_s,
                                            const planning::Costmap& costmap, double now_s) {
  const MppiSettings& config = settings();
  const ControllerCheckSettings& checks = config.checks;
  if (last_time_s_) {
    optimizer_->shiftControlSequence(
        static_cast<int>(std::lround((now_s - *last_time_s_) / config.model_dt)));
  }
  last_time_s_ = now_s;
  if (tracker_.empty()) return stopWith(ControllerStatus::no_path, "no path to follow", 0.0);
  if (needs_progress_reset_) {
    progress_.reset(pose, now_s);
    needs_progress_reset_ = false;
  }
  tracker_.updateProgress(pose);

  if (goal_checker_.isGoalReached(pose, speed_m_s, tracker_.goal())) {
    optimizer_->reset();
    return stopWith(ControllerStatus::goal_reached, "goal reached",
                    std::numeric_limits<double>::infinity());
  }

  const double braking_m = speed_m_s * speed_m_s / (2.0 * config.vehicle.max_decel_m_s2) +
                           std::abs(speed_m_s) * config.model_dt;
  const double free_m =
      freeDistanceAhead(costmap, braking_m + checks.stop_clearance_m + checks.blockage_lookahead_m);
  // Where the car stops for a blockage: the stop clearance short of the first path pose
  // whose footprint is blocked.
  const double stop_ahead_m = free_m - checks.stop_clearance_m;
  const bool is_stopped = std::abs(speed_m_s) <= checks.stopped_speed_m_s;
  if (is_stopped && stop_ahead_m < checks.blockage_standoff_m) {
    if (!stopped_at_blockage_since_s_) stopped_at_blockage_since_s_ = now_s;
    if (now_s - *stopped_at_blockage_since_s_ >= checks.blocked_time_s) is_blocked_ = true;
  } else if (!is_blocked_) {
    stopped_at_blockage_since_s_.reset();
  }
  if (is_blocked_) {
    if (free_m <= 0.0) {
      // The car's own footprint on the path is not free: "0.0 m ahead" would send a reader
      // looking for something in front of the car.
      return stopWith(ControllerStatus::blocked,
                      format("blocked: the path is obstructed where the car stands, at (%.1f, "
                             "%.1f): its footprint reaches an obstacle or the margin of a surface "
                             "the lane policy forbids; back up, replan or change the lane policy",
                             pose.x, pose.y),
                      free_m);
    }
    const geometry::Pose2D at = tracker_.poseAt(tracker_.progressStation() + free_m);
    return stopWith(ControllerStatus::blocked,
                    format("blocked: the path is obstructed %.1f m ahead, near (%.1f, %.1f); "
                           "replan or change the lane policy",
                           free_m, at.x, at.y),
                    free_m);
  }
  if (!progress_.check(pose, now_s)) {
    return stopWith(ControllerStatus::no_progress,
                    format("no progress: moved less than %.2f m in %.1f s",
                           checks.progress_radius_m, checks.progress_time_s),
                    free_m);
  }

  OptimizerInput input;
  input.pose = pose;
  input.speed_m_s = speed_m_s;
  input.costmap = &costmap;
  input.path = &tracker_;
  input.target_station_m = std::isfinite(free_m)
                               ? std::clamp(tracker_.progressStation() + stop_ahead_m,
                                            tracker_.progressStation(), tracker_.length())
                               : tracker_.length();
  input.speed_limit_m_s = speed_limit_m_s_;
  input.moving_obstacles = &moving_obstacles_;
  optimizer_->optimize(input);

  ControllerOutput output;
  output.status = ControllerStatus::following;
  output.free_distance_m = free_m;
  const ControlSamples& chosen = optimizer_->optimalControls();
  output.command = {chosen.v(0, 0), chosen.w(0, 0)};
  if (!isOptimalTrajectorySafe(costmap, pose, speed_m_s)) {
    output.command.v_m_s = 0.0;
    output.is_safety_stop = true;
    output.message =
        "braking: the chosen trajectory would come closer than the stop clearance "
        "to a lethal cell";
  }
  return output;
}

double Controller::freeDistanceAhead(const planning::Costmap& costmap, double lookahead_m) const {
  const double from = tracker_.progressStation();
  const std::vector<geometry::Pose2D>& poses = tracker_.path().poses;
  for (size_t i = tracker_.progressIndex(); i < poses.size(); ++i) {
    const double ahead = tracker_.stationOf(i) - from;
    if (ahead > lookahead_m) break;
    if (!costmap.isFootprintFree(poses[i])) return ahead;
  }
  return std::numeric_limits<double>::infinity();
}

bool Controller::isOptimalTrajectorySafe(const planning::Costmap& costmap,
                                         const geometry::Pose2D& pose, double speed_m_s) const {
  // Every state the car could reach before it has braked to a stop, plus the stop
  // clearance, must keep its footprint free.
  const MppiSettings& config = settings();
  const double reach_m = speed_m_s * speed_m_s / (2.0 * config.vehicle.max_decel_m_s2) +
                         config.checks.stop_clearance_m;
  const Trajectories& optimal = optimizer_->optimalTrajectory();
  const ControlSamples& controls = optimizer_->optimalControls();
  // A car whose footprint already reaches into a lethal cell's margin (it stopped slanted
  // at the edge of what the lane policy lets it drive, say) may move as long as it reaches
  // no deeper: else no command could ever take it out again.
  const double standing_m = costmap.footprintMargin(pose);
  double travelled = 0.0;
  for (int t = 0; t < optimal.x.cols() && travelled <= reach_m; ++t) {
    travelled += std::abs(controls.v(0, t)) * config.model_dt;
    const double margin =
        costmap.footprintMargin({optimal.x(0, t), optimal.y(0, t), optimal.yaw(0, t)});
    const bool deeper = standing_m > 0.0 || margin < standing_m;
    if (margin <= 0.0 && deeper) return false;
  }
  return true;
}

ControllerOutput Controller::stopWith(ControllerStatus status, std::string message,
                                      double free_distance_m) const {
  ControllerOutput output;
  output.status = status;
  output.message = std::move(message);
  output.free_distance_m = free_distance_m;
  return output;
}

std::vector<geometry::Pose2D> Controller::optimalTrajectory() const {
  return trajectoryRow(optimizer_->optimalTrajectory(), 0);
}

std::vector<std::vector<geometry::Pose2D>> Controller::sampledTrajectories(int count) const {
  const Trajectories& sampled = optimizer_->sampledTrajectories();
  const int batch = static_cast<int>(sampled.x.rows());
  std::vector<std::vector<geometry::Pose2D>> result;
  const int n = std::clamp(count, 0, batch);
  for (int k = 0; k < n; ++k) result.push_back(trajectoryRow(sampled, k * batch / n));
  return result;
}

}  // namespace p2p::control
