#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "prompts_to_pavement/control/command.hpp"
#include "prompts_to_pavement/control/goal_checker.hpp"
#include "prompts_to_pavement/control/moving_obstacle.hpp"
#include "prompts_to_pavement/control/optimizer.hpp"
#include "prompts_to_pavement/control/path_tracker.hpp"
#include "prompts_to_pavement/control/progress_checker.hpp"
#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/planning/path.hpp"

namespace p2p::control {

enum class ControllerStatus {
  following,     ///< driving along the path
  goal_reached,  ///< within the goal tolerances and stopped
  blocked,       ///< stopped in front of an obstacle on the path for blocked_time_s
  no_progress,   ///< moved less than progress_radius_m for progress_time_s
  no_path,       ///< no path set
};

const char* toString(ControllerStatus status);

struct ControllerOutput {
  Command command;
  ControllerStatus status = ControllerStatus::no_path;
  std::string message;
  /// Distance along the path from the car to where its footprint would first touch a
  /// lethal cell; infinity when the looked-ahead part is clear.
  double free_distance_m = 0.0;
  /// True when the safety check overrode MPPI's command with braking.
  bool is_safety_stop = false;
};

/// Follows a path with MPPI and decides when following has succeeded or failed. Each call
/// re-optimises from the warm start; then a safety check walks the chosen trajectory over
/// the braking distance plus the stop clearance and brakes at the car's limit if the
/// footprint would touch a lethal cell there, so the car never drives into an obstacle to
/// follow the path. A blockage on the path ahead moves MPPI's target to a stopping point the
/// stop clearance before it; once the car stands there for blocked_time_s the status is
/// `blocked` and stays so until the next setPath() or updatePath().
class Controller {
 public:
  static world::Result<std::unique_ptr<Controller>> create(const MppiSettings& settings);

  const MppiSettings& settings() const { return optimizer_->settings(); }

  /// Starts following `path` (resets the progress and blockage timers; keeps the warm start
  /// when a path is replaced while driving).
  void setPath(planning::Path path);
  /// Replaces the path being followed by a replanned one. When it ends at the same goal
  /// (within the goal tolerances) the progress and blockage timers keep running, as Nav2's
  /// controller server keeps its progress checker on a path update: however often the tree
  /// replans, a car held up before an obstacle is still reported blocked and one that goes
  /// nowhere still fails its progress check. Toward another goal it is setPath().
  void updatePath(planning::Path path);
  void clearPath();
  bool hasPath() const { return !tracker_.empty(); }
  const planning::Path& path() const { return tracker_.path(); }
  /// Caps the speed (SetSpeedLimit); at most the reference speed.
  void setSpeedLimit(double speed_m_s);
  double speedLimit() const { return speed_limit_m_s_; }
  /// The road users the next commands keep clear of (the dynamic_obstacle critic), as of
  /// the next computeCommand(); replaces the previous set. Static obstacles belong in the
  /// costmap.
  void setMovingObstacles(std::vector<MovingObstacle> obstacles);
  const std::vector<MovingObstacle>& movingObstacles() const { return moving_obstacles_; }

  ControllerOutput computeCommand(const geometry::Pose2D& pose, double speed_m_s,
                                  const planning::Costmap& costmap, double now_s);

  /// The optimal trajectory of the last call, and up to `count` sampled ones (for display).
  std::vector<geometry::Pose2D> optimalTrajectory() const;
  std::vector<std::vector<geometry::Pose2D>> sampledTrajectories(int count) const;

 private:
  explicit Controller(std::unique_ptr<Optimizer> optimizer);
  double freeDistanceAhead(const planning::Costmap& costmap, double lookahead_m) const;
  bool isOptimalTrajectorySafe(const planning::Costmap& costmap, const geometry::Pose2D& pose,
                               double speed_m_s) const;
  ControllerOutput stopWith(ControllerStatus status, std::string message,
                            double free_distance_m) const;

  std::unique_ptr<Optimizer> optimizer_;
  PathTracker tracker_;
  ProgressChecker progress_;
  GoalChecker goal_checker_;
  double speed_limit_m_s_;
  std::vector<MovingObstacle> moving_obstacles_;
  std::optional<double> last_time_s_;
  std::optional<double> stopped_at_blockage_since_s_;
  bool is_blocked_ = false;
  bool needs_progress_reset_ = true;
};

}  // namespace p2p::control
