#include "prompts_to_pavement/control/collision_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/world/yaml_reader.hpp"

namespace p2p::control {

using geometry::Pose2D;

namespace {

using world::yaml_reader::FieldError;
using world::yaml_reader::MapReader;

/// Below this speed a command does not move the car.
constexpr double kStandstill_m_s = 1e-3;
/// Below this curvature an arc is taken as a straight line.
constexpr double kStraightCurvature = 1e-9;
/// The longest time between swept footprints, for the moving obstacles.
constexpr double kMaxTimeStep_s = 0.1;

double polygonArea(const std::vector<Vec2>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    twice += geometry::cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return 0.5 * std::abs(twice);
}

/// Even-odd rule; points on an edge may fall either way.
bool isInside(const std::vector<Vec2>& polygon, const Vec2& point) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > point.y()) != (b.y() > point.y()) &&
        point.x() < a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
  }
  return inside;
}

double farthestVertex(const std::vector<Vec2>& polygon) {
  double radius = 0.0;
  for (const Vec2& vertex : polygon) radius = std::max(radius, vertex.norm());
  return radius;
}

/// The pose `s_m` along the arc of curvature `curvature` from the origin facing +x
/// (s_m < 0 runs backwards along the same circle).
Pose2D poseAlongArc(double s_m, double curvature) {
  if (std::abs(curvature) < kStraightCurvature) return {s_m, 0.0, 0.0};
  const double turn = curvature * s_m;
  return {std::sin(turn) / curvature, (1.0 - std::cos(turn)) / curvature, turn};
}

std::string formatPoint(const Vec2& point) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << '(' << point.x() << ", " << point.y() << ')';
  return out.str();
}

std::vector<Vec2> readPolygon(const MapReader& reader, const std::string& key,
                              const std::vector<Vec2>& default_value) {
  if (!reader.has(key)) return default_value;
  const std::string field = reader.fieldOf(key);
  const int line = reader.lineOf(key);
  std::vector<Vec2> polygon;
  const auto vertices = world::yaml_reader::toSequence(reader.required(key), field, line);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::string vertex_field = world::yaml_reader::indexed(field, i);
    const int vertex_line = world::yaml_reader::lineOf(vertices[i], line);
    const auto xy = world::yaml_reader::toSequence(vertices[i], vertex_field, vertex_line);
    if (xy.size() != 2) throw FieldError{vertex_line, vertex_field, "expected a vertex [x, y]"};
    polygon.emplace_back(world::yaml_reader::toNumber(xy[0], vertex_field + "[0]", vertex_line),
                         world::yaml_reader::toNumber(xy[1], vertex_field + "[1]", vertex_line));
  }
  if (polygon.size() < 3 || polygonArea(polygon) <= 0.0) {
    reader.fail(key,
                "expected a polygon of at least 3 [x, y] vertices (car frame, metres) "
                "enclosing an area");
  }
  return polygon;
}

CollisionMonitorSettings parseMonitorSettings(const YAML::Node& root) {
  CollisionMonitorSettings s;
  const MapReader top(root, "", 1,
                      {"stop_zone", "slowdown_zone", "slowdown_ratio", "approach", "episode_gap"});
  s.stop_zone = readPolygon(top, "stop_zone", s.stop_zone);
  s.slowdown_zone = readPolygon(top, "slowdown_zone", s.slowdown_zone);
  s.slowdown_ratio = top.numberWithin("slowdown_ratio", s.slowdown_ratio, 0.01, 1.0,
                                      "expected a factor in [0.01, 1]");
  s.episode_gap_s = top.nonNegativeNumber("episode_gap", s.episode_gap_s);
  if (auto r = top.section("approach",
                           {"horizon", "step", "footprint_margin", "stop_margin", "decel"})) {
    s.horizon_s = r->positiveNumber("horizon", s.horizon_s);
    s.step_m = r->numberWithin("step", s.step_m, 0.01, 1.0,
                               "expected metres in [0.01, 1] between swept footprints");
    s.footprint_margin_m = r->nonNegativeNumber("footprint_margin", s.footprint_margin_m);
    s.stop_margin_m = r->nonNegativeNumber("stop_margin", s.stop_margin_m);
    s.decel_m_s2 = r->positiveNumber("decel", s.decel_m_s2);
  }
  return s;
}

}  // namespace

