#include "prompts_to_pavement/eval/scene_generator.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "scene_builder.hpp"

namespace p2p::eval {

const std::vector<std::string>& sceneFamilies() {
  static const std::vector<std::string> families = {
      "static_blocker", "shoulder_parked",   "closure",       "oncoming",
      "pedestrian",     "slow_traffic",      "curve",         "three_lane",
      "closed",         "traffic_side",      "four_lane",     "multi_incident",
      "moving_blocker", "invading_oncoming", "cyclist_group", "end_on_vehicles",
      "sharp_bend",     "staggered_closure", "lane_width",    "angled_blocker"};
  return families;
}

namespace scenes {

/// A blocker in the car's lane (fully, or half on the shoulder) at 25–95 m.
SceneBuilder staticBlocker(Random& random) {
  const double lane_width = random.laneWidth(3.2, 3.75);
  const double station = kStartStation + random.uniform(25.0, 95.0);
  SceneBuilder scene(twoLaneRoad(straight(station + 130.0), lane_width, random.uniform(0.8, 1.5)),
                     "ego");
  const ObstacleType type = random.pick(
      std::vector<ObstacleType>({ObstacleType::fire_truck, ObstacleType::truck, ObstacleType::bus,
                                 ObstacleType::car, ObstacleType::barrier}));
  Size size = typicalSize(type, random);
  // Half on the shoulder: the obstacle's outer side reaches over the lane's right edge.
  const bool on_shoulder = random.chance(0.4);
  double lateral = scene.egoLane().offset + random.uniform(-0.3, 0.3);
  if (on_shoulder) lateral = scene.egoLane().rightEdge() + random.uniform(0.0, 0.4);
  double yaw = 0.0;
  if (type == ObstacleType::barrier) {
    // A barrier stands across the lane.
    size.length = random.uniform(2.5, 3.2);
    yaw = geometry::kPi / 2.0;
    std::swap(size.length, size.width);
    lateral = scene.egoLane().offset;
  }
  scene.place(type, size, station, lateral, yaw);
  scene.scenario().description =
      describe(scene, std::string(world::toString(type)) +
                          (on_shoulder ? " half on the shoulder" : " in the lane") + " at " +
                          std::to_string(static_cast<int>(station - kStartStation)) + " m");
  scene.finish(station + random.uniform(40.0, 80.0), 0.0);
  return scene;
}

/// A vehicle parked wholly on the shoulder: nothing to repair.
SceneBuilder shoulderParked(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double shoulder = random.uniform(2.2, 2.8);
  const double station = kStartStation + random.uniform(30.0, 90.0);
  SceneBuilder scene(twoLaneRoad(straight(station + 120.0), lane_width, shoulder), "ego");
  const ObstacleType type = random.pick(std::vector<ObstacleType>(
      {ObstacleType::car, ObstacleType::truck, ObstacleType::fire_truck}));
  Size size = typicalSize(type, random);
  size.width = std::min(size.width, shoulder - 0.3);
  scene.place(type, size, station, scene.egoLane().rightEdge() - 0.5 * size.width - 0.2);
  scene.scenario().description =
      describe(scene, std::string(world::toString(type)) + " parked on the shoulder");
  scene.finish(station + random.uniform(30.0, 70.0), 0.0);
  return scene;
}

/// A taper of 6–10 cones or barriers closing the car's lane over 15–30 m from `station`;
/// returns what it placed, in words.
std::string placeTaper(SceneBuilder& scene, double station, Random& random) {
  const ObstacleType type = random.chance(0.6) ? ObstacleType::cone : ObstacleType::barrier;
  const double taper = random.uniform(15.0, 30.0);
  const int count = random.integer(6, 10);
  const world::Lane& lane = scene.egoLane();
  for (int i = 0; i < count; ++i) {
    const double f = static_cast<double>(i) / (count - 1);
    // From the shoulder edge diagonally to the lane line, then along it.
    const double lateral = lane.rightEdge() + std::min(1.0, 1.6 * f) * (lane.width - 0.3);
    Size size = typicalSize(type, random);
    scene.place(type, size, station + f * taper, lateral,
                type == ObstacleType::barrier ? geometry::kPi / 4.0 : 0.0);
  }
  return std::to_string(count) + " " + world::toString(type) + "s closing the lane over " +
         std::to_string(static_cast<int>(taper)) + " m";
}

/// A taper of cones or barriers closing the lane over 15–30 m, or two blockers in a row.
SceneBuilder closure(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double station = kStartStation + random.uniform(35.0, 80.0);
  SceneBuilder scene(twoLaneRoad(straight(station + 150.0), lane_width, 1.0), "ego");
  std::string what;
  if (random.chance(0.5)) {
    what = placeTaper(scene, station, random);
  } else {
    const ObstacleType first = random.pick(kBlockers);
    const ObstacleType second = random.pick(kBlockers);
    const Size a = typicalSize(first, random);
    const Size b = typicalSize(second, random);
    const double gap = random.uniform(12.0, 35.0);
    scene.place(first, a, station, scene.egoLane().offset);
    scene.place(second, b, station + 0.5 * a.length + gap + 0.5 * b.length,
                scene.egoLane().offset + random.uniform(-0.3, 0.3));
    what = std::string(world::toString(first)) + " and " + world::toString(second) + " in a row, " +
           std::to_string(static_cast<int>(gap)) + " m apart";
  }
  scene.scenario().description = describe(scene, what);
  scene.finish(station + random.uniform(70.0, 110.0), 0.0);
  return scene;
}

/// A blocker with an oncoming car timed to reach it when the car does (± a few seconds).
SceneBuilder oncoming(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double station = kStartStation + random.uniform(35.0, 80.0);
  const double arrival = (station - kStartStation) / kCruiseSpeed + 4.0;
  const double meet = arrival + random.uniform(-4.0, 25.0);
  const double speed = random.uniform(6.0, 12.0);
  // The road reaches far enough for the car to drive in from beyond the sensors' range and
  // be level with the blocker exactly at `meet`.
  const double start = station + speed * meet;
  SceneBuilder scene(twoLaneRoad(straight(start + 20.0), lane_width, 1.0), "ego");
  const ObstacleType type = random.pick(kBlockers);
  const Size size = typicalSize(type, random);
  scene.place(type, size, station, scene.egoLane().offset);
  const world::Lane& lane = *scene.road().findLane("oncoming");
  scene.drive(ObstacleType::car, typicalSize(ObstacleType::car, random), lane, start, speed);
  std::ostringstream what;
  what << std::fixed << std::setprecision(0) << world::toString(type) << " in the lane at "
       << station - kStartStation << " m; an oncoming car at " << speed
       << " m/s reaches it at t=" << meet << " s";
  scene.scenario().description = describe(scene, what.str());
  scene.finish(station + random.uniform(50.0, 90.0), 20.0);
  return scene;
}

/// A pedestrian standing in the lane who walks off after a while.
SceneBuilder pedestrian(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double station = kStartStation + random.uniform(30.0, 80.0);
  SceneBuilder scene(twoLaneRoad(straight(station + 120.0), lane_width, 1.0), "ego");
  const double arrival = (station - kStartStation) / kCruiseSpeed + 4.0;
  // Early leavers are gone before the baseline gives up; late ones outlast it.
  const double leave = random.chance(0.4) ? arrival + random.uniform(-3.0, 5.0)
                                          : arrival + random.uniform(45.0, 70.0);
  scene.pedestrianLeaving(typicalSize(ObstacleType::pedestrian, random), station,
                          scene.egoLane().offset + random.uniform(-0.4, 0.4), leave);
  std::ostringstream what;
  what << std::fixed << std::setprecision(0) << "a pedestrian standing in the lane at "
       << station - kStartStation << " m leaves at t=" << leave << " s";
  scene.scenario().description = describe(scene, what.str());
  scene.finish(station + random.uniform(40.0, 70.0), leave);
  return scene;
}

/// A cyclist or a car ahead in the lane that drives on.
SceneBuilder slowTraffic(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  SceneBuilder scene(twoLaneRoad(straight(400.0), lane_width, 1.0), "ego");
  const bool cyclist = random.chance(0.5);
  const ObstacleType type = cyclist ? ObstacleType::cyclist : ObstacleType::car;
  const double station = kStartStation + random.uniform(15.0, 40.0);
  const double speed = cyclist ? random.uniform(3.0, 5.0) : random.uniform(5.0, 9.0);
  scene.drive(type, typicalSize(type, random), scene.egoLane(), station, speed,
              cyclist ? 0.0 : random.uniform(0.0, 10.0));
  std::ostringstream what;
  what << std::fixed << std::setprecision(1) << (cyclist ? "a cyclist" : "a car") << " ahead at "
       << station - kStartStation << " m driving on at " << speed << " m/s";
  scene.scenario().description = describe(scene, what.str());
  const double goal = kStartStation + random.uniform(90.0, 130.0);
  scene.finish(goal, (goal - kStartStation) / speed);
  return scene;
}

/// A bend of 10–45° (or an S-curve), with a blocker on the curve or none.
SceneBuilder curve(Random& random) {
  const double lane_width = random.laneWidth(3.4, 3.75);
  const double bend =
      geometry::kPi / 180.0 * random.uniform(10.0, 45.0) * (random.chance(0.5) ? 1.0 : -1.0);
  const bool s_curve = random.chance(0.35);
  const double radius = random.uniform(60.0, 110.0);
  std::vector<double> bends = {bend};
  if (s_curve) bends.push_back(-bend);
  const double bend_start = random.uniform(25.0, 50.0);
  const double arcs = radius * std::abs(bend) * static_cast<double>(bends.size());
  SceneBuilder scene(
      twoLaneRoad(bendingCenterline(bend_start + arcs + 120.0, bend_start, bends, radius),
                  lane_width, 1.0),
      "ego");
  const bool blocked = random.chance(0.6);
  std::ostringstream what;
  what << std::fixed << std::setprecision(0) << (s_curve ? "an S-curve of ±" : "a bend of ")
       << std::abs(bend) * 180.0 / geometry::kPi << "° (radius " << radius << " m)";
  double goal = bend_start + arcs + random.uniform(30.0, 70.0);
  if (blocked) {
    const ObstacleType type = random.pick(kBlockers);
    const double station = bend_start + random.uniform(0.3, 0.9) * arcs;
    scene.place(type, typicalSize(type, random), station, scene.egoLane().offset);
    what << " with a " << world::toString(type) << " on it";
    goal = std::max(goal, station + 45.0);
  }
  scene.scenario().description = describe(scene, what.str());
  scene.finish(goal, 0.0);
  return scene;
}

/// Two lanes of the car's direction and one oncoming; one or both of its lanes blocked.
SceneBuilder threeLane(Random& random) {
  const double w = random.laneWidth(3.3, 3.6);
  const double station = kStartStation + random.uniform(35.0, 80.0);
  world::Road road(straight(station + 130.0),
                   {{"right", -1.5 * w, w, world::LaneDirection::forward},
                    {"left", -0.5 * w, w, world::LaneDirection::forward},
                    {"oncoming", 0.5 * w, w, world::LaneDirection::backward}},
                   1.0);
  SceneBuilder scene(road, "right");
  const ObstacleType type = random.pick(kBlockers);
  scene.place(type, typicalSize(type, random), station, -1.5 * w);
  std::string what = std::string(world::toString(type)) + " in the right lane";
  if (random.chance(0.5)) {
    const ObstacleType other = random.pick(kBlockers);
    scene.place(other, typicalSize(other, random), station + random.uniform(-3.0, 3.0), -0.5 * w);
    what += " and a " + std::string(world::toString(other)) + " beside it in the left lane";
  }
  scene.scenario().description = describe(scene, what);
  scene.finish(station + random.uniform(45.0, 80.0), 0.0);
  return scene;
}

/// Barriers across every lane and both shoulders.
SceneBuilder closed(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double station = kStartStation + random.uniform(35.0, 90.0);
  SceneBuilder scene(twoLaneRoad(straight(station + 80.0), lane_width, 1.0), "ego");
  const double from = scene.road().edgeRight();
  const double to = scene.road().edgeLeft();
  const int count = static_cast<int>(std::ceil((to - from) / 2.5));
  for (int i = 0; i < count; ++i) {
    Size size = typicalSize(ObstacleType::barrier, random);
    size.length = 0.5;
    size.width = (to - from) / count + 0.1;
    scene.place(ObstacleType::barrier, size, station + random.uniform(-0.2, 0.2),
                from + (i + 0.5) * (to - from) / count);
  }
  scene.scenario().description =
      describe(scene, std::to_string(count) + " barriers closing the whole road");
  scene.finish(station + random.uniform(20.0, 40.0), 0.0);
  return scene;
}

/// One route of 400 m or more with 2 to 4 incidents 90–140 m apart: blockers of every kind
/// in the car's lane, the last possibly a taper closing it.
SceneBuilder multiIncident(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const int incidents = random.integer(2, 4);
  std::vector<double> stations = {kStartStation + random.uniform(35.0, 70.0)};
  while (static_cast<int>(stations.size()) < incidents) {
    stations.push_back(stations.back() + random.uniform(90.0, 140.0));
  }
  const double goal = std::max(400.0, stations.back() + random.uniform(50.0, 90.0));
  SceneBuilder scene(twoLaneRoad(straight(goal + 60.0), lane_width, 1.0), "ego");
  std::string what;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    if (!what.empty()) what += ", ";
    if (i + 1 == stations.size() && random.chance(0.3)) {
      what += placeTaper(scene, stations[i], random);
    } else {
      const ObstacleType type = random.pick(kBlockers);
      scene.place(type, typicalSize(type, random), stations[i],
                  scene.egoLane().offset + random.uniform(-0.3, 0.3));
      what += world::toString(type);
    }
    what += " at " + std::to_string(static_cast<int>(stations[i] - kStartStation)) + " m";
  }
  scene.scenario().description =
      describe(scene, std::to_string(incidents) + " incidents on one route: " + what);
  // Each incident costs the baseline's wait before its failure and the repair's pass.
  scene.finish(goal, 50.0 * incidents);
  return scene;
}

/// A vehicle in the car's lane that drives off at a random time (before the car reaches it,
/// or after the baseline has given up in front of it, while the car may be passing it), or
/// one driving ahead that breaks down and stands for good. One that drives off turns off the
/// road after a while. The baseline passes when the
/// vehicle is off before the car has waited long; the agents pass it or fall back behind it
/// and follow it.
SceneBuilder movingBlocker(Random& random) {
  constexpr double kPullAway_m_s2 = 1.5;
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double shoulder = random.uniform(0.8, 1.5);
  SceneBuilder scene(twoLaneRoad(straight(400.0), lane_width, shoulder), "ego");
  const ObstacleType type = random.pick(kBlockers);
  const Size size = typicalSize(type, random);
  const world::Lane& lane = scene.egoLane();
  std::ostringstream what;
  what << std::fixed << std::setprecision(1);
  double goal = 0.0;
  double extra_time = 0.0;
  if (random.chance(0.7)) {
    const double station = kStartStation + random.uniform(35.0, 80.0);
    const double speed = random.uniform(3.0, 8.0);
    const double arrival = (station - kStartStation) / kCruiseSpeed;
    // The baseline stands about 25 s in front of a blockage before its recoveries give up;
    // a vehicle that leaves within that window makes its outcome a matter of timing.
    const double baseline_gives_up = arrival + 28.0;
    const double off = random.chance(0.25) ? random.uniform(0.0, std::max(0.0, arrival - 2.0))
                                           : baseline_gives_up + random.uniform(2.0, 30.0);
    // It drives on for a while, then turns off the road to the right (into a driveway): a
    // vehicle that drove on behind a car stopped at its goal would run into it, as no road
    // user here brakes for the car.
    const double turn_off = station + random.uniform(30.0, 70.0);
    // It pulls away as a driver does, so that a car just returning ahead of it is not run
    // into by a vehicle at full speed within a second.
    scene.drive(type, size, lane, station, speed, off, turn_off, kPullAway_m_s2);
    std::vector<world::TimedWaypoint>& path = scene.scenario().obstacles.back().path;
    const Vec2 driveway = scene.road().centerline().offsetPoint(
        turn_off + 15.0, scene.road().edgeRight() - 0.5 * size.width - 3.0);
    const Vec2 from(path.back().x, path.back().y);
    path.push_back({driveway.x(), driveway.y(), path.back().t + (driveway - from).norm() / speed});
    scene.standsFor(station, lane.offset, size, off);
    goal = station + random.uniform(50.0, 110.0);
    extra_time = off + (goal - station) / speed;
    what << "a " << world::toString(type) << " standing in the lane at " << station - kStartStation
         << " m drives off at " << speed << " m/s at t=" << off << " s and turns off the road "
         << turn_off - station << " m on";
  } else {
    const double station = kStartStation + random.uniform(20.0, 40.0);
    const double speed = random.uniform(4.0, 7.0);
    const double stop = station + random.uniform(40.0, 90.0);
    scene.drive(type, size, lane, station, speed, 0.0, stop);
    scene.standsFor(stop, lane.offset, size);
    goal = stop + random.uniform(50.0, 90.0);
    what << "a " << world::toString(type) << " ahead at " << station - kStartStation
         << " m driving at " << speed << " m/s breaks down at " << stop - kStartStation << " m";
  }
  scene.scenario().description = describe(scene, what.str());
  scene.finish(goal, extra_time);
  return scene;
}

}  // namespace scenes

