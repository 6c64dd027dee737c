#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/perception/track.hpp"
#include "prompts_to_pavement/planning/lane_policy.hpp"
#include "prompts_to_pavement/planning/path.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::nav {

using geometry::Pose2D;

/// A global path: poses with headings, first pose near the car (the planner's type).
using planning::Path;

/// True when both paths hold the same poses (FollowPath sends a path again only when it
/// changed).
bool samePath(const Path& a, const Path& b);

/// Which surfaces the planner and the controller may use (keep_lane, allow_oncoming,
/// allow_shoulder): the planning module's enum, so both sides of the interface agree.
using planning::LanePolicy;

/// Why planning failed; codes match action/ComputePathToPose.action's error_code.
enum class PlanError : std::uint8_t {
  none = 0,
  start_in_collision = 1,
  goal_in_collision = 2,
  goal_off_drivable_area = 3,
  no_path_within_budget = 4,
  unknown_planner = 5,
};

const char* toString(PlanError error);

/// The answer of Services::plan: a path, or a typed failure with a message saying what and
/// where.
struct PlanResult {
  Path path;
  PlanError error = PlanError::none;
  std::string message;

  bool ok() const { return error == PlanError::none; }
};

/// Each motion (following a path, a drive primitive, a wait) gets an id; starting a new
/// motion preempts the previous one, whose status becomes `preempted`. Cancelling an id
/// that is no longer the current motion does nothing, so a halted leaf never stops a
/// motion that another leaf started after it.
using MotionId = std::uint64_t;
inline constexpr MotionId kNoMotion = 0;

enum class MotionStatus {
  running,
  succeeded,    ///< goal of the path reached / distance driven / wait elapsed
  blocked,      ///< an obstacle stops the motion (the car has braked in front of it)
  no_progress,  ///< moving too little for too long
  failed,       ///< invalid request (empty path, ...) or time allowance exceeded
  cancelled,    ///< cancelled by cancelMotion or stop()
  preempted,    ///< replaced by a newer motion
  unknown,      ///< an id this service never issued
};

const char* toString(MotionStatus status);
/// True for every status but running.
inline bool isFinished(MotionStatus status) {
  return status != MotionStatus::running;
}

/// The status of a motion plus one line saying why it ended.
struct MotionState {
  MotionStatus status = MotionStatus::unknown;
  std::string message;
};

/// A straight motion along the heading the car has when it starts: forward for speed > 0,
/// backward for speed < 0. Fails when `time_allowance_s` runs out first; ends `blocked`, the
/// car braking short of it, when an obstacle on the way comes within braking distance.
struct DriveRequest {
  double distance_m = 0.0;  ///< > 0, measured along the starting heading
  double speed_m_s = 0.0;   ///< signed: < 0 backs up
  double time_allowance_s = 10.0;
};

/// How a straight drive from `start` lies on the road: the station and lateral offset it
/// starts at, whether it faces along the centerline (+1) or against it (-1), and whether its
/// heading is within kRoadAlignedHeadingRad of the road's. Both Services implementations
/// then drive it along the road at that offset, so that a heading error left over from the
/// previous motion does not carry the car off its lane.
struct DriveAlignment {
  double station_m = 0.0;
  double lateral_m = 0.0;
  double road_sign = 1.0;
  bool along_road = false;
};
inline constexpr double kRoadAlignedHeadingRad = 0.15;
DriveAlignment alignDrive(const world::Road& road, const Pose2D& start);

/// A straight drive as both Services implementations run it: the controller follows path(),
/// which ends at the drive's distance, at up to the drive's speed and stops at its end; the
/// drive ends when the car is there (or the controller reports the goal reached). As Nav2's
/// behaviours simulate ahead, each control cycle the corridor the car sweeps over corridorToCheck()
/// ahead of it (behind, reversing) must be free, else the drive ends `blocked` with the car braking
/// short of the obstacle.
class StraightDrive {
 public:
  StraightDrive(const world::Road& road, const Pose2D& start, const DriveRequest& request);

