#include "prompts_to_pavement/nav/road_perception.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/geometry/vec2.hpp"
#include "prompts_to_pavement/planning/lane_fit.hpp"
#include "prompts_to_pavement/world/yaml_reader.hpp"

namespace p2p::nav {

using geometry::Vec2;

namespace {

/// Tracks slower than this count as standing in the lane checks: a parked truck's estimate
/// wanders by a few cm/s, which over a long manoeuvre would carry it into the next lane.
constexpr double kStandingSpeed_m_s = 0.5;

/// A track whose box never grew past this was only ever given one return per scan. The side
/// of a parked vehicle seen at a grazing angle returns points farther apart than the cluster
/// gap; each is its own cluster, and their sequence looks like a fast object. A vehicle close
/// enough to matter to the controller gives several returns.
constexpr double kSingleReturnExtent_m = 0.1;
/// Half the stretch of road over which a moving road user's turn rate is taken from the
/// road's change of heading.
constexpr double kCurvatureSpan_m = 3.0;

PerceptionSettings readPerception(const YAML::Node& document) {
  const world::yaml_reader::MapReader top(
      document, "", 1,
      {"curb_margin", "corridor_margin", "obstacle_decay", "moving_speed", "moving_hits", "tracker",
       "sensing_noise"});
  PerceptionSettings settings;
  settings.curb_margin_m = top.nonNegativeNumber("curb_margin", settings.curb_margin_m);
  settings.corridor_margin_m = top.nonNegativeNumber("corridor_margin", settings.corridor_margin_m);
  settings.obstacle_decay_s = top.nonNegativeNumber("obstacle_decay", settings.obstacle_decay_s);
  settings.moving_speed_m_s = top.positiveNumber("moving_speed", settings.moving_speed_m_s);
  settings.moving_hits = top.positiveInteger("moving_hits", settings.moving_hits);
  if (const auto tracker =
          top.section("tracker", {"cluster_gap", "hits_to_confirm", "misses_to_delete", "gate"})) {
    perception::TrackerSettings& t = settings.tracker;
    t.clusters.gap_m = tracker->positiveNumber("cluster_gap", t.clusters.gap_m);
    t.hits_to_confirm = tracker->positiveInteger("hits_to_confirm", t.hits_to_confirm);
    t.misses_to_delete = tracker->positiveInteger("misses_to_delete", t.misses_to_delete);
    t.gate_max_m = tracker->positiveNumber("gate", t.gate_max_m);
  }
  if (const auto noise = top.section(
          "sensing_noise",
          {"enabled", "range_std", "dropout", "position_std", "heading_std", "correlation_time"})) {
    SensingNoise& n = settings.sensing_noise;
    n.enabled = noise->boolean("enabled", true);
    n.range_std_m = noise->nonNegativeNumber("range_std", n.range_std_m);
    n.dropout_probability = noise->numberWithin("dropout", n.dropout_probability, 0.0, 1.0,
                                                "a probability from 0 to 1");
    n.position_std_m = noise->nonNegativeNumber("position_std", n.position_std_m);
    constexpr double kRadPerDegree = geometry::kPi / 180.0;  // the file gives degrees
    n.heading_std_rad =
        noise->nonNegativeNumber("heading_std", n.heading_std_rad / kRadPerDegree) * kRadPerDegree;
    n.correlation_time_s = noise->positiveNumber("correlation_time", n.correlation_time_s);
  }
  return settings;
}

std::string metres(double value) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << value;
  return text.str();
}

/// The times at which an interval [low, high] moving at `rate` overlaps [window_low,
/// window_high]: (start, end), start > end when never.
std::pair<double, double> overlapTimes(double low, double high, double rate, double window_low,
                                       double window_high) {
  constexpr double kForever = std::numeric_limits<double>::infinity();
  if (rate == 0.0) {
    if (high >= window_low && low <= window_high) return {-kForever, kForever};
    return {kForever, -kForever};
  }
  const double a = (window_low - high) / rate;
  const double b = (window_high - low) / rate;
  return {std::min(a, b), std::max(a, b)};
}

/// Which track, where (`along`: its centre ahead of the car in our direction of travel), how
/// it moves and when it enters `stretch` (entry_s 0: it is in it now).
std::string arrivalText(const perception::Track& track, double along, double travel_sign,
                        double entry_s, double time_needed_s, const std::string& stretch) {
  const double nearest_ahead = along - 0.5 * track.length_m;
  const double nearest_behind = -(along + 0.5 * track.length_m);
  const std::string where = nearest_ahead > 0.0    ? metres(nearest_ahead) + " m ahead"
                            : nearest_behind > 0.0 ? metres(nearest_behind) + " m behind"
                                                   : "beside the car";
  const bool against = track.station_rate_m_s * travel_sign < 0.0;
  const std::string motion =
      track.speed() < kStandingSpeed_m_s
          ? "standing"
          : std::string(against ? "driving against our direction" : "driving with our direction") +
                " at " + metres(track.speed()) + " m/s";
  std::string text = "track " + std::to_string(track.id) + " (" + metres(track.length_m) + " x " +
                     metres(track.width_m) + " m";
  text += track.lane.empty() ? ", outside every lane" : ", in lane '" + track.lane + "'";
  text += ") " + where + ", " + motion;
  if (entry_s > 0.0) {
    return text + ", enters " + stretch + " in " + metres(entry_s) + " s, within the " +
           metres(time_needed_s) + " s needed";
  }
  return text + ", is in " + stretch;
}

}  // namespace