const char* toString(InterventionKind kind) {
  switch (kind) {
    case InterventionKind::stop:
      return "stop";
    case InterventionKind::slowdown:
      return "slowdown";
    case InterventionKind::approach:
      return "approach";
  }
  return "unknown";
}

world::Result<CollisionMonitorSettings> loadCollisionMonitorSettings(const std::string& path) {
  const auto text = world::yaml_reader::readFile(path);
  if (!text) return world::Error{path + ": cannot open the collision monitor settings file"};
  return world::yaml_reader::readDocument<CollisionMonitorSettings>(*text, path,
                                                                    parseMonitorSettings);
}

std::optional<std::string> validate(const CollisionMonitorSettings& s) {
  if (s.stop_zone.size() < 3 || polygonArea(s.stop_zone) <= 0.0) {
    return "stop_zone: expected a polygon of at least 3 vertices enclosing an area";
  }
  if (s.slowdown_zone.size() < 3 || polygonArea(s.slowdown_zone) <= 0.0) {
    return "slowdown_zone: expected a polygon of at least 3 vertices enclosing an area";
  }
  if (!(s.slowdown_ratio > 0.0 && s.slowdown_ratio <= 1.0)) {
    return "slowdown_ratio: expected a factor in (0, 1]";
  }
  if (!(s.horizon_s > 0.0 && s.step_m > 0.0 && s.decel_m_s2 > 0.0)) {
    return "approach: horizon, step and decel must be positive";
  }
  if (s.footprint_margin_m < 0.0 || s.stop_margin_m < 0.0 || s.episode_gap_s < 0.0) {
    return "footprint_margin, stop_margin and episode_gap must not be negative";
  }
  return std::nullopt;
}

/// The first place along the command's path where the swept footprint meets something.
struct CollisionMonitor::Contact {
  double distance_m = 0.0;  ///< along the path, never more than the true distance
  double time_s = 0.0;
  std::string what;
};

double CollisionMonitor::sweepSpeed(const MonitorInput& input) const {
  return std::max(std::abs(input.command.v_m_s), std::abs(input.speed_m_s));
}

double CollisionMonitor::sweepLength(const MonitorInput& input) const {
  // At least as far as the car travels before it can stop, whichever speed it keeps.
  const double speed = sweepSpeed(input);
  const double braking_m = speed * speed / (2.0 * settings_.decel_m_s2);
  return std::max(speed * settings_.horizon_s, braking_m + settings_.stop_margin_m) +
         settings_.step_m;
}

CollisionMonitor::CollisionMonitor(const CollisionMonitorSettings& settings,
                                   const world::VehicleParams& vehicle)
    : settings_(settings), vehicle_(vehicle) {
  if (const auto problem = validate(settings)) {
    throw std::invalid_argument("collision monitor settings: " + *problem);
  }
}

