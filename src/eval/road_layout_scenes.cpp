// The scene families of road layouts: which side of the road traffic keeps to, how the map
// describes our lane (forward or backward), and roads with two lanes in a direction.
#include <algorithm>
#include <iomanip>
#include <sstream>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "scene_builder.hpp"

namespace p2p::eval::scenes {
namespace {

world::Road roadOf(std::vector<Vec2> centerline, std::vector<world::Lane> lanes, double shoulder) {
  std::sort(lanes.begin(), lanes.end(),
            [](const world::Lane& a, const world::Lane& b) { return a.offset < b.offset; });
  return world::Road(geometry::Polyline(std::move(centerline)), std::move(lanes), shoulder);
}

/// The scene with every point, pose and path moved by `move` (an isometry) and the road
/// rebuilt from the moved centerline with `lane` applied to each lane.
template <typename Move, typename LaneChange>
void transform(world::Scenario& scenario, Move move, double yaw_sign, double yaw_offset,
               LaneChange lane) {
  const auto pose = [&](const Pose2D& p) {
    const Vec2 at = move(Vec2(p.x, p.y));
    return Pose2D{at.x(), at.y(), geometry::normalizeAngle(yaw_sign * p.yaw + yaw_offset)};
  };
  std::vector<Vec2> centerline;
  for (const Vec2& point : scenario.road.givenCenterline().points()) {
    centerline.push_back(move(point));
  }
  std::vector<world::Lane> lanes = scenario.road.lanes();
  for (world::Lane& each : lanes) lane(each);
  scenario.road = roadOf(std::move(centerline), std::move(lanes), scenario.road.shoulderWidth());
  scenario.ego = pose(scenario.ego);
  scenario.goal = pose(scenario.goal);
  for (world::Obstacle& obstacle : scenario.obstacles) {
    obstacle.pose = pose(obstacle.pose);
    for (world::TimedWaypoint& waypoint : obstacle.path) {
      const Vec2 at = move(Vec2(waypoint.x, waypoint.y));
      waypoint.x = at.x();
      waypoint.y = at.y();
    }
  }
  if (scenario.expect.failure_near) {
    scenario.expect.failure_near->center = move(scenario.expect.failure_near->center);
  }
}

/// The same scene in left-hand traffic: mirrored across the x axis, so that every lane
/// changes sides of the centerline and keeps its direction.
void toLeftHandTraffic(world::Scenario& scenario) {
  transform(
      scenario, [](const Vec2& p) { return Vec2(p.x(), -p.y()); }, -1.0, 0.0,
      [](world::Lane& lane) { lane.offset = -lane.offset; });
}

/// The same world with the map's centerline drawn the other way, so that our lane is the
/// map's backward lane; turned half round first, so that the car drives toward -x on a
/// centerline from the origin.
void toBackwardLane(world::Scenario& scenario) {
  const Vec2 end = scenario.road.givenCenterline().points().back();
  transform(
      scenario, [end](const Vec2& p) { return Vec2(end - p); }, 1.0, geometry::kPi,
      [](world::Lane&) {});
  scenario.road = world::reversed(scenario.road);
}

/// A car in the oncoming `lane` timed to be level with `station` at `meet` seconds, from far
/// enough for the car to drive in from beyond the sensors' range.
void oncomingCar(SceneBuilder& scene, Random& random, const world::Lane& lane, double station,
                 double meet, double speed) {
  scene.drive(ObstacleType::car, typicalSize(ObstacleType::car, random), lane,
              station + speed * meet, speed);
}

}  // namespace

/// A scene of the static_blocker, oncoming, closure or shoulder_parked kind, in left-hand
/// traffic, with our lane as the map's backward lane, or both. Each is the same world as a
/// right-hand scene turned or mirrored, so its labels follow from its geometry as that
/// scene's do.
SceneBuilder trafficSide(Random& random) {
  static const std::vector<SceneBuilder (*)(Random&)> kKinds = {staticBlocker, oncoming, closure,
                                                                shoulderParked};
  SceneBuilder scene = random.pick(kKinds)(random);
  const int side = random.integer(0, 2);
  world::Scenario& scenario = scene.scenario();
  std::string how;
  if (side != 1) {
    toLeftHandTraffic(scenario);
    how = "left-hand traffic";
  }
  if (side != 0) {
    toBackwardLane(scenario);
    how += std::string(how.empty() ? "" : ", ") + "our lane the map's backward lane";
  }
  scenario.description = how + ": " + scenario.description;
  return scene;
}

/// Two lanes of our direction and two oncoming (or one of ours and two oncoming): the car's
/// lane blocked with the lane of ours on its right free, on its left free, or both of ours
/// blocked; sometimes an oncoming car timed to meet the car at the blockage; in left-hand
/// traffic for a third of the scenes.
SceneBuilder fourLane(Random& random) {
  const double w = random.laneWidth(3.3, 3.6);
  const double station = kStartStation + random.uniform(35.0, 80.0);
  const bool one_of_ours = random.chance(0.25);
  const bool with_oncoming = random.chance(0.35);
  const double speed = random.uniform(6.0, 12.0);
  const double meet = (station - kStartStation) / kCruiseSpeed + 4.0 + random.uniform(-4.0, 25.0);
  const double length = station + (with_oncoming ? speed * meet + 20.0 : 130.0);
  std::vector<world::Lane> lanes = {{"oncoming_inner", 0.5 * w, w, world::LaneDirection::backward},
                                    {"oncoming_outer", 1.5 * w, w, world::LaneDirection::backward}};
  if (one_of_ours) {
    lanes.push_back({"ego", -0.5 * w, w, world::LaneDirection::forward});
  } else {
    lanes.push_back({"inner", -0.5 * w, w, world::LaneDirection::forward});
    lanes.push_back({"outer", -1.5 * w, w, world::LaneDirection::forward});
  }
  // 0: the car's inner lane blocked, the outer one (on its right) free; 1: the outer one
  // blocked, the inner one (on its left) free; 2: both blocked.
  const int layout = one_of_ours ? 2 : random.integer(0, 2);
  const std::string ego_lane = one_of_ours ? "ego" : (layout == 0 ? "inner" : "outer");
  SceneBuilder scene(roadOf({{0.0, 0.0}, {length, 0.0}}, lanes, 1.0), ego_lane);
  const ObstacleType type = random.pick(kBlockers);
  scene.place(type, typicalSize(type, random), station, scene.egoLane().offset);
  std::string what = std::string(world::toString(type)) + " in our lane " + ego_lane;
  if (layout == 2 && !one_of_ours) {
    const ObstacleType other = random.pick(kBlockers);
    const double other_lane = ego_lane == "inner" ? -1.5 * w : -0.5 * w;
    scene.place(other, typicalSize(other, random), station + random.uniform(-3.0, 3.0), other_lane);
    what += " and a " + std::string(world::toString(other)) + " beside it in our other lane";
  } else if (!one_of_ours) {
    what += layout == 0 ? ", the lane of ours on its right free"
                        : ", the lane of ours on its left free";
  }
  if (with_oncoming) {
    const std::string lane = random.chance(0.5) ? "oncoming_inner" : "oncoming_outer";
    oncomingCar(scene, random, *scene.road().findLane(lane), station, meet, speed);
    std::ostringstream timing;
    timing << std::fixed << std::setprecision(0) << "; an oncoming car in " << lane << " at "
           << speed << " m/s reaches it at t=" << meet << " s";
    what += timing.str();
  }
  scene.scenario().description = describe(scene, what);
  scene.finish(station + random.uniform(45.0, 80.0), with_oncoming ? 20.0 : 0.0);
  if (random.chance(1.0 / 3.0)) {
    toLeftHandTraffic(scene.scenario());
    scene.scenario().description = "left-hand traffic: " + scene.scenario().description;
  }
  return scene;
}

}  // namespace p2p::eval::scenes
