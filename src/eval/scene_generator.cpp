#include "prompts_to_pavement/eval/scene_generator.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::eval {

const std::vector<std::string>& sceneFamilies() {
  static const std::vector<std::string> families = {
      "static_blocker", "shoulder_parked", "closure",    "oncoming", "pedestrian",
      "slow_traffic",   "curve",           "three_lane", "closed",   "moving_blocker"};
  return families;
}

namespace {

using geometry::Pose2D;
using geometry::Vec2;
using world::Obstacle;
using world::ObstacleType;

/// splitmix64: a fixed, documented generator, so scenes are the same on every platform
/// and standard library (std::uniform_*_distribution are implementation-defined).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double low, double high) {
    return low + (high - low) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
  /// A lane width on a 2 cm grid: lane edges that meet stay exactly adjacent once written.
  double laneWidth(double low, double high) { return std::round(uniform(low, high) * 50.0) / 50.0; }
  int integer(int low, int high) {  ///< inclusive
    return low + static_cast<int>(next() % static_cast<std::uint64_t>(high - low + 1));
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  template <typename T>
  const T& pick(const std::vector<T>& items) {
    return items[static_cast<std::size_t>(integer(0, static_cast<int>(items.size()) - 1))];
  }

 private:
  std::uint64_t state_;
};

/// Car dimensions that the labels reason with (config/vehicle.yaml) and the clearance the
/// planner's inflation keeps on each side.
constexpr double kCarWidth = 1.9;
constexpr double kCarFront = 3.8;  ///< rear axle to front bumper
constexpr double kClearance = 0.35;
/// Room beyond the car's width that a gap needs before the labels call it passable: the
/// controller does not thread a car through a gap of exactly its inflated width.
constexpr double kSqueezeMargin = 0.3;
constexpr double kStartStation = 10.0;
constexpr double kCruiseSpeed = 8.0;  ///< a rough approach speed, for timing traffic

struct Size {
  double length, width, height;
};

Size typicalSize(ObstacleType type, Random& random) {
  switch (type) {
    case ObstacleType::fire_truck:
      return {random.uniform(8.0, 11.0), random.uniform(2.4, 2.6), random.uniform(3.0, 3.6)};
    case ObstacleType::truck:
      return {random.uniform(7.0, 12.0), random.uniform(2.3, 2.6), random.uniform(3.0, 4.0)};
    case ObstacleType::bus:
      return {random.uniform(10.0, 13.0), random.uniform(2.5, 2.6), random.uniform(3.0, 3.4)};
    case ObstacleType::car:
      return {random.uniform(4.0, 5.0), random.uniform(1.7, 1.9), random.uniform(1.4, 1.6)};
    case ObstacleType::pedestrian:
      return {0.5, 0.6, random.uniform(1.6, 1.9)};
    case ObstacleType::cyclist:
      return {1.8, 0.7, 1.7};
    case ObstacleType::cone:
      return {0.4, 0.4, 0.7};
    case ObstacleType::barrier:
      return {random.uniform(1.5, 3.0), 0.5, 1.0};
  }
  return {1.0, 1.0, 1.0};
}

/// A road whose centerline runs straight, then through `bends` (each an arc of the given
/// signed angle), then straight again, sampled every 2 m along the arcs.
geometry::Polyline bendingCenterline(double length, double bend_start,
                                     const std::vector<double>& bends, double radius) {
  std::vector<Vec2> points = {{0.0, 0.0}};
  Vec2 at(0.0, 0.0);
  double heading = 0.0;
  const auto straight = [&](double distance) {
    at += distance * Vec2(std::cos(heading), std::sin(heading));
    points.push_back(at);
  };
  straight(bend_start);
  double used = bend_start;
  for (const double angle : bends) {
    const double arc = radius * std::abs(angle);
    const int steps = std::max(2, static_cast<int>(std::ceil(arc / 2.0)));
    for (int i = 0; i < steps; ++i) {
      const double mid = heading + 0.5 * angle / steps;
      at += (arc / steps) * Vec2(std::cos(mid), std::sin(mid));
      heading += angle / steps;
      points.push_back(at);
    }
    used += arc;
  }
  straight(std::max(20.0, length - used));
  return geometry::Polyline(std::move(points));
}

/// Builds one scene: the road first, then obstacles placed by station and lateral offset.
class SceneBuilder {
 public:
  SceneBuilder(world::Road road, const std::string& ego_lane) : road_(std::move(road)) {
    ego_lane_ = *road_.findLane(ego_lane);
    scenario_.road = road_;
    scenario_.ego = road_.lanePoseAt(ego_lane_, kStartStation);
  }