world::Result<PerceptionSettings> loadPerceptionSettings(const std::string& path) {
  const auto text = world::yaml_reader::readFile(path);
  if (!text) return world::Error{path + ": cannot open perception file"};
  return world::yaml_reader::readDocument<PerceptionSettings>(*text, path, readPerception);
}

perception::CurbMargin curbMargin(const PerceptionSettings& settings) {
  // Three standard deviations of the heading error: curb returns far ahead stay the curb
  // however the pose estimate drifts.
  const SensingNoise& noise = settings.sensing_noise;
  const double heading_error = noise.enabled ? 3.0 * noise.heading_std_rad : 0.0;
  return {settings.curb_margin_m, std::tan(heading_error)};
}

planning::CostmapSettings costmapSettings(const PerceptionSettings& settings) {
  planning::CostmapSettings costmap;
  costmap.obstacle_decay_s = settings.obstacle_decay_s;
  return costmap;
}

double shoulderInset(const planning::Costmap& costmap) {
  return costmap.footprintCover().radius_m + 2.0 * costmap.geometry().resolution;
}

RoadPerception::RoadPerception(world::Road road, world::LaneDirection own_direction,
                               world::VehicleParams vehicle, double shoulder_inset_m,
                               const PerceptionSettings& settings)
    : road_(std::move(road)),
      own_direction_(own_direction),
      vehicle_(vehicle),
      shoulder_inset_m_(shoulder_inset_m),
      settings_(settings),
      tracker_(road_, settings.tracker) {}

double RoadPerception::travelSign() const {
  return own_direction_ == world::LaneDirection::forward ? 1.0 : -1.0;
}

bool RoadPerception::oncomingOnTheRight() const {
  // Mean offsets, left of our direction of travel, of our lanes and of the oncoming ones.
  double ours = 0.0, oncoming = 0.0;
  int ours_count = 0, oncoming_count = 0;
  for (const world::Lane& lane : road_.lanes()) {
    const bool own = lane.direction == own_direction_;
    (own ? ours : oncoming) += lane.offset * travelSign();
    (own ? ours_count : oncoming_count) += 1;
  }
  return ours_count > 0 && oncoming_count > 0 && ours / ours_count > oncoming / oncoming_count;
}

double RoadPerception::ownShoulderLateral() const {
  // Left of our direction of travel is towards larger offsets when we drive forward.
  const bool larger_offsets = oncomingOnTheRight() == (travelSign() > 0.0);
  return larger_offsets ? road_.edgeLeft() - shoulder_inset_m_
                        : road_.edgeRight() + shoulder_inset_m_;
}

void RoadPerception::setScanHits(const Vec2& sensor, const std::vector<Vec2>& hits, double stamp_s,
                                 double range_m) {
  obstacle_points_ = perception::carriagewayReturns(road_, sensor, hits, curbMargin(settings_));
  sensor_ = sensor;
  range_m_ = range_m;
  // A clock that went back is a restarted simulation (the sim node's ~reset): its tracks
  // belong to the run before.
  if (tracker_.lastStamp() && stamp_s < *tracker_.lastStamp()) tracker_.reset();
  tracker_.update(sensor, obstacle_points_, stamp_s);
  tracks_ = tracker_.tracks();
}

