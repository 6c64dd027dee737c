#include "unseen_traffic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include <tinyxml2.h>

#include "prompts_to_pavement/nav/road_perception.hpp"
#include "random_draws.hpp"

namespace p2p::verify {
namespace {

using geometry::Vec2;

constexpr double kDriverAccel_m_s2 = 1.5;

/// +1 when lanes of `direction` run toward larger stations.
double travelSign(world::LaneDirection direction) {
  return direction == world::LaneDirection::forward ? 1.0 : -1.0;
}

/// The path of a car keeping the centre of `lane` from `station_m`, in the lane's direction,
/// from `start_s` until `end_s`: from `speed_m_s` it speeds up or slows down at `accel_m_s2`
/// to `target_m_s` and holds it (one waypoint per quarter second).
std::vector<world::TimedWaypoint> lanePath(const world::Road& road, const world::Lane& lane,
                                           double station_m, double speed_m_s, double target_m_s,
                                           double accel_m_s2, double start_s, double end_s,
                                           const std::optional<Vec2>& from = std::nullopt) {
  std::vector<world::TimedWaypoint> path;
  const double sign = travelSign(lane.direction);
  const double change_s = std::abs(target_m_s - speed_m_s) / accel_m_s2;
  const double accel = target_m_s >= speed_m_s ? accel_m_s2 : -accel_m_s2;
  // From where the car is, it reaches the lane's line half a second later.
  if (from) path.push_back({from->x(), from->y(), start_s});
  for (double dt = from ? 0.5 : 0.0;; dt += 0.25) {
    const double ramp = std::min(dt, change_s);
    const double travelled =
        speed_m_s * ramp + 0.5 * accel * ramp * ramp + target_m_s * (dt - ramp);
    const double s = std::clamp(station_m + sign * travelled, 0.0, road.length());
    const Vec2 point = road.laneCenterAt(lane, s);
    path.push_back({point.x(), point.y(), start_s + dt});
    if (start_s + dt >= end_s) break;
  }
  return path;
}

/// The lateral extent, on the road, of the part of `box` from `behind_m` behind a driver at
/// `driver_station_m` travelling the way of `lane` to `reach_m` ahead of it; nullopt when
/// none of it is there.
std::optional<std::pair<double, double>> extentAhead(const world::Road& road,
                                                     const geometry::OrientedBox& box,
                                                     const world::Lane& lane,
                                                     double driver_station_m, double behind_m,
                                                     double reach_m) {
  const double sign = travelSign(lane.direction);
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -lowest;
  for (const Vec2& corner : box.corners()) {
    const auto at = road.locate(corner);
    const double ahead = sign * (at.station_m - driver_station_m);
    if (ahead < -behind_m || ahead > reach_m) continue;
    lowest = std::min(lowest, at.lateral_m);
    highest = std::max(highest, at.lateral_m);
  }
  if (lowest > highest) return std::nullopt;
  return std::make_pair(lowest, highest);
}

/// The line a driver of width `width_m` takes in `lane` past a car covering `extent`
/// (lateral): the lane's centre when the car leaves it kRoom_m clear of that line, else the
/// line nearest the centre that keeps kRoom_m from the car inside the lane and the shoulder
/// beside it, as drivers edge past a car waiting to pull out; nullopt when there is no such
/// line (it stops).
std::optional<double> lineAround(const world::Road& road, const world::Lane& lane, double width_m,
                                 const std::optional<std::pair<double, double>>& extent) {
  constexpr double kRoom_m = 0.3;
  const double half = 0.5 * width_m;
  if (!extent) return lane.offset;
  const auto [lowest, highest] = *extent;
  const auto clear = [&](double offset) {
    return offset - half >= highest + kRoom_m || offset + half <= lowest - kRoom_m;
  };
  if (clear(lane.offset)) return lane.offset;
  const double left = highest + kRoom_m + half;
  const double right = lowest - kRoom_m - half;
  const double left_bound =
      lane.leftEdge() >= road.carriagewayLeft() - 1e-6 ? road.edgeLeft() : lane.leftEdge();
  const double right_bound =
      lane.rightEdge() <= road.carriagewayRight() + 1e-6 ? road.edgeRight() : lane.rightEdge();
  std::optional<double> best;
  if (left <= left_bound - half) best = left;
  if (right >= right_bound + half &&
      (!best || std::abs(right - lane.offset) < std::abs(*best - lane.offset))) {
    best = right;
  }
  return best;
}

}  // namespace

std::vector<std::string> lanesUsedBy(const std::string& patch_xml, const PerceivedWorld& world) {
  tinyxml2::XMLDocument document;
  if (document.Parse(patch_xml.c_str()) != tinyxml2::XML_SUCCESS) return {};
  const nav::RoadPerception road(world.road, world.own_direction, world::VehicleParams{}, 0.0);
  std::set<std::string> lanes;
  const std::optional<nav::LaneInfo> own = road.currentLane(world.ego);
  std::vector<const tinyxml2::XMLElement*> stack{document.RootElement()};
  while (!stack.empty()) {
    const tinyxml2::XMLElement* element = stack.back();
    stack.pop_back();
    if (!element) continue;
    const std::string name = element->Name();
    if (name == "PassObstacle" || name == "ChangeLane") {
      const char* lane = element->Attribute("lane");
      const std::string requested = lane ? lane : (name == "PassObstacle" ? "overtaking" : "");
      if (const auto id = road.resolveLane(requested, world.ego)) lanes.insert(*id);
    }
    if (name == "SetLanePolicy") {
      const char* policy = element->Attribute("policy");
      if (policy && std::string(policy) == "allow_oncoming") {
        for (const world::Lane& lane : world.road.lanes()) {
          if (lane.direction != world.own_direction) lanes.insert(lane.id);
        }
      }
    }
    for (const auto* child = element->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      stack.push_back(child);
    }
  }
  if (own) lanes.erase(own->id);
  return {lanes.begin(), lanes.end()};
}

namespace detail {

void addUnseenTraffic(WorldCopy& copy, const PerceivedWorld& world,
                      const std::vector<std::string>& lanes, const CopySettings& settings,
                      std::mt19937_64& rng) {
  const double car_station = world.road.locate(geometry::position(world.ego)).station_m;
  const double own_sign = travelSign(world.own_direction);
  for (const std::string& lane_id : lanes) {
    const world::Lane* lane = world.road.findLane(lane_id);
    if (!lane) continue;
    const double distance =
        settings.sensor_range_m + uniform(rng, 0.0, settings.unseen_extra_distance_m);
    const double speed = uniform(rng, settings.min_unseen_speed_m_s, settings.max_unseen_speed_m_s);
    // Traffic of the other direction comes from ahead, traffic of ours from behind.
    const double side = lane->direction == world.own_direction ? -1.0 : 1.0;
    const double station = car_station + side * own_sign * distance;
    if (station < 0.0 || station > world.road.length()) continue;
    PerceivedObject car;
    car.label = "U" + std::to_string(copy.unseen.size() + 1);
    car.type = world::ObstacleType::car;
    car.position = world.road.laneCenterAt(*lane, station);
    car.heading_rad = world.road.locate(car.position).heading_rad;
    car.length_m = 4.5;
    car.width_m = 1.8;
    car.velocity = travelSign(lane->direction) * speed * geometry::headingVector(car.heading_rad);
    copy.unseen.push_back({copy.objects.size(), lane->id, speed, settings.unseen_reaction_s,
                           settings.unseen_decel_m_s2, settings.unseen_margin_m,
                           settings.unseen_sight_m});
    copy.objects.push_back(car);
  }
}

UnseenTraffic::UnseenTraffic(const world::Road& road, const WorldCopy& copy,
                             sim::Simulation& simulation, double time_limit_s)
    : road_(road), copy_(copy), simulation_(simulation), path_end_s_(time_limit_s + 1.0) {
  for (const UnseenVehicle& unseen : copy.unseen) {
    Driver driver;
    driver.vehicle = unseen;
    driver.lane = road.findLane(unseen.lane);
    driver.offset_m = driver.lane->offset;
    const Vec2 at = copy.objects[unseen.object_index].position;
    simulation.setObstaclePath(
        unseen.object_index,
        lanePath(road, *driver.lane, road.locate(at).station_m, unseen.speed_m_s, unseen.speed_m_s,
                 kDriverAccel_m_s2, 0.0, path_end_s_));
    drivers_.push_back(driver);
  }
}

void UnseenTraffic::react() {
  const double now = simulation_.time();
  const geometry::OrientedBox car = simulation_.vehicleFootprint();
  for (Driver& driver : drivers_) {
    const UnseenVehicle& rules = driver.vehicle;
    const std::size_t index = rules.object_index;
    const world::Obstacle& obstacle = simulation_.obstacles()[index];
    const Vec2 at = geometry::position(obstacle.poseAt(now));
    const Vec2 before = geometry::position(obstacle.poseAt(now - 0.25));
    const double speed = (at - before).norm() / 0.25;
    const double station = road_.locate(at).station_m;
    const double v = rules.speed_m_s;
    // A car coming head-on in its lane closes the gap from both sides: a driver reacts to it
    // as soon as it sees it, not at its own stopping distance.
    const double reach =
        std::max(rules.sight_m,
                 v * rules.reaction_s + v * v / (2.0 * rules.decel_m_s2) + rules.margin_m) +
        0.5 * copy_.objects[index].length_m;
    // Until its rear is past the car, with room to steer back into its lane.
    const double behind = 0.5 * copy_.objects[index].length_m + 5.0;
    const auto line = lineAround(road_, *driver.lane, copy_.objects[index].width_m,
                                 extentAhead(road_, car, *driver.lane, station, behind, reach));
    const bool in_the_way = !line || *line != driver.lane->offset;
    if (!in_the_way) driver.noticed_at_s.reset();
    if (in_the_way && !driver.noticed_at_s) driver.noticed_at_s = now;
    if (driver.noticed_at_s && now < *driver.noticed_at_s + rules.reaction_s) continue;
    const bool yield = !line;
    const double offset = line.value_or(driver.offset_m);
    if (yield == driver.yielding && offset == driver.offset_m) continue;
    driver.yielding = yield;
    driver.offset_m = offset;
    world::Lane path_line = *driver.lane;
    path_line.offset = offset;
    simulation_.setObstaclePath(
        index, lanePath(road_, path_line, station, speed, yield ? 0.0 : v,
                        yield ? rules.decel_m_s2 : kDriverAccel_m_s2, now, path_end_s_, at));
  }
}

}  // namespace detail
}  // namespace p2p::verify