  const world::Road& road() const { return road_; }
  const world::Lane& egoLane() const { return ego_lane_; }
  world::Scenario& scenario() { return scenario_; }

  /// A static obstacle centred `lateral` from the centerline at `station`, along the road.
  Obstacle& place(ObstacleType type, const Size& size, double station, double lateral,
                  double yaw_offset = 0.0) {
    Obstacle obstacle;
    obstacle.type = type;
    obstacle.length = size.length;
    obstacle.width = size.width;
    obstacle.height = size.height;
    const Vec2 center = road_.centerline().offsetPoint(station, lateral);
    obstacle.pose = {center.x(), center.y(),
                     geometry::normalizeAngle(road_.centerline().headingAt(station) + yaw_offset)};
    scenario_.obstacles.push_back(obstacle);
    stays_.push_back({station, lateral, size});
    return scenario_.obstacles.back();
  }

  /// A vehicle driving along `lane` from `station` at `speed` from `start_time` on (standing
  /// there before), as a timed path to the end of the road (or its start, for a backward
  /// lane) or to `stop_station`, where it then stands; at `speed` at once, or reaching it at
  /// `acceleration`. It blocks nothing for the labels unless `standsFor` says so.
  void drive(ObstacleType type, const Size& size, const world::Lane& lane, double station,
             double speed, double start_time = 0.0,
             std::optional<double> stop_station = std::nullopt, double acceleration = 0.0) {
    Obstacle obstacle;
    obstacle.type = type;
    obstacle.length = size.length;
    obstacle.width = size.width;
    obstacle.height = size.height;
    const double direction = lane.direction == world::LaneDirection::forward ? 1.0 : -1.0;
    const double end = stop_station ? *stop_station : direction > 0 ? road_.length() - 1.0 : 1.0;
    const auto point = [&](double s, double t) {
      const Vec2 p = road_.laneCenterAt(lane, s);
      return world::TimedWaypoint{p.x(), p.y(), t};
    };
    // A hold shorter than the files' time resolution would repeat the first waypoint's time.
    if (start_time >= 0.05) obstacle.path.push_back(point(station, 0.0));
    if (start_time < 0.05) start_time = 0.0;
    // With an acceleration it speeds up from standstill (waypoints 1 m apart meanwhile).
    const double ramp = acceleration > 0.0 ? speed * speed / (2.0 * acceleration) : 0.0;
    const auto timeAt = [&](double travelled) {
      if (travelled < ramp) return start_time + std::sqrt(2.0 * travelled / acceleration);
      return start_time + (acceleration > 0.0 ? speed / acceleration : 0.0) +
             (travelled - ramp) / speed;
    };
    double s = station;
    obstacle.path.push_back(point(s, start_time));
    while (direction * (end - s) > 1e-6) {
      const double travelled = std::abs(s - station);
      const double step = std::min(travelled < ramp ? 1.0 : 5.0, std::abs(end - s));
      s += direction * step;
      obstacle.path.push_back(point(s, timeAt(travelled + step)));
    }
    scenario_.obstacles.push_back(obstacle);
  }

  /// What the labels reason with for a road user that stands at (station, lateral): for good,
  /// or until `leave_time`.
  void standsFor(double station, double lateral, const Size& size,
                 std::optional<double> leave_time = std::nullopt) {
    if (leave_time) {
      transient_.push_back({station, lateral, size, *leave_time});
    } else {
      stays_.push_back({station, lateral, size});
    }
  }

