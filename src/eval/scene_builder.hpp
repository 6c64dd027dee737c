#pragma once

// The pieces of the generated scene families (p2p_eval --generate): a fixed random generator,
// typical obstacle sizes, roads, the SceneBuilder that labels a scene from its geometry, and
// the family builders.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::eval::scenes {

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

Size typicalSize(ObstacleType type, Random& random);

/// A road whose centerline runs straight, then through `bends` (each an arc of the given
/// signed angle), then straight again, sampled every 2 m along the arcs.
geometry::Polyline bendingCenterline(double length, double bend_start,
                                     const std::vector<double>& bends, double radius);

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

  /// A static obstacle as `place` puts it, turned `yaw_offset` from the road (at most a
  /// quarter turn): the labels reason with the road-aligned box around it.
  Obstacle& placeTurned(ObstacleType type, const Size& size, double station, double lateral,
                        double yaw_offset) {
    Obstacle& obstacle = place(type, size, station, lateral, yaw_offset);
    const double c = std::abs(std::cos(yaw_offset));
    const double s = std::abs(std::sin(yaw_offset));
    stays_.back().size = {size.length * c + size.width * s, size.length * s + size.width * c,
                          size.height};
    return obstacle;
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

/// Two lanes, ours ("ego", forward) right of the centerline and the oncoming one left of it.
world::Road twoLaneRoad(const geometry::Polyline& centerline, double lane_width, double shoulder);
geometry::Polyline straight(double length);
/// The vehicles that block a lane in the families.
extern const std::vector<ObstacleType> kBlockers;
/// `what`, then the road's lane count and length.
std::string describe(const SceneBuilder& scene, const std::string& what);

/// A taper of 6–10 cones or barriers closing the car's lane over 15–30 m from `station`;
/// returns what it placed, in words.
std::string placeTaper(SceneBuilder& scene, double station, Random& random);

/// The family builders (scene_generator.hpp says what each family holds).
SceneBuilder staticBlocker(Random& random);
SceneBuilder shoulderParked(Random& random);
SceneBuilder closure(Random& random);
SceneBuilder oncoming(Random& random);
SceneBuilder pedestrian(Random& random);
SceneBuilder slowTraffic(Random& random);
SceneBuilder curve(Random& random);
SceneBuilder threeLane(Random& random);
SceneBuilder closed(Random& random);
SceneBuilder trafficSide(Random& random);
SceneBuilder fourLane(Random& random);
SceneBuilder invadingOncoming(Random& random);
SceneBuilder cyclistGroup(Random& random);
SceneBuilder endOnVehicles(Random& random);
SceneBuilder sharpBend(Random& random);
SceneBuilder staggeredClosure(Random& random);
SceneBuilder laneWidth(Random& random);
SceneBuilder angledBlocker(Random& random);

}  // namespace p2p::eval::scenes
