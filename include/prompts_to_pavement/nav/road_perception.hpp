#pragma once

#include <optional>
#include <string>
#include <vector>

#include "prompts_to_pavement/control/moving_obstacle.hpp"
#include "prompts_to_pavement/nav/services.hpp"
#include "prompts_to_pavement/perception/tracker.hpp"
#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/world/result.hpp"
#include "prompts_to_pavement/world/road.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::nav {

/// Imperfect sensing of the simulated car: LiDAR range noise and dropped returns, and an
/// error on the pose the stack is given. Both stacks, the tracker, the costmaps, the
/// collision monitor, the grounded context and verification's copies see only the noisy
/// data; the simulator keeps the truth for contacts and the run's record. Off unless a
/// perception file turns it on.
struct SensingNoise {
  bool enabled = false;
  double range_std_m = 0.0;          ///< Gaussian LiDAR range noise
  double dropout_probability = 0.0;  ///< chance that a return is lost
  double position_std_m = 0.0;       ///< localisation error along and across the car
  double heading_std_rad = 0.0;      ///< localisation heading error
  double correlation_time_s = 2.0;   ///< how slowly the pose error drifts
};

struct PerceptionSettings {
  /// LiDAR returns closer than this to the road edge are the curb, not an object.
  double curb_margin_m = 0.3;
  /// Half-width margin of the corridor IsObstacleAhead looks along.
  double corridor_margin_m = 0.3;
  /// Returns in a lane less than this far apart belong to one blockage: a car cannot pull
  /// back into a shorter gap and out again.
  double blockage_merge_gap_m = 15.0;
  /// The costmaps' obstacle cells no beam has hit for this long are forgotten (0: never).
  double obstacle_decay_s = 3.0;
  /// A track at least this fast is a moving obstacle to the controller and the collision
  /// monitor; slower ones (parked, standing) are left to the scan returns.
  double moving_speed_m_s = 1.5;
  /// ... once it was given returns in this many scans, the latest included. The side of a
  /// parked truck coming into view at a grazing angle gives short-lived single-return
  /// clusters whose first few scans look like 10-15 m/s; a real car keeps its returns.
  int moving_hits = 8;
  perception::TrackerSettings tracker;
  SensingNoise sensing_noise;
};

/// The settings of a perception file (config/perception.yaml); errors name the file, line
/// and field.
world::Result<PerceptionSettings> loadPerceptionSettings(const std::string& path);

/// How close to the road's edges a return is the curb: `curb_margin`, growing with range by
/// the heading error the pose estimate may have (sensing_noise).
perception::CurbMargin curbMargin(const PerceptionSettings& settings);

/// The costmap settings of both stacks under `settings` (the obstacle decay).
planning::CostmapSettings costmapSettings(const PerceptionSettings& settings);

/// How far inside the road edge a car on the shoulder keeps its reference point: the
/// costmap's footprint-cover radius plus two cells, so the whole cover stays on free cells.
double shoulderInset(const planning::Costmap& costmap);

/// The lane and obstacle queries of nav::Services, answered from the road of the HD map, the
/// object returns of the latest LiDAR scan and the tracks of the obstacle tracker fed with
/// every scan, never from an obstacle list. Both Services implementations (in process and
/// over ROS) answer through it, so a tree sees the same road and tracks in both. Not
/// thread-safe: the owner guards it.
class RoadPerception {
 public:
  /// `own_direction`: the direction of the car's own lanes (world::egoLaneDirection).
  RoadPerception(world::Road road, world::LaneDirection own_direction, world::VehicleParams vehicle,
                 double shoulder_inset_m, const PerceptionSettings& settings = {});

  const world::Road& road() const { return road_; }
  world::LaneDirection ownDirection() const { return own_direction_; }
  const world::VehicleParams& vehicle() const { return vehicle_; }

