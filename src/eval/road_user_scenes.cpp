// The scene families of road users that misbehave or are hard to see: oncoming cars that cut
// into our lane on a bend, groups of slow cyclists in our lane, and vehicles standing in our
// lane seen end-on.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "scene_builder.hpp"

namespace p2p::eval::scenes {
namespace {

constexpr double kDegree = geometry::kPi / 180.0;

/// An oncoming car driving along `lane` (a lane of the other direction) from `station` down to
/// the road's start at `speed`, whose near edge reaches `cut` metres over the centre line into
/// our lane between `cut_from` and `cut_to`, easing in and out over 12 m before and after.
void invadingCar(SceneBuilder& scene, const Size& size, const world::Lane& lane, double station,
                 double speed, double cut, double cut_from, double cut_to) {
  constexpr double kEase_m = 12.0;
  const double cutting = -cut + 0.5 * size.width;
  const auto lateral = [&](double s) {
    double share = 1.0;
    if (s < cut_from) share = std::max(0.0, 1.0 - (cut_from - s) / kEase_m);
    if (s > cut_to) share = std::max(0.0, 1.0 - (s - cut_to) / kEase_m);
    share = 0.5 - 0.5 * std::cos(geometry::kPi * share);
    return lane.offset + share * (cutting - lane.offset);
  };
  Obstacle obstacle;
  obstacle.type = ObstacleType::car;
  obstacle.length = size.length;
  obstacle.width = size.width;
  obstacle.height = size.height;
  double t = 0.0;
  for (double s = station; s > 1.0; s -= 2.0, t += 2.0 / speed) {
    const Vec2 at = scene.road().centerline().offsetPoint(s, lateral(s));
    obstacle.path.push_back({at.x(), at.y(), t});
  }
  scene.scenario().obstacles.push_back(obstacle);
}

/// Roughly when the car, from standstill at the start, reaches `station` at the cruise speed.
double arrivalAt(double station) {
  return (station - kStartStation) / kCruiseSpeed + 2.0;
}

}  // namespace

/// A right bend of 25–40° (our lane on its inside) where one or two oncoming cars cut
/// 0.5–0.8 m into our lane, timed to meet the car on the bend. Nothing stands: both modes
/// reach the goal, by keeping to the right of our lane (and the shoulder) where the cut leaves
/// room beside the car, or by stopping short of it where it does not.
SceneBuilder invadingOncoming(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double shoulder = random.uniform(0.8, 1.5);
  const double bend = -random.uniform(25.0, 40.0) * kDegree;
  const double radius = random.uniform(45.0, 80.0);
  const double bend_start = random.uniform(30.0, 50.0);
  const double arc = radius * std::abs(bend);
  SceneBuilder scene(
      twoLaneRoad(bendingCenterline(bend_start + arc + 120.0, bend_start, {bend}, radius),
                  lane_width, shoulder),
      "ego");
  const world::Lane& oncoming = *scene.road().findLane("oncoming");
  const int cars = random.chance(0.35) ? 2 : 1;
  const double middle = bend_start + 0.5 * arc;
  double meet = arrivalAt(middle) + random.uniform(-2.0, 1.5);
  std::ostringstream what;
  what << std::fixed << std::setprecision(1) << "a right bend of " << std::abs(bend) / kDegree
       << "° (radius " << radius << " m) where " << cars << " oncoming car"
       << (cars > 1 ? "s cut " : " cuts ");
  for (int i = 0; i < cars; ++i) {
    const double speed = random.uniform(7.0, 10.0);
    const double cut = random.uniform(0.5, 0.8);
    invadingCar(scene, typicalSize(ObstacleType::car, random), oncoming,
                std::min(scene.road().length() - 2.0, middle + speed * meet), speed, cut,
                bend_start - 5.0, bend_start + arc + 5.0);
    what << (i > 0 ? " and " : "") << cut << " m at " << speed << " m/s";
    meet += random.uniform(2.5, 4.5);
  }
  what << " into our lane, meeting the car on the bend";
  scene.scenario().description = describe(scene, what.str());
  scene.finish(bend_start + arc + random.uniform(30.0, 60.0), 0.0);
  return scene;
}

/// Two to four cyclists 3–10 m apart riding at 2–4 m/s in our lane 15–40 m ahead, sometimes
/// with oncoming cars. They are slow traffic: both modes reach the goal behind or past them.
SceneBuilder cyclistGroup(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  SceneBuilder scene(twoLaneRoad(straight(400.0), lane_width, random.uniform(0.8, 1.5)), "ego");
  const int riders = random.integer(2, 4);
  const double speed = random.uniform(2.0, 4.0);
  double station = kStartStation + random.uniform(15.0, 40.0);
  std::ostringstream what;
  what << std::fixed << std::setprecision(1) << riders << " cyclists at " << speed
       << " m/s in our lane from " << station - kStartStation << " m, gaps";
  const double first = station;
  for (int i = 0; i < riders; ++i) {
    const Size size = typicalSize(ObstacleType::cyclist, random);
    scene.drive(ObstacleType::cyclist, size, scene.egoLane(), station, speed);
    if (i + 1 < riders) {
      const double gap = random.uniform(3.0, 10.0);
      what << ' ' << gap;
      station += size.length + gap;
    }
  }
  what << " m";
  if (random.chance(0.5)) {
    const world::Lane& oncoming = *scene.road().findLane("oncoming");
    const int cars = random.integer(1, 2);
    double meet = arrivalAt(first) + random.uniform(0.0, 8.0);
    for (int i = 0; i < cars; ++i) {
      scene.drive(ObstacleType::car, typicalSize(ObstacleType::car, random), oncoming,
                  std::min(scene.road().length() - 1.0, first + kCruiseSpeed * meet), kCruiseSpeed);
      meet += random.uniform(3.0, 8.0);
    }
    what << ", " << cars << " oncoming car" << (cars > 1 ? "s" : "");
  }
  scene.scenario().description = describe(scene, what.str());
  const double goal = first + random.uniform(60.0, 100.0);
  scene.finish(goal, (goal - first) / speed);
  return scene;
}

/// A vehicle standing in our lane at 25–60 m (a police car), and one or two more beyond it
/// 6–12 m apart (crashed cars), each aligned with the road to within ±15°, so the car sees
/// their ends; in the lane or half on the shoulder, never over the centre line. The oncoming
/// lane is free: the baseline fails in front of them and the agents pass.
SceneBuilder endOnVehicles(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double shoulder = random.uniform(1.0, 2.0);
  SceneBuilder scene(twoLaneRoad(straight(300.0), lane_width, shoulder), "ego");
  const world::Lane& lane = scene.egoLane();
  const int crashed = random.integer(1, 2);
  double station = kStartStation + random.uniform(25.0, 60.0);
  std::ostringstream what;
  what << std::fixed << std::setprecision(1) << "a car standing in our lane at "
       << station - kStartStation << " m and " << crashed << " more beyond it, seen end-on (";
  for (int i = 0; i <= crashed; ++i) {
    const Size size = typicalSize(ObstacleType::car, random);
    const double yaw = i == 0 ? 0.0 : random.uniform(-15.0, 15.0) * kDegree;
    // Across the road, a turned box reaches half its rotated extent from its centre.
    const double half_across =
        0.5 * (size.length * std::abs(std::sin(yaw)) + size.width * std::cos(yaw));
    const double lowest = lane.rightEdge() - 0.5 * shoulder + half_across;
    const double highest = lane.leftEdge() - 0.4 - half_across;
    const double lateral = i == 0 ? lane.offset : random.uniform(lowest, std::max(lowest, highest));
    scene.place(ObstacleType::car, {size.length, 2.0 * half_across, size.height}, station, lateral,
                yaw);
    Obstacle& placed = scene.scenario().obstacles.back();
    placed.length = size.length;
    placed.width = size.width;
    what << (i > 0 ? ", " : "") << std::setprecision(0) << yaw / kDegree << "°";
    // Centres a car's length plus the gap apart.
    if (i < crashed) station += size.length + random.uniform(6.0, 12.0);
  }
  what << ")";
  scene.scenario().description = describe(scene, what.str());
  scene.finish(station + random.uniform(40.0, 70.0), 0.0);
  return scene;
}

}  // namespace p2p::eval::scenes