std::optional<CollisionMonitor::Contact> CollisionMonitor::firstContact(
    const MonitorInput& input, const std::vector<Vec2>& local_points) const {
  const Command& command = input.command;
  const double direction = command.v_m_s > 0.0 ? 1.0 : -1.0;
  const double speed = sweepSpeed(input);
  const double length_m = sweepLength(input);
  // Fine enough in space for the returns and in time for the moving obstacles.
  const int steps = std::max(static_cast<int>(std::ceil(length_m / settings_.step_m)),
                             static_cast<int>(std::ceil(length_m / speed / kMaxTimeStep_s)));
  const double ds = length_m / steps;

  // The car's kinematics: the wheels turn from where they stand toward the command's
  // steering angle at the steering rate limit, and the car rolls along the resulting arcs.
  const double target_steering =
      std::clamp(std::atan(command.omega_rad_s * vehicle_.wheelbase_m / command.v_m_s),
                 -vehicle_.max_steering_rad, vehicle_.max_steering_rad);
  std::vector<Pose2D> poses(steps + 1);
  double steering = std::clamp(input.steering_rad.value_or(target_steering),
                               -vehicle_.max_steering_rad, vehicle_.max_steering_rad);
  for (int k = 1; k <= steps; ++k) {
    const double max_change = vehicle_.max_steering_rate_rad_s * ds / speed;
    steering += std::clamp(target_steering - steering, -max_change, max_change);
    const Pose2D step = poseAlongArc(direction * ds, std::tan(steering) / vehicle_.wheelbase_m);
    const Pose2D& from = poses[k - 1];
    const Vec2 at = geometry::toWorld(from, geometry::position(step));
    poses[k] = {at.x(), at.y(), from.yaw + step.yaw};
  }

  const geometry::BoxFootprint footprint = vehicle_.footprint();
  const double margin = settings_.footprint_margin_m;
  const double front = footprint.frontOffset() + margin;
  const double rear = -footprint.rearOffset() - margin;
  const double half_width = 0.5 * vehicle_.width_m + margin;
  const auto carAt = [&](const Pose2D& pose) {
    return geometry::OrientedBox{geometry::toWorld(pose, Vec2(0.5 * (front + rear), 0.0)), pose.yaw,
                                 front - rear, 2.0 * half_width};
  };
  // Only returns inside the bounds of every swept footprint can be met.
  Vec2 low = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 high = -low;
  for (const Pose2D& pose : poses) {
    for (const Vec2& corner : carAt(pose).corners()) {
      low = low.cwiseMin(corner);
      high = high.cwiseMax(corner);
    }
  }

  std::optional<Contact> best;
  const auto consider = [&](int step, const std::string& what) {
    // The contact lies between the previous footprint and this one.
    const double distance = (step - 1) * ds;
    if (!best || distance < best->distance_m) best = Contact{distance, distance / speed, what};
  };
  const auto inFootprint = [&](const Pose2D& pose, const Vec2& point) {
    const Vec2 q = geometry::toLocal(pose, point);
    return q.x() >= rear && q.x() <= front && std::abs(q.y()) <= half_width;
  };
  for (const Vec2& point : local_points) {
    const bool within =
        (point.array() >= low.array()).all() && (point.array() <= high.array()).all();
    if (!within || inFootprint(poses[0], point)) continue;
    const int limit = best ? static_cast<int>(std::ceil(best->distance_m / ds)) + 1 : steps;
    for (int k = 1; k <= limit; ++k) {
      if (inFootprint(poses[k], point)) {
        consider(k, "a scan return at " + formatPoint(geometry::toWorld(input.pose, point)));
        break;
      }
    }
  }

  for (std::size_t i = 0; i < input.moving_obstacles.size(); ++i) {
    const MovingObstacle& obstacle = input.moving_obstacles[i];
    const auto boxAt = [&](double t_s) {
      return geometry::OrientedBox{geometry::toLocal(input.pose, obstacle.predictedPosition(t_s)),
                                   obstacle.predictedYaw(t_s) - input.pose.yaw, obstacle.length_m,
                                   obstacle.width_m};
    };
    if (geometry::overlaps(carAt(poses[0]), boxAt(0.0))) continue;
    for (int k = 1; k <= steps; ++k) {
      if (geometry::overlaps(carAt(poses[k]), boxAt(k * ds / speed))) {
        std::ostringstream what;
        what << std::fixed << std::setprecision(1) << "moving obstacle " << i << " (at "
             << formatPoint(obstacle.position) << ", " << obstacle.velocity.norm() << " m/s)";
        consider(k, what.str());
        break;
      }
    }
  }
  return best;
}