std::vector<control::MovingObstacle> RoadPerception::movingObstacles(double time_s) const {
  std::vector<control::MovingObstacle> moving;
  for (const perception::Track& track : tracks_) {
    const bool fast = track.speed() >= settings_.moving_speed_m_s;
    const bool held = track.misses == 0 && track.hits >= settings_.moving_hits;
    const bool solid = std::max(track.length_m, track.width_m) >= kSingleReturnExtent_m;
    if (!fast || !held || !solid) continue;
    control::MovingObstacle obstacle;
    obstacle.track_id = track.id;
    obstacle.position = perception::predictedPosition(track, time_s - track.stamp_s);
    obstacle.velocity = track.velocity;
    obstacle.length_m = track.length_m;
    obstacle.width_m = track.width_m;
    obstacle.yaw_rad = track.heading_rad;
    // It follows the road's course: its speed along the road times the road's curvature there.
    const geometry::Polyline& centerline = road_.centerline();
    const double before = std::max(0.0, track.station_m - kCurvatureSpan_m);
    const double after = std::min(centerline.length(), track.station_m + kCurvatureSpan_m);
    if (after > before) {
      const double turn =
          geometry::normalizeAngle(centerline.headingAt(after) - centerline.headingAt(before));
      obstacle.yaw_rate_rad_s = track.station_rate_m_s * turn / (after - before);
    }
    moving.push_back(obstacle);
  }
  return moving;
}

std::optional<LaneInfo> RoadPerception::currentLane(const Pose2D& car) const {
  const auto match = road_.laneAt(geometry::position(car));
  if (!match) return std::nullopt;
  return LaneInfo{match->lane->id,
                  match->direction != own_direction_,
                  match->offset_from_center_m,
                  match->travel_heading_rad,
                  match->lane->width,
                  planning::inLaneTolerance(match->lane->width, vehicle_.width_m),
                  planning::sideOverLineOffset(match->lane->width, vehicle_.width_m)};
}

const world::Lane* RoadPerception::referenceLane(const Pose2D& car) const {
  const Vec2 position = geometry::position(car);
  if (const auto match = road_.laneAt(position)) return match->lane;
  const double lateral = road_.locate(position).lateral_m;
  const world::Lane* nearest = nullptr;
  for (const world::Lane& lane : road_.lanes()) {
    if (!nearest || std::abs(lane.offset - lateral) < std::abs(nearest->offset - lateral)) {
      nearest = &lane;
    }
  }
  return nearest;
}

const world::Lane* RoadPerception::laneNamed(const std::string& name, const Pose2D& car) const {
  if (const world::Lane* lane = road_.findLane(name)) return lane;
  const bool overtaking = name == "overtaking";
  if (name != "left" && name != "right" && !overtaking) return nullptr;
  const world::Lane* from = referenceLane(car);
  if (!from) return nullptr;
  const bool to_the_left = overtaking ? !oncomingOnTheRight() : name == "left";
  // Left of our direction of travel is towards larger offsets when we drive forward.
  const double side = (to_the_left ? 1.0 : -1.0) * travelSign();
  const world::Lane* beside = nullptr;
  for (const world::Lane& lane : road_.lanes()) {
    const double step = (lane.offset - from->offset) * side;
    if (step > 0.0 && (!beside || step < (beside->offset - from->offset) * side)) beside = &lane;
  }
  return beside;
}

std::optional<std::string> RoadPerception::resolveLane(const std::string& lane,
                                                       const Pose2D& car) const {
  const world::Lane* found = laneNamed(lane, car);
  if (!found) return std::nullopt;
  return found->id;
}

std::optional<LaneClearance> RoadPerception::isLaneClear(const std::string& lane, double ahead_m,
                                                         double behind_m, double time_needed_s,
                                                         const Pose2D& car) const {
  const world::Lane* target = road_.findLane(lane);
  if (!target) return std::nullopt;
  const double sign = travelSign();
  const double car_station = road_.locate(geometry::position(car)).station_m;
  const std::string stretch =
      "the stretch from " + metres(behind_m) + " m behind to " + metres(ahead_m) + " m ahead";

  // The track that reaches the stretch first, in our direction of travel (ahead positive).
  const perception::Track* first = nullptr;
  double first_entry_s = 0.0;
  for (const perception::Track& track : tracks_) {
    const bool moving = track.speed() >= kStandingSpeed_m_s;
    const double along = (track.station_m - car_station) * sign;
    const double along_rate = moving ? track.station_rate_m_s * sign : 0.0;
    const double across_rate = moving && std::abs(track.lateral_rate_m_s) >= kStandingSpeed_m_s
                                   ? track.lateral_rate_m_s
                                   : 0.0;
    const auto [along_start, along_end] = overlapTimes(
        along - 0.5 * track.length_m, along + 0.5 * track.length_m, along_rate, -behind_m, ahead_m);
    const auto [across_start, across_end] =
        overlapTimes(track.lateral_m - 0.5 * track.width_m, track.lateral_m + 0.5 * track.width_m,
                     across_rate, target->rightEdge(), target->leftEdge());
    const double entry = std::max({0.0, along_start, across_start});
    if (entry > std::min({time_needed_s, along_end, across_end})) continue;
    if (!first || entry < first_entry_s) {
      first = &track;
      first_entry_s = entry;
    }
  }
  if (first) {
    return LaneClearance{false, "lane '" + lane + "' is not clear: " +
                                    arrivalText(*first, (first->station_m - car_station) * sign,
                                                sign, first_entry_s, time_needed_s, stretch)};
  }
  for (const Vec2& point : obstacle_points_) {
    const auto match = road_.laneAt(point);
    if (!match || match->lane != target) continue;
    const double along = (match->station_m - car_station) * sign;
    if (along <= ahead_m && along >= -behind_m) {
      return LaneClearance{
          false, "lane '" + lane + "' is not clear: an untracked return " +
                     (along >= 0.0 ? metres(along) + " m ahead" : metres(-along) + " m behind") +
                     " is in " + stretch};
    }
  }
  return LaneClearance{true, ""};
}