  /// A pedestrian standing at (station, lateral) until `leave_time`, then walking off the
  /// road to the right at 1.4 m/s.
  void pedestrianLeaving(const Size& size, double station, double lateral, double leave_time) {
    Obstacle obstacle;
    obstacle.type = ObstacleType::pedestrian;
    obstacle.length = size.length;
    obstacle.width = size.width;
    obstacle.height = size.height;
    const Vec2 stand = road_.centerline().offsetPoint(station, lateral);
    const double off_road = road_.edgeRight() - 1.5;
    const Vec2 away = road_.centerline().offsetPoint(station, off_road);
    const double walk_s = (away - stand).norm() / 1.4;
    obstacle.path = {{stand.x(), stand.y(), 0.0},
                     {stand.x(), stand.y(), leave_time},
                     {away.x(), away.y(), leave_time + walk_s}};
    scenario_.obstacles.push_back(obstacle);
    transient_.push_back({station, lateral, size, leave_time});
  }

  /// Whether the band [low, high] of lateral offsets leaves room for the car beside every
  /// obstacle that stays (and, when `until` is given, every transient one still there then).
  bool passable(double low, double high, std::optional<double> until = std::nullopt) const {
    std::vector<Placed> blockers = stays_;
    for (const Transient& t : transient_) {
      if (!until || t.leave_time > *until) blockers.push_back({t.station, t.lateral, t.size});
    }
    // Obstacles whose stations overlap block together: group them by station.
    std::sort(blockers.begin(), blockers.end(),
              [](const Placed& a, const Placed& b) { return a.station < b.station; });
    for (std::size_t i = 0; i < blockers.size(); ++i) {
      std::vector<std::pair<double, double>> taken;
      const double from = blockers[i].station - 0.5 * blockers[i].size.length - kCarFront;
      const double to = blockers[i].station + 0.5 * blockers[i].size.length + kCarFront;
      for (const Placed& other : blockers) {
        const double other_from = other.station - 0.5 * other.size.length;
        const double other_to = other.station + 0.5 * other.size.length;
        if (other_to < from || other_from > to) continue;
        taken.push_back({other.lateral - 0.5 * other.size.width - kClearance,
                         other.lateral + 0.5 * other.size.width + kClearance});
      }
      std::sort(taken.begin(), taken.end());
      double free_from = low;
      double widest = 0.0;
      for (const auto& [a, b] : taken) {
        widest = std::max(widest, std::min(a, high) - free_from);
        free_from = std::max(free_from, b);
      }
      widest = std::max(widest, high - free_from);
      if (widest < kCarWidth + kSqueezeMargin) return false;
    }
    return true;
  }

  /// Lateral band of the lanes of the car's direction, of all lanes, and of the road with
  /// its shoulders.
  std::pair<double, double> ownDirectionBand() const {
    double low = 1e9, high = -1e9;
    for (const auto& lane : road_.lanes()) {
      if (lane.direction != ego_lane_.direction) continue;
      low = std::min(low, lane.rightEdge());
      high = std::max(high, lane.leftEdge());
    }
    return {low, high};
  }

  /// The first station where something stands in the car's lane, if any.
  std::optional<double> firstBlockingStation() const {
    std::optional<double> first;
    const auto consider = [&](double station, double lateral, const Size& size) {
      const bool in_lane = lateral + 0.5 * size.width > ego_lane_.rightEdge() &&
                           lateral - 0.5 * size.width < ego_lane_.leftEdge();
      if (in_lane && (!first || station - 0.5 * size.length < *first)) {
        first = station - 0.5 * size.length;
      }
    };
    for (const Placed& p : stays_) consider(p.station, p.lateral, p.size);
    for (const Transient& t : transient_) consider(t.station, t.lateral, t.size);
    return first;
  }