MonitorDecision CollisionMonitor::check(const MonitorInput& input) const {
  const Command& command = input.command;
  MonitorDecision decision{command, std::nullopt, ""};
  const double requested = std::abs(command.v_m_s);
  if (requested < kStandstill_m_s) return decision;
  const bool forward = command.v_m_s > 0.0;

  const geometry::BoxFootprint footprint = vehicle_.footprint();
  const double corner = std::hypot(
      std::max(footprint.frontOffset(), footprint.rearOffset()) + settings_.footprint_margin_m,
      0.5 * vehicle_.width_m + settings_.footprint_margin_m);
  const double reach = std::max({sweepLength(input) + corner, farthestVertex(settings_.stop_zone),
                                 farthestVertex(settings_.slowdown_zone)});
  std::vector<Vec2> local_points;
  for (const Vec2& point : input.scan_points) {
    const Vec2 local = geometry::toLocal(input.pose, point);
    if (local.squaredNorm() <= reach * reach) local_points.push_back(local);
  }

  // A zone acts on the returns on the side of the footprint's centre the car moves toward;
  // the nearest one names the intervention.
  const auto nearestInZone = [&](const std::vector<Vec2>& zone) -> std::optional<Vec2> {
    std::optional<Vec2> nearest;
    double nearest_gap = std::numeric_limits<double>::infinity();
    for (const Vec2& point : local_points) {
      const double ahead =
          forward ? point.x() - footprint.center_forward_m : footprint.center_forward_m - point.x();
      if (ahead <= 0.0 || !isInside(zone, point)) continue;
      if (ahead < nearest_gap) {
        nearest_gap = ahead;
        nearest = point;
      }
    }
    return nearest;
  };
  const auto describeZonePoint = [&](const Vec2& point) {
    const double gap =
        forward ? point.x() - footprint.frontOffset() : -point.x() - footprint.rearOffset();
    std::ostringstream out;
    out << std::fixed << std::setprecision(2) << "a scan return at "
        << formatPoint(geometry::toWorld(input.pose, point)) << ", ";
    if (gap < 0.0) {
      out << "beside the car";
    } else {
      out << gap << " m " << (forward ? "ahead of the front bumper" : "behind the rear bumper");
    }
    return out.str();
  };
  std::ostringstream commanded;
  commanded << std::fixed << std::setprecision(2) << "(" << command.v_m_s << " m/s, "
            << command.omega_rad_s << " rad/s)";
  std::ostringstream why;
  why << std::fixed << std::setprecision(2);

  if (const auto point = nearestInZone(settings_.stop_zone)) {
    why << describeZonePoint(*point) << ", is in the stop zone: " << commanded.str() << " stopped";
    return {Command{}, InterventionKind::stop, why.str()};
  }

  double allowed = requested;
  std::optional<InterventionKind> kind;
  if (const auto contact = firstContact(input, local_points)) {
    const double room = std::max(0.0, contact->distance_m - settings_.stop_margin_m);
    const double approach_limit = std::sqrt(2.0 * settings_.decel_m_s2 * room);
    if (approach_limit < allowed) {
      allowed = approach_limit;
      kind = InterventionKind::approach;
      why << "the commanded path meets " << contact->what << " after " << contact->distance_m
          << " m (" << contact->time_s << " s); braking at " << settings_.decel_m_s2
          << " m/s^2 allows " << approach_limit << " m/s, commanded " << commanded.str();
    }
  }
  if (const auto point = nearestInZone(settings_.slowdown_zone)) {
    const double slowdown_limit = settings_.slowdown_ratio * requested;
    if (slowdown_limit < allowed) {
      allowed = slowdown_limit;
      kind = InterventionKind::slowdown;
      why.str("");
      why << describeZonePoint(*point) << ", is in the slowdown zone: " << commanded.str()
          << " scaled by " << settings_.slowdown_ratio;
    }
  }
  if (!kind) return decision;
  const double scale = allowed / requested;
  return {Command{command.v_m_s * scale, command.omega_rad_s * scale}, kind, why.str()};
}

Command CollisionMonitor::limit(const MonitorInput& input) {
  const MonitorDecision decision = check(input);
  if (!decision.kind) return decision.command;
  const bool continues = !interventions_.empty() && interventions_.back().kind == *decision.kind &&
                         input.time_s - last_change_s_ <= settings_.episode_gap_s;
  if (!continues) {
    interventions_.push_back({*decision.kind, decision.reason, input.pose, input.time_s,
                              input.command, decision.command});
  }
  last_change_s_ = input.time_s;
  return decision.command;
}

}  // namespace p2p::control
