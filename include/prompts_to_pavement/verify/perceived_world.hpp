#pragma once

#include <string>
#include <vector>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/nav/road_perception.hpp"
#include "prompts_to_pavement/nav/services.hpp"
#include "prompts_to_pavement/perception/track.hpp"
#include "prompts_to_pavement/world/obstacle.hpp"
#include "prompts_to_pavement/world/road.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::verify {

/// What the car knows when its tree fails: the road of its HD map, its own state and goal,
/// and what its LiDAR sees (tracks and the latest scan's returns on the carriageway). Both
/// stacks can fill it; nothing in it comes from an obstacle list or the simulator's truth.
struct SensedScene {
  world::Road road;
  world::LaneDirection own_direction = world::LaneDirection::forward;
  double grid_resolution_m = 0.2;
  geometry::Pose2D pose;
  double speed_m_s = 0.0;
  geometry::Pose2D goal;
  double stamp_s = 0.0;  ///< when it was sensed (the services' clock)
  std::vector<perception::Track> tracks;
  std::vector<geometry::Vec2> returns;
};

/// The scene as `perception` knows it, with the car at `pose` moving at `speed_m_s` toward
/// `goal` at `stamp_s`. `grid_resolution_m` is the costmap's cell size (map configuration).
SensedScene senseScene(const nav::RoadPerception& perception, const geometry::Pose2D& pose,
                       double speed_m_s, const geometry::Pose2D& goal, double stamp_s,
                       double grid_resolution_m);
/// The scene as `perception` and `services` know it now.
SensedScene senseScene(const nav::RoadPerception& perception, const nav::Services& services,
                       double grid_resolution_m);

/// One object of the perceived world: a road-aligned box at its measured velocity, with how
/// unsure perception is of it.
struct PerceivedObject {
  /// "T<id>" for a track, "S<k>" for a static cluster of returns no track holds, "U<k>" for
  /// unseen traffic that a copy adds.
  std::string label;
  world::ObstacleType type = world::ObstacleType::car;
  geometry::Vec2 position;   ///< box centre at the scene's stamp, world
  double heading_rad = 0.0;  ///< the box's length axis (the road's direction there)
  double length_m = 0.0;
  double width_m = 0.0;
  geometry::Vec2 velocity = geometry::Vec2::Zero();
  /// Standard deviations of the centre along the road and of the speed along it.
  double station_std_m = 0.0;
  double speed_std_m_s = 0.0;
  /// False when the LiDAR has not seen the far end yet: the box was lengthened to the
  /// shortest vehicle of its width, and may be longer still.
  bool far_end_seen = true;
};

/// How sensed boxes become perceived objects.
struct PerceptionAssumptions {
  /// A box at least this wide that looks shorter than `long_vehicle_length_m` is a long
  /// vehicle seen from one end (trucks, buses); narrower ones of at least
  /// `car_width_m` are cars.
  double long_vehicle_width_m = 2.2;
  double long_vehicle_length_m = 8.0;
  double car_width_m = 1.5;
  double car_length_m = 4.4;
  /// Returns of one scan closer than this to a track's box belong to it.
  double track_margin_m = 0.5;
  /// A track slower than this is parked.
  double moving_speed_m_s = 0.5;
  /// Bounds on the standard deviations taken from a track's covariance.
  double min_station_std_m = 0.1, max_station_std_m = 1.0;
  double min_speed_std_m_s = 0.2, max_speed_std_m_s = 1.5;
};

/// The world as the car perceives it: the scene's road, the car where it is and at its
/// speed, its goal, and one object per track and per cluster of returns no track covers.
struct PerceivedWorld {
  world::Road road;
  world::LaneDirection own_direction = world::LaneDirection::forward;
  double grid_resolution_m = 0.2;
  geometry::Pose2D ego;
  double ego_speed_m_s = 0.0;
  geometry::Pose2D goal;
  std::vector<PerceivedObject> objects;
};

PerceivedWorld perceiveWorld(const SensedScene& scene,
                             const PerceptionAssumptions& assumptions = {});

/// A scenario for the in-process simulator: the perceived world's road, car and goal, its
/// objects as obstacles from t = 0, and `time_limit_s`. A moving object in a lane that moves
/// more along the road than across it keeps its place across the road and follows the
/// road's course at its speed along it; any other goes straight on at its velocity.
world::Scenario toScenario(const PerceivedWorld& world, const std::vector<PerceivedObject>& objects,
                           double time_limit_s);

}  // namespace p2p::verify