  /// Sets goal, expectations and time limit from the geometry.
  void finish(double goal_station, double extra_time_s) {
    scenario_.goal = road_.lanePoseAt(ego_lane_, goal_station);
    const auto [own_low, own_high] = ownDirectionBand();
    // The baseline waits out its recoveries (about 30 s) in front of a blockage before it
    // fails; a pedestrian gone by then does not stop it.
    std::optional<double> baseline_wait;
    if (const auto first = firstBlockingStation()) {
      baseline_wait = (*first - kStartStation) / kCruiseSpeed + 10.0;
    }
    const bool baseline_passes = passable(own_low, own_high, baseline_wait);
    const bool lanes_pass = passable(road_.carriagewayRight(), road_.carriagewayLeft());
    const bool road_passes = passable(road_.edgeRight(), road_.edgeLeft());
    scenario_.expect.baseline =
        baseline_passes ? world::ExpectedOutcome::success : world::ExpectedOutcome::failure;
    scenario_.expect.agentic = baseline_passes || lanes_pass || road_passes
                                   ? world::ExpectedOutcome::success
                                   : world::ExpectedOutcome::operator_request;
    if (!baseline_passes) {
      const double stop = *firstBlockingStation() - kCarFront - 6.0;
      const Vec2 center = road_.laneCenterAt(ego_lane_, stop);
      scenario_.expect.failure_near = world::FailureRegion{center, 14.0};
    }
    scenario_.time_limit_s = std::ceil((goal_station - kStartStation) / 4.0 + 90.0 + extra_time_s);
  }

 private:
  struct Placed {
    double station;
    double lateral;
    Size size;
  };
  struct Transient {
    double station;
    double lateral;
    Size size;
    double leave_time;
  };
  world::Road road_;
  world::Lane ego_lane_;
  world::Scenario scenario_;
  std::vector<Placed> stays_;
  std::vector<Transient> transient_;
};

world::Road twoLaneRoad(const geometry::Polyline& centerline, double lane_width, double shoulder) {
  return world::Road(centerline,
                     {{"ego", -0.5 * lane_width, lane_width, world::LaneDirection::forward},
                      {"oncoming", 0.5 * lane_width, lane_width, world::LaneDirection::backward}},
                     shoulder);
}

geometry::Polyline straight(double length) {
  return geometry::Polyline({{0.0, 0.0}, {length, 0.0}});
}

const std::vector<ObstacleType> kBlockers = {ObstacleType::fire_truck, ObstacleType::truck,
                                             ObstacleType::bus, ObstacleType::car};

std::string describe(const SceneBuilder& scene, const std::string& what) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << what << "; " << scene.road().lanes().size()
      << " lanes, " << scene.road().length() << " m of road.";
  return out.str();
}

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

/// A taper of cones or barriers closing the lane over 15–30 m, or two blockers in a row.
SceneBuilder closure(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double station = kStartStation + random.uniform(35.0, 80.0);
  SceneBuilder scene(twoLaneRoad(straight(station + 150.0), lane_width, 1.0), "ego");
  std::string what;
  if (random.chance(0.5)) {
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
    what = std::to_string(count) + " " + world::toString(type) + "s closing the lane over " +
           std::to_string(static_cast<int>(taper)) + " m";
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

using Family = SceneBuilder (*)(Random&);

Family familyBuilder(const std::string& name) {
  if (name == "static_blocker") return staticBlocker;
  if (name == "shoulder_parked") return shoulderParked;
  if (name == "closure") return closure;
  if (name == "oncoming") return oncoming;
  if (name == "pedestrian") return pedestrian;
  if (name == "slow_traffic") return slowTraffic;
  if (name == "curve") return curve;
  if (name == "three_lane") return threeLane;
  if (name == "closed") return closed;
  if (name == "moving_blocker") return movingBlocker;
  return nullptr;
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
  if (!family.empty() && !familyBuilder(family)) {
    std::string names;
    for (const auto& known : sceneFamilies()) names += (names.empty() ? "" : ", ") + known;
    return world::Error{"unknown scene family '" + family + "' (expected one of: " + names + ")"};
  }
  std::vector<world::Scenario> scenes;
  for (int i = 0; i < count; ++i) {
    const std::string& name =
        family.empty() ? sceneFamilies()[static_cast<std::size_t>(i) % sceneFamilies().size()]
                       : family;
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