  const Path& path() const { return path_; }
  const DriveRequest& request() const { return request_; }
  bool backwards() const { return request_.speed_m_s < 0.0; }
  /// Metres driven in the drive's direction since the start: along the road when the drive
  /// follows it, else along the start heading.
  double travelled(const world::Road& road, const Pose2D& now) const;
  /// Metres beyond the bumper that must be free: what the car needs to stop from
  /// `speed_m_s` after `reaction_s`, plus a margin and the clearance it keeps, but no more
  /// than the `remaining_m` of the drive plus that clearance.
  double corridorToCheck(double speed_m_s, double remaining_m, double max_decel_m_s2,
                         double reaction_s) const;

 private:
  DriveRequest request_;
  Pose2D start_;
  DriveAlignment alignment_;
  Path path_;
};

/// How far the car needs to stop from `speed_m_s` with `max_decel_m_s2`, after reacting for
/// `reaction_s` at that speed.
double stoppingDistance(double speed_m_s, double max_decel_m_s2, double reaction_s);

/// Planar velocity of the car in its own frame.
struct Velocity {
  double speed_m_s = 0.0;  ///< along the heading; < 0 reversing
  double yaw_rate_rad_s = 0.0;
};

/// The lane the car is in, from the road map (a real car has it from its HD map).
struct LaneInfo {
  std::string id;
  bool is_oncoming = false;           ///< driven against the car's direction of travel
  double offset_from_center_m = 0.0;  ///< > 0 left of the lane centre
  double travel_heading_rad = 0.0;    ///< legal direction of travel at the car
  double width_m = 3.5;
  /// planning::inLaneTolerance of this lane and the car: this close to the centre the car
  /// counts as in the lane.
  double in_lane_tolerance_m = 0.3;
  /// planning::sideOverLineOffset of this lane and the car: further from the centre its side
  /// may be over the lane line.
  double side_over_line_offset_m = 0.4;
};

/// Obstacle returns that close a lane ahead: how far ahead of the car (along the road, in our
/// direction of travel) the first and the last of them lie. Only what the sensors saw: the
/// far face of a long vehicle shows once the car is beside it.
struct LaneBlockage {
  std::string lane;
  double near_m = 0.0;
  double far_m = 0.0;
};

/// The answer of a lane check: clear, or why not (which object, where, how fast, when it
/// reaches the checked stretch).
struct LaneClearance {
  bool clear = true;
  std::string reason;
};

/// An operator request raised by the tree.
struct OperatorRequest {
  std::string message;
  double stamp_s = 0.0;
};

/// What the navigation leaves ask of the car. Two implementations: in process over the
/// simulator, planner and controller (InProcessServices), and over ROS actions/topics.
/// Perception queries are answered from the car's sensors and costmap, never from
/// simulator ground truth. Calls never block on the motion: asynchronous work is started
/// and polled. All times are in the service's clock (sim time in process).
class Services {
 public:
  virtual ~Services() = default;

  /// Plans from the car's pose to `goal` under the current lane policy. `planner_id` ""
  /// selects the default planner.
  virtual PlanResult plan(const Pose2D& goal, const std::string& planner_id) = 0;
  /// True when the footprint along `path` is collision-free in the current costmap.
  virtual bool isPathValid(const Path& path) = 0;

  /// Starts following `path` with the controller `controller_id` ("" = default).
  virtual MotionId follow(const Path& path, const std::string& controller_id) = 0;
  /// Starts a straight drive (DriveOnHeading, BackUp).
  virtual MotionId drive(const DriveRequest& request) = 0;
  /// Holds the car stopped for `duration_s`, then succeeds.
  virtual MotionId wait(double duration_s) = 0;
  virtual MotionState motionState(MotionId id) const = 0;
  /// Cancels `id` when it is the current motion and brakes; otherwise does nothing.
  virtual void cancelMotion(MotionId id) = 0;
  /// Cancels any motion and brakes to a stop.
  virtual void stop() = 0;

