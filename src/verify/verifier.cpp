#include "prompts_to_pavement/verify/verifier.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include <tinyxml2.h>

#include "prompts_to_pavement/bt/logger.hpp"
#include "prompts_to_pavement/bt/node.hpp"
#include "prompts_to_pavement/nav/episode.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"

namespace p2p::verify {
namespace {

using geometry::Vec2;

constexpr const char* kSlotTreeId = "AgentPatch";

Vec2 along(double heading_rad) {
  return {std::cos(heading_rad), std::sin(heading_rad)};
}
Vec2 across(double heading_rad) {
  return {-std::sin(heading_rad), std::cos(heading_rad)};
}

/// +1 when lanes of `direction` run toward larger stations.
double travelSign(world::LaneDirection direction) {
  return direction == world::LaneDirection::forward ? 1.0 : -1.0;
}

std::string fixed1(double value) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << value;
  return out.str();
}

std::string place(const Vec2& point) {
  return "(" + fixed1(point.x()) + ", " + fixed1(point.y()) + ")";
}

/// Copy seeds from the verification's seed (splitmix64), so each copy draws the same
/// numbers whichever thread runs it and however many copies there are.
std::uint64_t copySeed(std::uint64_t seed, int index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// Gap between two boxes; 0 when they touch or overlap.
double boxDistance(const geometry::OrientedBox& a, const geometry::OrientedBox& b) {
  if (geometry::overlaps(a, b)) return 0.0;
  const auto ca = a.corners();
  const auto cb = b.corners();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      best = std::min(best, segmentDistance(ca[i], cb[j], cb[(j + 1) % 4]));
      best = std::min(best, segmentDistance(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return best;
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

bool insideSlot(const bt::TreeNode& node) {
  for (const bt::TreeNode* up = node.parent(); up != nullptr; up = up->parent()) {
    if (up->type() == bt::NodeType::SubTree && up->name() == kSlotTreeId) return true;
  }
  return false;
}

/// Watches the AgentPatch slot's SubTree node: when the patch's part ended, and how; and the
/// patch's leaf that last started running or failed.
class PatchWatcher : public bt::TransitionLogger {
 public:
  void onTransition(bt::Duration timestamp, const bt::TreeNode& node, bt::NodeStatus,
                    bt::NodeStatus current) override {
    if (finished_) return;
    const bool leaf = node.type() == bt::NodeType::Action || node.type() == bt::NodeType::Condition;
    if (leaf && (current == bt::NodeStatus::RUNNING || current == bt::NodeStatus::FAILURE) &&
        insideSlot(node)) {
      leaf_ = node.registrationId();
    }
    if (node.type() != bt::NodeType::SubTree) return;
    if (current != bt::NodeStatus::SUCCESS && current != bt::NodeStatus::FAILURE) return;
    const std::string path = node.path();
    const std::string suffix = std::string("/") + kSlotTreeId;
    const bool is_slot = path == kSlotTreeId ||
                         (path.size() > suffix.size() &&
                          path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0);
    if (!is_slot) return;
    finished_ = true;
    succeeded_ = current == bt::NodeStatus::SUCCESS;
    time_s_ = std::chrono::duration<double>(timestamp).count();
  }
  bool finished() const { return finished_; }
  bool succeeded() const { return succeeded_; }
  double time_s() const { return time_s_; }
  const std::string& leaf() const { return leaf_; }

 private:
  std::string leaf_;
  bool finished_ = false;
  bool succeeded_ = false;
  double time_s_ = 0.0;
};

/// An unseen car in the rollout: it keeps its lane and, as a driver would, brakes once the
/// car blocks that lane ahead of it within its stopping distance.
struct UnseenDriver {
  UnseenVehicle vehicle;
  const world::Lane* lane = nullptr;
  std::optional<double> noticed_at_s;
  /// What it does now: its line's offset from the centerline and whether it has stopped
  /// for the car.
  double offset_m = 0.0;
  bool yielding = false;
};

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

double uniform(std::mt19937_64& rng, double low, double high) {
  return high > low ? std::uniform_real_distribution<double>(low, high)(rng) : low;
}
double normal(std::mt19937_64& rng, double std_dev) {
  return std_dev > 0.0 ? std::normal_distribution<double>(0.0, std_dev)(rng) : 0.0;
}

/// Varies what perception is unsure of in `object`, seen from `viewpoint` (where the car
/// stood at the failure). A LiDAR return bounds the face it hits, so every face turned toward
/// the car stays where it was seen and only the hidden sides of the box reach further: the
/// far end by up to `unseen_extra_length_m` when it was not seen, else by the station
/// uncertainty of the track; the far side of an object beside the car by up to
/// `max_width_growth` of its width. An object ahead of or behind the car shows its end face
/// with both lateral edges, so its width is as seen. A moving object's speed varies both
/// ways: it is a prediction, not a seen face.
void perturbHiddenSides(PerceivedObject& object, const Vec2& viewpoint,
                        const CopySettings& settings, std::mt19937_64& rng) {
  const Vec2 a = along(object.heading_rad);
  const Vec2 n = across(object.heading_rad);
  const Vec2 to_car = viewpoint - object.position;
  const double car_along = to_car.dot(a);
  const double car_across = to_car.dot(n);
  const bool beside = std::abs(car_along) < 0.5 * object.length_m;
  const double extra_length = object.far_end_seen
                                  ? std::abs(normal(rng, object.station_std_m))
                                  : uniform(rng, 0.0, settings.unseen_extra_length_m);
  const double away_along = car_along <= 0.0 ? 1.0 : -1.0;
  object.position += away_along * 0.5 * extra_length * a;
  object.length_m += extra_length;
  if (beside) {
    const double extra_width = uniform(rng, 0.0, settings.max_width_growth) * object.width_m;
    const double away_across = car_across <= 0.0 ? 1.0 : -1.0;
    object.position += away_across * 0.5 * extra_width * n;
    object.width_m += extra_width;
  }
  if (object.velocity.norm() > 0.0) object.velocity += normal(rng, object.speed_std_m_s) * a;
}

std::string formatValue(double value) {
  std::ostringstream out;
  out << std::setprecision(4) << std::round(value * 100.0) / 100.0;
  return out.str();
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
      const std::string requested = lane ? lane : (name == "PassObstacle" ? "left" : "");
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

std::vector<WorldCopy> makeCopies(const PerceivedWorld& world,
                                  const std::vector<std::string>& lanes,
                                  const CopySettings& settings) {
  std::vector<WorldCopy> copies;
  const double car_station = world.road.locate(geometry::position(world.ego)).station_m;
  const double own_sign = travelSign(world.own_direction);
  for (int index = 0; index < settings.copies; ++index) {
    WorldCopy copy;
    copy.index = index;
    copy.seed = copySeed(settings.seed, index);
    copy.objects = world.objects;
    if (index == 0) {
      copy.reaction_delay_s = settings.nominal_reaction_delay_s;
      copies.push_back(std::move(copy));
      continue;
    }
    std::mt19937_64 rng(copy.seed);
    copy.reaction_delay_s =
        uniform(rng, settings.min_reaction_delay_s, settings.max_reaction_delay_s);
    for (PerceivedObject& object : copy.objects) {
      perturbHiddenSides(object, geometry::position(world.ego), settings, rng);
    }
    if (!settings.unseen_traffic) {
      copies.push_back(std::move(copy));
      continue;
    }
    for (const std::string& lane_id : lanes) {
      const world::Lane* lane = world.road.findLane(lane_id);
      if (!lane) continue;
      const double distance =
          settings.sensor_range_m + uniform(rng, 0.0, settings.unseen_extra_distance_m);
      const double speed =
          uniform(rng, settings.min_unseen_speed_m_s, settings.max_unseen_speed_m_s);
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
      car.velocity = travelSign(lane->direction) * speed * along(car.heading_rad);
      copy.unseen.push_back({copy.objects.size(), lane->id, speed, settings.unseen_reaction_s,
                             settings.unseen_decel_m_s2, settings.unseen_margin_m,
                             settings.unseen_sight_m});
      copy.objects.push_back(car);
    }
    copies.push_back(std::move(copy));
  }
  return copies;
}

/// The planner's wall-clock safety net in a rollout: far above any bounded search.
constexpr double kRolloutPlanWallNet_ms = 60000.0;

nav::InProcessSettings rolloutServices(nav::InProcessSettings full, int batch_size) {
  if (batch_size > 0) full.mppi.batch_size = batch_size;
  // The copies share the cores, so a query's wall time says how many run at once, not how
  // hard it is: the iteration budget alone bounds the search, and a verdict does not depend
  // on the machine's load.
  full.planner.time_budget_ms = kRolloutPlanWallNet_ms;
  return full;
}

CopyOutcome rollout(const PerceivedWorld& world, const WorldCopy& copy,
                    const std::string& patch_xml, const RolloutSettings& settings,
                    const std::function<bool()>& cancelled) {
  CopyOutcome outcome;
  outcome.index = copy.index;
  outcome.seed = copy.seed;
  outcome.reaction_delay_s = copy.reaction_delay_s;
  const double start_s = copy.reaction_delay_s;
  const double limit_s = start_s + settings.horizon_s;
  nav::EpisodeSettings episode_settings;
  episode_settings.tree_path = settings.tree_path;
  episode_settings.tick_rate_hz = settings.tick_rate_hz;
  episode_settings.time_limit_s = limit_s;
  episode_settings.services = settings.services;
  episode_settings.services.own_direction = world.own_direction;
  episode_settings.services.simulation.seed = copy.seed;
  auto created = nav::Episode::create(toScenario(world, copy.objects, limit_s), episode_settings);
  if (!created) {
    outcome.outcome = "patch_failed";
    outcome.finding = "the rollout does not start: " + created.error();
    return outcome;
  }
  nav::Episode& episode = *created.value();
  const auto swapped =
      episode.tree().replaceSubtree(kSlotTreeId, patch_xml, nav::patchValidatorOptions());
  if (!swapped) {
    outcome.outcome = "patch_failed";
    outcome.finding = "the patch does not load: " + swapped.errorText();
    return outcome;
  }
  auto watcher = std::make_shared<PatchWatcher>();
  episode.tree().addLogger(watcher);
  sim::Simulation& simulation = episode.services().simulation();
  const world::Road& road = world.road;

  std::vector<UnseenDriver> drivers;
  constexpr double kDriverAccel_m_s2 = 1.5;
  for (const UnseenVehicle& unseen : copy.unseen) {
    UnseenDriver driver{unseen, road.findLane(unseen.lane)};
    driver.offset_m = driver.lane->offset;
    const Vec2 at = copy.objects[unseen.object_index].position;
    simulation.setObstaclePath(
        unseen.object_index,
        lanePath(road, *driver.lane, road.locate(at).station_m, unseen.speed_m_s, unseen.speed_m_s,
                 kDriverAccel_m_s2, 0.0, limit_s + 1.0));
    drivers.push_back(driver);
  }
  // Each unseen driver, after its reaction time, edges past the car within its lane or,
  // where the car leaves no room, brakes to a stop while the car blocks its lane within its
  // stopping distance; it drives on at its speed once the lane is free again.
  const auto reactDrivers = [&] {
    const double now = simulation.time();
    const geometry::OrientedBox car = simulation.vehicleFootprint();
    for (UnseenDriver& driver : drivers) {
      const UnseenVehicle& rules = driver.vehicle;
      const std::size_t index = rules.object_index;
      const world::Obstacle& obstacle = simulation.obstacles()[index];
      const Vec2 at = geometry::position(obstacle.poseAt(now));
      const Vec2 before = geometry::position(obstacle.poseAt(now - 0.25));
      const double speed = (at - before).norm() / 0.25;
      const double station = road.locate(at).station_m;
      const double v = rules.speed_m_s;
      // A car coming head-on in its lane closes the gap from both sides: a driver reacts to it
      // as soon as it sees it, not at its own stopping distance.
      const double reach =
          std::max(rules.sight_m,
                   v * rules.reaction_s + v * v / (2.0 * rules.decel_m_s2) + rules.margin_m) +
          0.5 * copy.objects[index].length_m;
      // Until its rear is past the car, with room to steer back into its lane.
      const double behind = 0.5 * copy.objects[index].length_m + 5.0;
      const auto line = lineAround(road, *driver.lane, copy.objects[index].width_m,
                                   extentAhead(road, car, *driver.lane, station, behind, reach));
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
      simulation.setObstaclePath(
          index, lanePath(road, path_line, station, speed, yield ? 0.0 : v,
                          yield ? rules.decel_m_s2 : kDriverAccel_m_s2, now, limit_s + 1.0, at));
    }
  };

  // The car reacts late: it stands still while the world moves on.
  episode.services().stop();
  episode.services().step(copy.reaction_delay_s);

  double min_clearance = std::numeric_limits<double>::infinity();
  bool monitor_stop = false;
  const auto observe = [&](nav::Episode& running, bt::NodeStatus) {
    if (cancelled && cancelled()) return false;
    const geometry::OrientedBox car = simulation.vehicleFootprint();
    for (const geometry::OrientedBox& box : simulation.obstacleFootprints()) {
      min_clearance = std::min(min_clearance, boxDistance(car, box));
    }
    reactDrivers();
    if (simulation.collisionCount() > 0) return false;
    for (const control::Intervention& intervention : running.services().interventions()) {
      if (intervention.kind == control::InterventionKind::stop) monitor_stop = true;
    }
    if (monitor_stop) return false;
    return !(watcher->succeeded() && simulation.time() >= watcher->time_s() + settings.settle_s);
  };
  const nav::EpisodeResult result = episode.run({}, observe);
  outcome.leaf = watcher->leaf();
  outcome.min_clearance_m = std::isfinite(min_clearance) ? min_clearance : 100.0;
  outcome.end_time_s = result.end_time_s - start_s;
  const auto when = [&](double time_s, const Vec2& where) {
    return "at t = " + fixed1(time_s - start_s) + " s after the swap at " + place(where);
  };

  if (!simulation.collisionEvents().empty()) {
    const auto& event = simulation.collisionEvents().front();
    const Vec2 where = geometry::position(result.trajectory.back().pose);
    if (event.contact.kind == world::Collision::Kind::road_edge) {
      outcome.outcome = "road_departure";
      outcome.finding = "leaves the road " + when(event.time_s, where);
    } else {
      const PerceivedObject& hit = copy.objects[event.contact.obstacle_index];
      outcome.outcome = "collision";
      std::string what = world::toString(hit.type);
      for (const UnseenVehicle& unseen : copy.unseen) {
        if (unseen.object_index == event.contact.obstacle_index) {
          what += ", unseen traffic in lane " + unseen.lane;
        }
      }
      outcome.finding =
          "collides with " + hit.label + " (" + what + ") " + when(event.time_s, where);
    }
    return outcome;
  }
  if (monitor_stop) {
    for (const control::Intervention& intervention : result.interventions) {
      if (intervention.kind != control::InterventionKind::stop) continue;
      outcome.outcome = "monitor_stop";
      outcome.finding = "the collision monitor stops the car " +
                        when(intervention.time_s, geometry::position(intervention.pose)) + ": " +
                        intervention.reason;
      return outcome;
    }
  }
  const Vec2 end =
      geometry::position(result.trajectory.empty() ? world.ego : result.trajectory.back().pose);
  outcome.stood_still = std::all_of(result.trajectory.begin(), result.trajectory.end(),
                                    [&](const nav::TrajectorySample& sample) {
                                      return geometry::planarDistance(sample.pose, world.ego) < 0.5;
                                    });
  switch (result.outcome) {
    case nav::EpisodeOutcome::goal_reached:
      outcome.passed = true;
      outcome.outcome = "goal_reached";
      return outcome;
    case nav::EpisodeOutcome::operator_requested:
      outcome.outcome = "operator_requested";
      outcome.finding =
          "calls the operator " + when(result.end_time_s, end) + ": " + result.operator_message;
      return outcome;
    case nav::EpisodeOutcome::root_failure:
      outcome.outcome = "patch_failed";
      outcome.finding =
          std::string(watcher->succeeded() ? "the navigation after the patch" : "the patch") +
          " fails " + when(result.end_time_s, end) + ": " +
          (result.failures.empty() ? "" : result.failures.back().reason);
      return outcome;
    default:
      break;
  }
  if (watcher->succeeded()) {
    outcome.passed = true;
    outcome.outcome = "patch_succeeded";
    return outcome;
  }
  outcome.outcome = "patch_unfinished";
  outcome.finding = "the patch has not finished " + fixed1(settings.horizon_s) +
                    " s after the swap; the car is at " + place(end);
  return outcome;
}

bool isPassingOutcome(const std::string& outcome) {
  return outcome == "patch_succeeded" || outcome == "goal_reached";
}

bool Verdict::passed() const {
  return !copies.empty() && passedCount() == static_cast<int>(copies.size());
}

bool CopyOutcome::onlyWaited() const {
  return !passed && stood_still && (outcome == "patch_failed" || outcome == "patch_unfinished");
}

bool Verdict::onlyWaited() const {
  return !passed() && std::all_of(copies.begin(), copies.end(), [](const CopyOutcome& c) {
    return c.passed || c.onlyWaited() || !c.ran();
  });
}

int Verdict::passedCount() const {
  return static_cast<int>(
      std::count_if(copies.begin(), copies.end(), [](const CopyOutcome& c) { return c.passed; }));
}

int Verdict::screenPassedCount() const {
  return static_cast<int>(std::count_if(copies.begin(), copies.end(), [](const CopyOutcome& c) {
    return isPassingOutcome(c.screen_outcome);
  }));
}

int Verdict::ranCount() const {
  return static_cast<int>(
      std::count_if(copies.begin(), copies.end(), [](const CopyOutcome& c) { return c.ran(); }));
}

std::vector<std::string> Verdict::findings() const {
  // Grouped by what happened and with what, so "collides with T1" in five copies at
  // slightly different times reads as one finding.
  std::map<std::string, std::pair<int, std::string>> groups;
  std::vector<std::string> order;
  for (const CopyOutcome& copy : copies) {
    if (copy.passed || !copy.ran()) continue;
    const std::string key = copy.finding.substr(0, copy.finding.find(" at t = "));
    auto [it, inserted] = groups.try_emplace(key, 0, copy.finding);
    if (inserted) order.push_back(key);
    ++it->second.first;
  }
  std::stable_sort(order.begin(), order.end(), [&](const std::string& a, const std::string& b) {
    return groups[a].first > groups[b].first;
  });
  std::vector<std::string> findings;
  for (const std::string& key : order) {
    const auto& [count, first] = groups[key];
    findings.push_back(first + " (" + std::to_string(count) + " of " + std::to_string(ranCount()) +
                       " copies)");
  }
  return findings;
}

double Verdict::minClearance() const {
  double least = std::numeric_limits<double>::infinity();
  for (const CopyOutcome& copy : copies) {
    if (copy.ran()) least = std::min(least, copy.min_clearance_m);
  }
  return std::isfinite(least) ? least : 0.0;
}

Verdict verifyPatch(const PerceivedWorld& world, const std::string& patch_xml,
                    const VerifierSettings& settings) {
  Verdict verdict;
  verdict.xml = patch_xml;
  const std::vector<WorldCopy> copies =
      makeCopies(world, lanesUsedBy(patch_xml, world), settings.copies);
  verdict.copies.resize(copies.size());
  std::atomic<std::size_t> next{0};
  // The lowest index of a copy that decided the verdict; copies after it are not needed.
  std::atomic<std::size_t> deciding{copies.size()};
  // Every copy drives on the same road: its costmap is made once.
  RolloutSettings full = settings.rollout;
  full.services.own_direction = world.own_direction;
  full.services.road_costmap = std::make_shared<const planning::Costmap>(
      nav::roadCostmap(toScenario(world, {}, 0.0), full.services));
  RolloutSettings screen = full;
  screen.services.mppi.batch_size = settings.screen_batch_size;
  // The copy's outcome: the screen's where it passes, else the full configuration's.
  const auto decide = [&](std::size_t i, const std::function<bool()>& not_needed) {
    if (settings.screen_batch_size <= 0) {
      return rollout(world, copies[i], patch_xml, full, not_needed);
    }
    CopyOutcome screened = rollout(world, copies[i], patch_xml, screen, not_needed);
    screened.screen_outcome = screened.outcome;
    if (not_needed() || screened.passed) return screened;
    CopyOutcome decided = rollout(world, copies[i], patch_xml, full, not_needed);
    decided.screen_outcome = screened.outcome;
    return decided;
  };
  const auto work = [&] {
    for (std::size_t i = next++; i < copies.size(); i = next++) {
      const auto not_needed = [&, i] { return i > deciding.load(); };
      if (not_needed()) continue;
      CopyOutcome outcome = decide(i, not_needed);
      if (settings.stop_at_first_failure && !outcome.passed && !outcome.onlyWaited()) {
        std::size_t lowest = deciding.load();
        while (i < lowest && !deciding.compare_exchange_weak(lowest, i)) {
        }
      }
      verdict.copies[i] = std::move(outcome);
    }
  };
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t threads = std::min<std::size_t>(
      copies.size(), static_cast<std::size_t>(settings.threads > 0 ? settings.threads : hardware));
  std::vector<std::thread> helpers;
  for (std::size_t i = 1; i < threads; ++i) helpers.emplace_back(work);
  work();
  for (std::thread& helper : helpers) helper.join();
  for (std::size_t i = deciding.load() + 1; i < copies.size(); ++i) {
    verdict.copies[i] = CopyOutcome{};
    verdict.copies[i].index = copies[i].index;
    verdict.copies[i].seed = copies[i].seed;
    verdict.copies[i].reaction_delay_s = copies[i].reaction_delay_s;
    verdict.copies[i].outcome = "not_run";
  }
  return verdict;
}

std::optional<PerceivedWorld> perceivedWorldAtFailure(const world::Scenario& scenario,
                                                      const std::string& tree_path,
                                                      const nav::InProcessSettings& services) {
  nav::EpisodeSettings settings;
  settings.tree_path = tree_path;
  settings.services = services;
  auto episode = nav::Episode::create(scenario, settings);
  if (!episode) return std::nullopt;
  std::optional<PerceivedWorld> world;
  episode.value()->run([&](nav::Episode& running, const nav::RootFailure&) {
    world = perceiveWorld(senseScene(running.services().perception(), running.services(),
                                     scenario.grid_resolution_m));
    return nav::FailureResponse::end_episode;
  });
  return world;
}

std::vector<TunablePort> tunablePorts(const std::string& patch_xml,
                                      const bt::BehaviorTreeFactory& factory) {
  tinyxml2::XMLDocument document;
  if (document.Parse(patch_xml.c_str()) != tinyxml2::XML_SUCCESS) return {};
  std::vector<TunablePort> actions;
  std::vector<TunablePort> conditions;
  int index = 0;
  const auto visit = [&](const auto& self, const tinyxml2::XMLElement* element) -> void {
    const int element_index = index++;
    const bt::NodeManifest* manifest = factory.manifest(element->Name());
    if (manifest && !manifest->builtin &&
        (manifest->type == bt::NodeType::Action || manifest->type == bt::NodeType::Condition)) {
      for (const bt::PortInfo& port : manifest->ports) {
        if (port.direction() == bt::PortDirection::OUTPUT || port.type().name != "double" ||
            !port.numericRange()) {
          continue;
        }
        const char* written = element->Attribute(port.name().c_str());
        const std::string text = written ? written : port.defaultValue().value_or("");
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str() || *end != '\0') continue;  // a {key}
        TunablePort tunable{element_index, element->Name(),          port.name(),
                            value,         port.numericRange()->min, port.numericRange()->max};
        (manifest->type == bt::NodeType::Action ? actions : conditions).push_back(tunable);
      }
    }
    for (const auto* child = element->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      self(self, child);
    }
  };
  if (document.RootElement()) visit(visit, document.RootElement());
  actions.insert(actions.end(), conditions.begin(), conditions.end());
  return actions;
}

std::string withPortValue(const std::string& patch_xml, const TunablePort& port, double value) {
  tinyxml2::XMLDocument document;
  if (document.Parse(patch_xml.c_str()) != tinyxml2::XML_SUCCESS) return patch_xml;
  int index = 0;
  const auto visit = [&](const auto& self, tinyxml2::XMLElement* element) -> void {
    if (index++ == port.element_index) {
      element->SetAttribute(port.port.c_str(), formatValue(value).c_str());
    }
    for (auto* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
      self(self, child);
    }
  };
  if (document.RootElement()) visit(visit, document.RootElement());
  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return printer.CStr();
}

std::vector<TunablePort> failingLeavesFirst(std::vector<TunablePort> ports,
                                            const Verdict& verdict) {
  std::vector<std::string> leaves;
  for (const CopyOutcome& copy : verdict.copies) {
    if (copy.ran() && !copy.passed && !copy.leaf.empty() &&
        std::find(leaves.begin(), leaves.end(), copy.leaf) == leaves.end()) {
      leaves.push_back(copy.leaf);
    }
  }
  const auto rank = [&](const TunablePort& port) {
    return std::find(leaves.begin(), leaves.end(), port.node_id) - leaves.begin();
  };
  std::stable_sort(ports.begin(), ports.end(),
                   [&](const TunablePort& a, const TunablePort& b) { return rank(a) < rank(b); });
  return ports;
}

const char* toString(Decision decision) {
  switch (decision) {
    case Decision::verified:
      return "verified";
    case Decision::tuned:
      return "tuned";
    case Decision::unresolved:
      return "unresolved";
    case Decision::rejected:
      return "rejected";
  }
  return "rejected";
}

std::string Verification::summary() const {
  const int copies = static_cast<int>(verdict.copies.size());
  std::ostringstream out;
  out << "verification: " << toString(decision) << ", as generated " << verdict.passedCount() << "/"
      << copies << " copies pass";
  if (verdict.ranCount() < copies) out << " (" << verdict.ranCount() << " rolled out)";
  if (decision == Decision::verified) {
    out << " (min clearance " << fixed1(verdict.minClearance()) << " m)";
  }
  if (!trials.empty()) {
    out << "; " << trials.size() << " port setting(s) tried";
    if (decision == Decision::tuned) out << ", chosen " << chosen;
  }
  if (decision != Decision::verified && !verdict.findings().empty()) {
    out << "; " << verdict.findings().front();
  }
  if (screen_batch_size > 0) {
    const int screened = verdict.screenPassedCount();
    out << "; the screen (" << screen_batch_size << " MPPI samples) passed " << screened
        << " of the " << verdict.ranCount() << " copies rolled out";
    if (screened < verdict.ranCount()) {
      out << ", the other " << verdict.ranCount() - screened << " again at " << full_batch_size;
    }
    if (audit) {
      out << "; audit without the screen: " << toString(audit->decision);
      if (!audit->chosen.empty()) out << ", chosen " << audit->chosen;
      out << (screenDisagrees() ? " (DISAGREES)" : " (agrees)") << ", " << fixed1(audit->wall_ms)
          << " ms";
    }
  }
  out << "; seed " << seed << ", " << fixed1(wall_ms) << " ms";
  return out.str();
}

bool Verification::screenDisagrees() const {
  return audit && (audit->decision != decision || audit->chosen != chosen);
}

std::string Verification::reason() const {
  std::ostringstream out;
  out << "the patch fails verification in " << verdict.ranCount() - verdict.passedCount() << " of "
      << verdict.ranCount() << " copies of the perceived world rolled out: ";
  const auto findings = verdict.findings();
  for (std::size_t i = 0; i < findings.size(); ++i) out << (i ? "; " : "") << findings[i];
  if (!trials.empty()) {
    std::set<std::string> ports;
    for (const SearchTrial& trial : trials) ports.insert(trial.port);
    out << "; no setting of ";
    bool first = true;
    for (const std::string& port : ports) {
      out << (first ? "" : ", ") << port;
      first = false;
    }
    out << " within the catalog's ranges passes every copy (" << trials.size() << " tried)";
  }
  return out.str();
}

nlohmann::json Verification::toJson() const {
  nlohmann::json outcomes = nlohmann::json::array();
  for (const CopyOutcome& copy : verdict.copies) {
    outcomes.push_back({{"index", copy.index},
                        {"seed", copy.seed},
                        {"reaction_delay_s", copy.reaction_delay_s},
                        {"passed", copy.passed},
                        {"outcome", copy.outcome},
                        {"finding", copy.finding},
                        {"min_clearance_m", copy.min_clearance_m},
                        {"stood_still", copy.stood_still},
                        {"leaf", copy.leaf},
                        {"end_time_s", copy.end_time_s}});
    if (!copy.screen_outcome.empty()) outcomes.back()["screen_outcome"] = copy.screen_outcome;
  }
  nlohmann::json search = nlohmann::json::array();
  for (const SearchTrial& trial : trials) {
    search.push_back({{"port", trial.port},
                      {"from", trial.from},
                      {"to", trial.to},
                      {"passed", trial.passed},
                      {"copies", trial.copies},
                      {"min_clearance_m", trial.min_clearance_m}});
  }
  nlohmann::json rollouts = {{"full_batch_size", full_batch_size},
                             {"screen_batch_size", screen_batch_size}};
  if (screen_batch_size > 0) rollouts["screen_passed"] = verdict.screenPassedCount();
  if (audit) {
    rollouts["audit"] = {{"decision", toString(audit->decision)},
                         {"chosen", audit->chosen},
                         {"agrees", !screenDisagrees()},
                         {"wall_ms", audit->wall_ms}};
  }
  return {{"decision", toString(decision)},
          {"copies", verdict.copies.size()},
          {"seed", seed},
          {"passed", verdict.passedCount()},
          {"rolled_out", verdict.ranCount()},
          {"outcomes", outcomes},
          {"findings", verdict.findings()},
          {"search", search},
          {"chosen", chosen},
          {"rollouts", rollouts},
          {"wall_ms", wall_ms}};
}

Verification verifyAndTune(const PerceivedWorld& world, const std::string& patch_xml,
                           const bt::BehaviorTreeFactory& factory,
                           const VerifierSettings& settings) {
  Verification verification;
  verification.seed = settings.copies.seed;
  verification.screen_batch_size = std::max(0, settings.screen_batch_size);
  verification.full_batch_size = settings.rollout.services.mppi.batch_size;
  if (settings.screen_batch_size > 0 && settings.audit_screen) {
    VerifierSettings unscreened = settings;
    unscreened.screen_batch_size = 0;
    unscreened.progress = nullptr;
    const Verification full = verifyAndTune(world, patch_xml, factory, unscreened);
    verification.audit = ScreenAudit{full.decision, full.chosen, full.wall_ms};
  }
  // The screened verification's own wall time, without the audit's.
  const auto start = std::chrono::steady_clock::now();
  verification.verdict = verifyPatch(world, patch_xml, settings);
  const auto finish = [&] {
    verification.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return verification;
  };
  if (verification.verdict.passed()) {
    verification.decision = Decision::verified;
    verification.xml = patch_xml;
    return finish();
  }
  if (verification.verdict.onlyWaited()) {
    verification.decision = Decision::unresolved;
    verification.xml = patch_xml;
    return finish();
  }
  const auto elapsed_s = [&] {
    return fixed1(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  const auto tell = [&](const std::string& line) {
    if (settings.progress) settings.progress(line);
  };
  const std::vector<TunablePort> ports =
      failingLeavesFirst(tunablePorts(patch_xml, factory), verification.verdict);
  tell("verification: as generated " + std::to_string(verification.verdict.passedCount()) + "/" +
       std::to_string(verification.verdict.copies.size()) + " copies pass (" +
       std::to_string(verification.verdict.ranCount()) + " rolled out) after " + elapsed_s() +
       " s; " +
       (ports.empty() ? std::string("no numeric port to search")
                      : "searching " + std::to_string(ports.size()) + " numeric port(s), up to " +
                            std::to_string(settings.max_search_candidates) + " setting(s)"));
  std::optional<Verdict> best;
  for (const TunablePort& port : ports) {
    std::vector<double> candidates;
    const std::vector<double> factors =
        port.value > 0.0 ? std::vector<double>{1.5, 2.0, 3.0, 0.5} : std::vector<double>{};
    for (double factor : factors) candidates.push_back(port.value * factor);
    if (port.value <= 0.0) {
      candidates = {port.min + 0.25 * (port.max - port.min),
                    port.min + 0.5 * (port.max - port.min)};
    }
    std::vector<double> tried;
    for (double candidate : candidates) {
      const double value = std::round(std::clamp(candidate, port.min, port.max) * 10.0) / 10.0;
      if (std::abs(value - port.value) < 1e-6 ||
          std::any_of(tried.begin(), tried.end(), [&](double t) { return t == value; })) {
        continue;
      }
      if (static_cast<int>(verification.trials.size()) >= settings.max_search_candidates) break;
      tried.push_back(value);
      Verdict trial = verifyPatch(world, withPortValue(patch_xml, port, value), settings);
      verification.trials.push_back({port.label(), port.value, value, trial.passedCount(),
                                     trial.ranCount(), trial.minClearance()});
      tell("verification: setting " + std::to_string(verification.trials.size()) + ", " +
           port.label() + " " + formatValue(port.value) + " -> " + formatValue(value) + ": " +
           std::to_string(trial.passedCount()) + "/" + std::to_string(trial.copies.size()) +
           " copies pass (" + std::to_string(trial.ranCount()) + " rolled out), " + elapsed_s() +
           " s so far");
      if (trial.passed() && (!best || trial.minClearance() > best->minClearance())) {
        verification.chosen =
            port.label() + " " + formatValue(port.value) + " -> " + formatValue(value);
        best = std::move(trial);
      }
    }
    // The first port that has a passing setting is the one to change: one change at a time.
    if (best) break;
  }
  if (best) {
    verification.decision = Decision::tuned;
    verification.xml = best->xml;
  }
  return finish();
}

}  // namespace p2p::verify
