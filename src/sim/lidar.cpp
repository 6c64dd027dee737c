#include "prompts_to_pavement/sim/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::sim {

using geometry::Vec2;

std::vector<Vec2> LidarScan::hitPoints() const {
  std::vector<Vec2> points;
  points.reserve(ranges.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    if (!std::isfinite(ranges[i])) continue;
    const double angle =
        sensor_pose.yaw + angle_min_rad + static_cast<double>(i) * angle_increment_rad;
    points.push_back(geometry::position(sensor_pose) +
                     static_cast<double>(ranges[i]) * geometry::headingVector(angle));
  }
  return points;
}

Lidar::Lidar(const LidarConfig& config, std::uint64_t seed) : config_(config), rng_(seed) {}

namespace {

struct Segment {
  Vec2 a;
  Vec2 b;
};

double distanceToSegment(const Vec2& point, const Segment& segment) {
  const Vec2 d = segment.b - segment.a;
  const double along = std::clamp((point - segment.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (point - (segment.a + along * d)).norm();
}

}  // namespace

LidarScan Lidar::scan(const geometry::Pose2D& sensor_pose, const world::Road& road,
                      const std::vector<geometry::OrientedBox>& boxes, double stamp_s) {
  const Vec2 origin = geometry::position(sensor_pose);
  const double max_range = config_.max_range_m;

  // Only geometry that can be within range is tested per beam.
  std::vector<Segment> segments;
  for (const geometry::Polyline* edge : {&road.leftEdgeLine(), &road.rightEdgeLine()}) {
    const auto& points = edge->points();
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Segment segment{points[i], points[i + 1]};
      if (distanceToSegment(origin, segment) <= max_range) segments.push_back(segment);
    }
  }
  std::vector<const geometry::OrientedBox*> near_boxes;
  for (const geometry::OrientedBox& box : boxes) {
    if ((box.center - origin).norm() <= max_range + box.boundingRadius())
      near_boxes.push_back(&box);
  }

  LidarScan scan;
  scan.stamp_s = stamp_s;
  scan.sensor_pose = sensor_pose;
  scan.range_max_m = max_range;
  scan.period_s = config_.rate_hz > 0.0 ? 1.0 / config_.rate_hz : 0.0;
  const int beams = std::max(1, config_.beam_count);
  const bool is_full_circle = config_.fov_rad >= 2.0 * geometry::kPi - 1e-9;
  // A full circle must not repeat its first beam at the end.
  scan.angle_increment_rad =
      beams > 1 ? config_.fov_rad / (is_full_circle ? beams : beams - 1) : 0.0;
  scan.angle_min_rad = is_full_circle ? -geometry::kPi : -0.5 * config_.fov_rad;
  scan.ranges.resize(static_cast<std::size_t>(beams));

  std::normal_distribution<double> noise(0.0, config_.noise_std_m);
  std::bernoulli_distribution dropped(std::clamp(config_.dropout_probability, 0.0, 1.0));
  for (int i = 0; i < beams; ++i) {
    const Vec2 direction = geometry::headingVector(sensor_pose.yaw + scan.angle_min_rad +
                                                   i * scan.angle_increment_rad);
    double nearest = std::numeric_limits<double>::infinity();
    for (const geometry::OrientedBox* box : near_boxes) {
      if (const auto t =
              geometry::intersectRay(*box, origin, direction, std::min(nearest, max_range))) {
        nearest = *t;
      }
    }
    // The sensor on the roof sees a vehicle over a curb: a beam returns the curb only when
    // it meets no obstacle.
    if (!std::isfinite(nearest)) {
      for (const Segment& segment : segments) {
        if (const auto t = geometry::intersectRaySegment(origin, direction, segment.a, segment.b,
                                                         std::min(nearest, max_range))) {
          nearest = *t;
        }
      }
    }
    if (std::isfinite(nearest) && config_.noise_std_m > 0.0) {
      nearest = std::clamp(nearest + noise(rng_), 0.0, max_range);
    }
    if (std::isfinite(nearest) && config_.dropout_probability > 0.0 && dropped(rng_)) {
      nearest = std::numeric_limits<double>::infinity();
    }
    scan.ranges[static_cast<std::size_t>(i)] = static_cast<float>(nearest);
  }
  return scan;
}

}  // namespace p2p::sim