  /// Keeps, of a scan's beam ends that hit something, those on the carriageway (objects,
  /// not the curb or the verge); they replace the previous scan's and update the tracks.
  /// `sensor`: where the scan was taken from; `stamp_s`: when; `range_m`: the farthest the
  /// sensor sees. A stamp older than the previous one (the simulation was reset) starts
  /// the tracks afresh.
  void setScanHits(const geometry::Vec2& sensor, const std::vector<geometry::Vec2>& hits,
                   double stamp_s, double range_m);
  const std::vector<geometry::Vec2>& obstaclePoints() const { return obstacle_points_; }
  /// The tracked objects as of the latest scan.
  const std::vector<perception::Track>& tracks() const { return tracks_; }
  /// The tracks that move, as the controller's critic and the collision monitor take them:
  /// predicted from the latest scan to `time_s` at their tracked velocity. Only tracks that
  /// meet PerceptionSettings::moving_speed_m_s and moving_hits and were given more than one
  /// return in a scan; the others stay with the scan returns, which already hold them.
  std::vector<control::MovingObstacle> movingObstacles(double time_s) const;

  std::optional<LaneInfo> currentLane(const Pose2D& car) const;
  std::optional<std::string> resolveLane(const std::string& lane, const Pose2D& car) const;
  /// Services::isLaneClear for the car at `car`.
  std::optional<LaneClearance> isLaneClear(const std::string& lane, double ahead_m, double behind_m,
                                           double time_needed_s, const Pose2D& car) const;
  /// True when an obstacle return lies in the corridor of the footprint from its front (or,
  /// `backwards`, its rear) to `distance_m` beyond it.
  bool isCorridorBlocked(const Pose2D& car, double distance_m, bool backwards) const;
  std::optional<Pose2D> lanePoseAhead(const std::string& lane, double ahead_m,
                                      const Pose2D& car) const;
  /// The blockage of `lane` (an id, "left" or "right") whose first return lies between
  /// `from_m` and `to_m` ahead of the car. nullopt when the lane is unknown or nothing is
  /// there.
  std::optional<LaneBlockage> laneBlockage(const std::string& lane, double from_m, double to_m,
                                           const Pose2D& car) const;
  /// Services::laneSeenFree for the car at `car`: how far ahead, from `from_m` up to
  /// `to_m`, the centre of `lane` lies in the latest scan's view with nothing on it. A point
  /// is in view when it is within range and no return lies nearer on the line of sight to
  /// it (within kSightLineWidth_m); returns on the carriageway are what hide the road
  /// behind them (a roof sensor sees over the curb). A lane seen free to the end of the
  /// mapped road is free to `to_m`. nullopt when the lane is unknown.
  std::optional<double> laneSeenFree(const std::string& lane, double from_m, double to_m,
                                     const Pose2D& car) const;
  /// How close to a line of sight a return hides what lies behind it: about the gap
  /// between neighbouring 1° beams on a vehicle 17 m away.
  static constexpr double kSightLineWidth_m = 0.3;

 private:
  /// +1 when the car's own lanes run along the centerline, -1 against it.
  double travelSign() const;
  /// Whether the oncoming lanes lie right of ours in our direction of travel (left-hand
  /// traffic), from the lanes' directions in the map; false on a road of one direction.
  bool oncomingOnTheRight() const;
  /// The lateral offset (from the centerline) of the shoulder point a "shoulder" query
  /// names: beside the lanes of our direction, on the side away from the oncoming lanes (the
  /// right of the direction of travel in right-hand traffic, the left in left-hand traffic;
  /// the right on a road with lanes of one direction only).
  double ownShoulderLateral() const;
  /// The lane a lane query starts from: the one the car is in, else the nearest by offset.
  const world::Lane* referenceLane(const Pose2D& car) const;
  /// A lane id, "left" / "right" of the reference lane in our direction of travel, or
  /// "overtaking": the lane beside it on the side of the oncoming lanes (left in right-hand
  /// traffic, right in left-hand traffic).
  const world::Lane* laneNamed(const std::string& name, const Pose2D& car) const;

  world::Road road_;
  world::LaneDirection own_direction_;
  world::VehicleParams vehicle_;
  double shoulder_inset_m_;
  PerceptionSettings settings_;
  std::vector<geometry::Vec2> obstacle_points_;
  geometry::Vec2 sensor_ = geometry::Vec2::Zero();
  double range_m_ = 0.0;
  perception::Tracker tracker_;
  std::vector<perception::Track> tracks_;
};

}  // namespace p2p::nav