  /// Forgets the obstacles the sensors marked in every costmap (fresh scans re-mark them).
  virtual void clearCostmap() = 0;
  /// As Nav2, the planner and the controller may keep costmaps of their own: these clear
  /// only the planner's (global) or the controller's (local) one. With a single costmap
  /// both clear it.
  virtual void clearGlobalCostmap() { clearCostmap(); }
  virtual void clearLocalCostmap() { clearCostmap(); }
  virtual void setLanePolicy(LanePolicy policy) = 0;
  virtual LanePolicy lanePolicy() const = 0;
  /// Caps the controller's speed; a value <= 0 removes the cap.
  virtual void setSpeedLimit(double speed_m_s) = 0;
  /// The active cap, nullopt when none.
  virtual std::optional<double> speedLimit() const = 0;

  /// The lane the car's reference point is in; nullopt on the shoulder or off the road.
  virtual std::optional<LaneInfo> currentLane() const = 0;
  /// Resolves a lane name for the lane queries: a lane id of the road map, "left" / "right"
  /// for the lane beside the current one, or "overtaking" for the one beside it on the side of
  /// the oncoming lanes as the map's lane directions place them (left in right-hand traffic,
  /// right in left-hand traffic); nullopt when there is none.
  virtual std::optional<std::string> resolveLane(const std::string& lane) const = 0;
  /// Clear when the sensors see nothing in `lane` from `behind_m` behind the car to
  /// `ahead_m` ahead of it (stations along the road) and no tracked object will enter that
  /// stretch within `time_needed_s` at its velocity. nullopt when the lane is unknown.
  virtual std::optional<LaneClearance> isLaneClear(const std::string& lane, double ahead_m,
                                                   double behind_m, double time_needed_s) const = 0;
  /// The objects the LiDAR tracker follows (what the car senses, not ground truth).
  virtual std::vector<perception::Track> tracks() const = 0;
  /// True when the sensors see an obstacle within `distance_m` ahead of the front bumper
  /// inside the corridor the car's footprint sweeps along its heading.
  virtual bool isObstacleAhead(double distance_m) const = 0;
  /// The pose `ahead_m` further along the road on the centre of `lane` (a lane id, "left",
  /// "right", or "shoulder" for the shoulder beside the lanes of our direction, away from the
  /// oncoming ones: the right of the direction of travel in right-hand traffic, the left in
  /// left-hand traffic),
  /// heading along our direction of travel. nullopt when the lane is unknown or the point
  /// lies beyond the road's end.
  virtual std::optional<Pose2D> lanePoseAhead(const std::string& lane, double ahead_m) const = 0;
  /// The blockage of `lane` (an id, "left" or "right") whose first return lies between
  /// `from_m` and `to_m` ahead of the car (negative: behind); nullopt when the lane is
  /// unknown or nothing is seen there.
  virtual std::optional<LaneBlockage> laneBlockage(const std::string& lane, double from_m,
                                                   double to_m) const = 0;
  /// How far ahead, from `from_m` up to `to_m`, the sensors see the centre of `lane` free:
  /// in range, not hidden behind anything, nothing on it (`to_m` when that holds up to the
  /// road's end). What lies beyond is unknown, not clear. nullopt when the lane is unknown.
  virtual std::optional<double> laneSeenFree(const std::string& lane, double from_m,
                                             double to_m) const = 0;

  virtual Pose2D pose() const = 0;
  virtual Velocity velocity() const = 0;
  /// The navigation goal the navigator was given; nullopt before the first one.
  virtual std::optional<Pose2D> goal() const = 0;

  /// Raises the operator flag (the latest message wins) and stops the car.
  virtual void requestOperator(const std::string& message) = 0;
  virtual std::optional<OperatorRequest> operatorRequest() const = 0;

  /// Seconds on the service's clock.
  virtual double now() const = 0;
};

}  // namespace p2p::nav
