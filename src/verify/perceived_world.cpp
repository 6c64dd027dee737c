#include "prompts_to_pavement/verify/perceived_world.hpp"

#include <algorithm>
#include <cmath>

#include "prompts_to_pavement/perception/clustering.hpp"

namespace p2p::verify {
namespace {

using geometry::Vec2;

double clampedStd(double variance, double low, double high) {
  return std::clamp(std::sqrt(std::max(variance, 0.0)), low, high);
}

Vec2 roadDirection(double heading_rad) {
  return {std::cos(heading_rad), std::sin(heading_rad)};
}

world::ObstacleType typeOfBox(double length_m, double width_m,
                              const PerceptionAssumptions& assumptions) {
  if (length_m >= assumptions.long_vehicle_length_m) return world::ObstacleType::truck;
  if (width_m >= assumptions.car_width_m) return world::ObstacleType::car;
  return world::ObstacleType::barrier;
}

/// A long vehicle seen from one end looks as short as the part of it the LiDAR reached: its
/// box grows away from the car to the shortest vehicle of its width.
void lengthenUnseenFarEnd(PerceivedObject& object, double car_station_m, double object_station_m,
                          const PerceptionAssumptions& assumptions) {
  double shortest = 0.0;
  if (object.width_m >= assumptions.long_vehicle_width_m) {
    shortest = assumptions.long_vehicle_length_m;
  } else if (object.width_m >= assumptions.car_width_m) {
    shortest = assumptions.car_length_m;
  }
  if (object.length_m >= shortest) return;
  const double away = object_station_m >= car_station_m ? 1.0 : -1.0;
  object.position += away * 0.5 * (shortest - object.length_m) * roadDirection(object.heading_rad);
  object.length_m = shortest;
  object.far_end_seen = false;
}

bool insideInflatedBox(const PerceivedObject& object, const Vec2& point, double margin_m) {
  const geometry::OrientedBox box{object.position, object.heading_rad,
                                  object.length_m + 2.0 * margin_m,
                                  object.width_m + 2.0 * margin_m};
  return box.contains(point);
}

}  // namespace

SensedScene senseScene(const nav::RoadPerception& perception, const geometry::Pose2D& pose,
                       double speed_m_s, const geometry::Pose2D& goal, double stamp_s,
                       double grid_resolution_m) {
  SensedScene scene;
  scene.road = perception.road();
  scene.own_direction = perception.ownDirection();
  scene.grid_resolution_m = grid_resolution_m;
  scene.pose = pose;
  scene.speed_m_s = speed_m_s;
  scene.goal = goal;
  scene.stamp_s = stamp_s;
  scene.tracks = perception.tracks();
  scene.returns = perception.obstaclePoints();
  return scene;
}

SensedScene senseScene(const nav::RoadPerception& perception, const nav::Services& services,
                       double grid_resolution_m) {
  return senseScene(perception, services.pose(), services.velocity().speed_m_s,
                    services.goal().value_or(services.pose()), services.now(), grid_resolution_m);
}

PerceivedWorld perceiveWorld(const SensedScene& scene, const PerceptionAssumptions& assumptions) {
  PerceivedWorld world;
  world.road = scene.road;
  world.own_direction = scene.own_direction;
  world.grid_resolution_m = scene.grid_resolution_m;
  world.ego = scene.pose;
  world.ego_speed_m_s = scene.speed_m_s;
  world.goal = scene.goal;
  const double car_station = scene.road.locate(geometry::position(scene.pose)).station_m;

  // Each track's box where the scan that the returns come from saw it (the objects stand
  // where constant velocity puts them at the scene's stamp, a moving car 0.8 m on at 8 m/s
  // a tenth of a second later): the returns it holds.
  std::vector<PerceivedObject> measured;
  for (const perception::Track& track : scene.tracks) {
    PerceivedObject object;
    object.label = "T" + std::to_string(track.id);
    // Where constant velocity puts it now: the scene may be a little newer than the scan.
    object.position = perception::predictedPosition(track, scene.stamp_s - track.stamp_s);
    object.heading_rad = track.heading_rad;
    object.length_m = std::max(track.length_m, 0.2);
    object.width_m = std::max(track.width_m, 0.2);
    const bool moving = track.speed() >= assumptions.moving_speed_m_s;
    object.velocity = moving ? track.velocity : Vec2::Zero();
    object.station_std_m = clampedStd(track.covariance(0, 0), assumptions.min_station_std_m,
                                      assumptions.max_station_std_m);
    object.speed_std_m_s = clampedStd(track.covariance(2, 2), assumptions.min_speed_std_m_s,
                                      assumptions.max_speed_std_m_s);
    lengthenUnseenFarEnd(object, car_station, track.station_m, assumptions);
    object.type = typeOfBox(object.length_m, object.width_m, assumptions);
    world.objects.push_back(object);
    object.position -= perception::predictedPosition(track, scene.stamp_s - track.stamp_s) -
                       perception::predictedPosition(track, 0.0);
    measured.push_back(object);
  }

  // Returns that no track holds yet (an object seen for fewer scans than a track needs)
  // are parked boxes around their clusters.
  std::vector<Vec2> loose;
  for (const Vec2& point : scene.returns) {
    const bool held = std::any_of(measured.begin(), measured.end(), [&](const auto& o) {
      return insideInflatedBox(o, point, assumptions.track_margin_m);
    });
    if (!held) loose.push_back(point);
  }
  int cluster_index = 0;
  for (const perception::Cluster& cluster :
       perception::clusterReturns(scene.road, geometry::position(scene.pose), loose)) {
    PerceivedObject object;
    object.label = "S" + std::to_string(++cluster_index);
    object.position = cluster.center;
    object.heading_rad = scene.road.locate(cluster.center).heading_rad;
    object.length_m = std::max(cluster.length_m(), 0.2);
    object.width_m = std::max(cluster.width_m(), 0.2);
    object.station_std_m = assumptions.min_station_std_m;
    const double station = 0.5 * (cluster.station_min_m + cluster.station_max_m);
    lengthenUnseenFarEnd(object, car_station, station, assumptions);
    object.type = typeOfBox(object.length_m, object.width_m, assumptions);
    world.objects.push_back(object);
  }
  return world;
}

namespace {

/// Where a moving object goes until `time_limit_s`. One in a lane that moves more along the
/// road than across it is a road user: it keeps its place across the road and follows the
/// road's course at its speed along it, as the monitor and the drive expect of traffic (a
/// straight line from a young track's velocity would cross into the next lane within
/// seconds at a few hundredths of a radian off, and around every bend). Anything else goes
/// straight on at its velocity (a pedestrian crossing).
std::vector<world::TimedWaypoint> pathOf(const world::Road& road, const PerceivedObject& object,
                                         double time_limit_s) {
  const geometry::PolylineProjection at = road.locate(object.position);
  const Vec2 along = roadDirection(at.heading_rad);
  const double along_speed = object.velocity.dot(along);
  const double across_speed = std::abs(geometry::cross(along, object.velocity));
  if (!road.laneAt(object.position) || std::abs(along_speed) <= across_speed) {
    const Vec2 end = object.position + object.velocity * time_limit_s;
    return {{object.position.x(), object.position.y(), 0.0}, {end.x(), end.y(), time_limit_s}};
  }
  constexpr double kWaypointStep_s = 0.25;
  std::vector<world::TimedWaypoint> path;
  for (double t = 0.0;; t += kWaypointStep_s) {
    const double station = std::clamp(at.station_m + along_speed * t, 0.0, road.length());
    const Vec2 point = road.centerline().offsetPoint(station, at.lateral_m);
    path.push_back({point.x(), point.y(), t});
    if (t >= time_limit_s) break;
  }
  return path;
}

}  // namespace

world::Scenario toScenario(const PerceivedWorld& world, const std::vector<PerceivedObject>& objects,
                           double time_limit_s) {
  world::Scenario scenario;
  scenario.name = "perceived_world";
  scenario.source = "perceived world";
  scenario.road = world.road;
  scenario.grid_resolution_m = world.grid_resolution_m;
  scenario.ego = world.ego;
  scenario.ego_speed_m_s = world.ego_speed_m_s;
  scenario.goal = world.goal;
  scenario.time_limit_s = time_limit_s;
  for (const PerceivedObject& object : objects) {
    world::Obstacle obstacle;
    obstacle.type = object.type;
    obstacle.pose = {object.position.x(), object.position.y(), object.heading_rad};
    obstacle.length = object.length_m;
    obstacle.width = object.width_m;
    obstacle.height = 1.5;
    if (object.velocity.norm() > 0.0) obstacle.path = pathOf(world.road, object, time_limit_s);
    scenario.obstacles.push_back(obstacle);
  }
  return scenario;
}

}  // namespace p2p::verify