namespace {

using scenes::Random;
using scenes::SceneBuilder;

using Family = SceneBuilder (*)(Random&);

Family familyBuilder(const std::string& name) {
  static const std::vector<std::pair<std::string, Family>> kFamilies = {
      {"static_blocker", scenes::staticBlocker},
      {"shoulder_parked", scenes::shoulderParked},
      {"closure", scenes::closure},
      {"oncoming", scenes::oncoming},
      {"pedestrian", scenes::pedestrian},
      {"slow_traffic", scenes::slowTraffic},
      {"curve", scenes::curve},
      {"three_lane", scenes::threeLane},
      {"closed", scenes::closed},
      {"traffic_side", scenes::trafficSide},
      {"four_lane", scenes::fourLane},
      {"multi_incident", scenes::multiIncident},
      {"moving_blocker", scenes::movingBlocker},
      {"invading_oncoming", scenes::invadingOncoming},
      {"cyclist_group", scenes::cyclistGroup},
      {"end_on_vehicles", scenes::endOnVehicles},
      {"sharp_bend", scenes::sharpBend},
      {"staggered_closure", scenes::staggeredClosure},
      {"lane_width", scenes::laneWidth},
      {"angled_blocker", scenes::angledBlocker}};
  for (const auto& [known, builder] : kFamilies) {
    if (known == name) return builder;
  }
  return nullptr;
}

/// The families of a `--family` value: one name or a comma-separated list; all of them
/// when empty.
world::Result<std::vector<std::string>> familiesOf(const std::string& list) {
  if (list.empty()) return sceneFamilies();
  std::vector<std::string> families;
  std::stringstream items(list);
  std::string name;
  while (std::getline(items, name, ',')) {
    if (!familyBuilder(name)) {
      std::string names;
      for (const auto& known : sceneFamilies()) names += (names.empty() ? "" : ", ") + known;
      return world::Error{"unknown scene family '" + name + "' (expected one of: " + names + ")"};
    }
    families.push_back(name);
  }
  if (families.empty() || list.back() == ',') {
    return world::Error{
        "--family: expected a family name or a comma-separated list of them, got '" + list + "'"};
  }
  return families;
}

std::uint64_t sceneSeed(std::uint64_t seed, int index, const std::string& family) {
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over the family name
  for (const char c : family) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  Random mix(seed ^ (hash + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(index + 1)));
  return mix.next();
}

}  // namespace

world::Result<std::vector<world::Scenario>> generateScenes(int count, std::uint64_t seed,
                                                           const std::string& family) {
  if (count < 1) return world::Error{"--generate: expected a scene count of at least 1"};
  const auto families = familiesOf(family);
  if (!families.ok()) return world::Error{families.error()};
  std::vector<world::Scenario> scenes;
  for (int i = 0; i < count; ++i) {
    const std::string& name = families.value()[static_cast<std::size_t>(i) % families->size()];
    Random random(sceneSeed(seed, i, name));
    SceneBuilder scene = familyBuilder(name)(random);
    world::Scenario& scenario = scene.scenario();
    std::ostringstream id;
    id << "gen_s" << seed << '_' << std::setw(4) << std::setfill('0') << i << '_' << name;
    scenario.name = id.str();
    scenario.family = name;
    scenario.source = scenario.name + ".yaml";
    scenes.push_back(scenario);
  }
  return scenes;
}

}  // namespace p2p::eval