bool RoadPerception::isCorridorBlocked(const Pose2D& car, double distance_m, bool backwards) const {
  const geometry::BoxFootprint footprint = vehicle_.footprint();
  const double half_width = 0.5 * vehicle_.width_m + settings_.corridor_margin_m;
  for (const Vec2& point : obstacle_points_) {
    const Vec2 local = geometry::toLocal(car, point);
    const double beyond =
        backwards ? -local.x() - footprint.rearOffset() : local.x() - footprint.frontOffset();
    if (beyond >= 0.0 && beyond <= distance_m && std::abs(local.y()) <= half_width) return true;
  }
  return false;
}

std::optional<Pose2D> RoadPerception::lanePoseAhead(const std::string& lane, double ahead_m,
                                                    const Pose2D& car) const {
  const double sign = travelSign();
  double lateral = 0.0;
  if (lane == "shoulder") {
    lateral = ownShoulderLateral();
  } else if (const world::Lane* target = laneNamed(lane, car)) {
    lateral = target->offset;
  } else {
    return std::nullopt;
  }
  const double station = road_.locate(geometry::position(car)).station_m + sign * ahead_m;
  if (station < 0.0 || station > road_.length()) return std::nullopt;
  const Vec2 point = road_.centerline().offsetPoint(station, lateral);
  const double heading = road_.centerline().headingAt(station) + (sign > 0.0 ? 0.0 : geometry::kPi);
  return Pose2D{point.x(), point.y(), geometry::normalizeAngle(heading)};
}

std::optional<LaneBlockage> RoadPerception::laneBlockage(const std::string& lane, double from_m,
                                                         double to_m, const Pose2D& car) const {
  const world::Lane* target = laneNamed(lane, car);
  if (!target) return std::nullopt;
  const double car_station = road_.locate(geometry::position(car)).station_m;
  std::vector<double> ahead;
  for (const Vec2& point : obstacle_points_) {
    const auto match = road_.laneAt(point);
    if (!match || match->lane != target) continue;
    ahead.push_back((match->station_m - car_station) * travelSign());
  }
  std::sort(ahead.begin(), ahead.end());
  const auto first = std::find_if(ahead.begin(), ahead.end(),
                                  [&](double along) { return along >= from_m && along <= to_m; });
  if (first == ahead.end()) return std::nullopt;
  LaneBlockage blockage{target->id, *first, *first};
  for (auto it = std::next(first); it != ahead.end(); ++it) {
    if (*it - blockage.far_m > settings_.blockage_merge_gap_m) break;
    blockage.far_m = *it;
  }
  return blockage;
}

std::optional<double> RoadPerception::laneSeenFree(const std::string& lane, double from_m,
                                                   double to_m, const Pose2D& car) const {
  if (!laneNamed(lane, car)) return std::nullopt;
  // Sampled at a fraction of a car's length: traffic between two samples is hidden by
  // neither, and its own returns end the view there anyway.
  constexpr double kSampleStep_m = 1.0;
  const auto hides = [&](const Vec2& point) {
    const Vec2 sight = point - sensor_;
    const double length = sight.norm();
    if (length > range_m_) return true;
    if (length < 1e-6) return false;
    const Vec2 along = sight / length;
    return std::any_of(obstacle_points_.begin(), obstacle_points_.end(), [&](const Vec2& hit) {
      const Vec2 to_hit = hit - sensor_;
      const double distance = to_hit.dot(along);
      if (distance <= 0.0 || distance >= length - kSightLineWidth_m) return false;
      return std::abs(along.x() * to_hit.y() - along.y() * to_hit.x()) < kSightLineWidth_m;
    });
  };
  double seen = from_m;
  for (double ahead = from_m; ahead <= to_m; ahead += kSampleStep_m) {
    const auto pose = lanePoseAhead(lane, ahead, car);
    // Where the mapped road ends, nothing can come from beyond.
    if (!pose) return to_m;
    if (hides(geometry::position(*pose))) return seen;
    seen = ahead;
  }
  return to_m;
}

}  // namespace p2p::nav
