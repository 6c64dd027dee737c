// The scene families of lane widths (2.75 to 3.75 m) and of blockers parked at an angle to
// the road (up to 0.4 rad either way).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "scene_builder.hpp"

namespace p2p::eval::scenes {
namespace {

/// Free width a pass needs beside a blocker up to the carriageway's edge: the car, the
/// clearance the planner keeps on both sides and the squeeze margin. Angled blockers leave
/// either this much or at most kClosedWidth (road and shoulder together), so that every
/// scene's label is plain from its geometry.
constexpr double kPassWidth = kCarWidth + 2.0 * kClearance + kSqueezeMargin;
constexpr double kClosedWidth = kCarWidth + 0.3;
constexpr double kMaxYaw = 0.4;

/// Half the lateral extent of a box of `size` turned `yaw` from the road.
double lateralReach(const Size& size, double yaw) {
  return 0.5 * size.length * std::abs(std::sin(yaw)) + 0.5 * size.width * std::cos(yaw);
}

}  // namespace

/// Two lanes 2.75 to 3.75 m wide: a blocker standing in our lane, or a car parked on a wide
/// shoulder beside it (nothing to repair).
SceneBuilder laneWidth(Random& random) {
  const double lane_width = random.laneWidth(2.75, 3.75);
  const bool on_shoulder = random.chance(0.25);
  const double shoulder = on_shoulder ? random.uniform(2.2, 2.8) : random.uniform(0.5, 1.5);
  const double station = kStartStation + random.uniform(25.0, 70.0);
  SceneBuilder scene(twoLaneRoad(straight(station + 110.0), lane_width, shoulder), "ego");
  const world::Lane& lane = scene.egoLane();
  std::ostringstream what;
  what << std::fixed << std::setprecision(2) << lane_width << " m lanes: ";
  if (on_shoulder) {
    Size size = typicalSize(ObstacleType::car, random);
    size.width = std::min(size.width, shoulder - 0.3);
    scene.place(ObstacleType::car, size, station, lane.rightEdge() - 0.5 * size.width - 0.2);
    what << "a car parked on the " << shoulder << " m shoulder";
  } else {
    const ObstacleType type = random.pick(kBlockers);
    const Size size = typicalSize(type, random);
    // Anywhere across the lane that keeps it inside the lane's edges.
    const double room = std::max(0.0, 0.5 * (lane.width - size.width));
    scene.place(type, size, station, lane.offset + random.uniform(-room, room));
    what << world::toString(type) << " " << size.width << " m wide in our lane at "
         << std::setprecision(0) << station - kStartStation << " m";
  }
  scene.scenario().description = describe(scene, what.str());
  scene.finish(station + random.uniform(40.0, 70.0), 0.0);
  return scene;
}

/// A blocker in our lane turned up to 0.4 rad from the road, its nose toward the centre line
/// or toward the shoulder: its corner toward the pass lane leaves the pass lane at least
/// kPassWidth free, or (a fifth of the scenes) a long vehicle turned across the road leaves
/// at most kClosedWidth on either side, lanes and shoulders together (the operator's case).
SceneBuilder angledBlocker(Random& random) {
  const bool closed = random.chance(0.2);
  const double lane_width = closed ? random.laneWidth(2.75, 3.5) : random.laneWidth(3.2, 3.75);
  const double shoulder = closed ? random.uniform(0.5, 1.0) : random.uniform(0.8, 1.5);
  const double station = kStartStation + random.uniform(25.0, 70.0);
  SceneBuilder scene(twoLaneRoad(straight(station + 110.0), lane_width, shoulder), "ego");
  const world::Road& road = scene.road();
  const double sign = random.chance(0.5) ? 1.0 : -1.0;
  ObstacleType type;
  Size size;
  double yaw, lateral;
  if (closed) {
    type = random.pick(std::vector<ObstacleType>(
        {ObstacleType::truck, ObstacleType::bus, ObstacleType::fire_truck}));
    size = typicalSize(type, random);
    size.length = std::max(size.length, 9.5);
    yaw = sign * random.uniform(0.35, kMaxYaw);
    // Its corner toward the oncoming lane leaves 1.2 m to kClosedWidth of that side's road.
    lateral = road.edgeLeft() - random.uniform(1.2, kClosedWidth) - lateralReach(size, yaw);
  } else {
    type = random.pick(std::vector<ObstacleType>(
        {ObstacleType::truck, ObstacleType::bus, ObstacleType::car, ObstacleType::fire_truck}));
    size = typicalSize(type, random);
    // Its corner toward the centre line from 0.6 m short of it to as far over it as leaves
    // kPassWidth of the carriageway, and its other corner on the road.
    const double widest = road.carriagewayLeft() - kPassWidth;
    const double room = widest - road.edgeRight();
    double magnitude = random.uniform(0.05, kMaxYaw);
    while (magnitude > 0.05 && 2.0 * lateralReach(size, magnitude) > room) magnitude -= 0.01;
    yaw = sign * magnitude;
    const double reach = lateralReach(size, yaw);
    const double corner = std::min(widest, random.uniform(-0.6, widest));
    lateral = std::max(corner - reach, road.edgeRight() + reach);
  }
  scene.placeTurned(type, size, station, lateral, yaw);
  const double corner = lateral + lateralReach(size, yaw);
  std::ostringstream what;
  what << std::fixed << std::setprecision(2) << world::toString(type) << " in our lane at "
       << std::setprecision(0) << station - kStartStation << " m turned " << std::setprecision(2)
       << std::abs(yaw) << " rad, its nose toward the " << (sign > 0 ? "centre line" : "shoulder")
       << ", its corner " << std::abs(corner) << " m "
       << (corner > 0.0 ? "over the centre line" : "short of the centre line");
  scene.scenario().description = describe(scene, what.str());
  scene.finish(station + random.uniform(40.0, 70.0), 0.0);
  return scene;
}

}  // namespace p2p::eval::scenes
