#include "prompts_to_pavement/geometry/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace p2p::geometry {

Polyline::Polyline(std::vector<Vec2> points) {
  for (const Vec2& point : points) {
    if (points_.empty() || (point - points_.back()).norm() > 1e-9) points_.push_back(point);
  }
  if (points_.size() < 2) {
    throw std::invalid_argument("Polyline: needs at least two distinct points");
  }
  stations_.reserve(points_.size());
  stations_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    stations_.push_back(stations_.back() + (points_[i] - points_[i - 1]).norm());
  }
}

std::size_t Polyline::segmentIndexAt(double station_m) const {
  // Index i of the segment [points_[i], points_[i + 1]] that contains the station.
  const auto upper = std::upper_bound(stations_.begin(), stations_.end(), station_m);
  const auto index = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, std::distance(stations_.begin(), upper) - 1));
  return std::min(index, points_.size() - 2);
}

Vec2 Polyline::pointAt(double station_m) const {
  if (empty()) return Vec2::Zero();
  const double s = std::clamp(station_m, 0.0, length());
  const std::size_t i = segmentIndexAt(s);
  const double segment_length = stations_[i + 1] - stations_[i];
  const double fraction = (s - stations_[i]) / segment_length;
  return points_[i] + fraction * (points_[i + 1] - points_[i]);
}

double Polyline::headingAt(double station_m) const {
  if (empty()) return 0.0;
  const std::size_t i = segmentIndexAt(station_m);
  const Vec2 d = points_[i + 1] - points_[i];
  return std::atan2(d.y(), d.x());
}

Vec2 Polyline::offsetPoint(double station_m, double lateral_m) const {
  const double heading = headingAt(station_m);
  return pointAt(station_m) + lateral_m * Vec2(-std::sin(heading), std::cos(heading));
}

PolylineProjection Polyline::project(const Vec2& point) const {
  PolylineProjection best;
  if (empty()) return best;
  double best_distance_sq = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vec2 d = points_[i + 1] - points_[i];
    const double segment_length = stations_[i + 1] - stations_[i];
    const double along =
        std::clamp((point - points_[i]).dot(d) / (segment_length * segment_length), 0.0, 1.0);
    const Vec2 closest = points_[i] + along * d;
    const double distance_sq = (point - closest).squaredNorm();
    if (distance_sq < best_distance_sq) {
      best_distance_sq = distance_sq;
      best.station_m = stations_[i] + along * segment_length;
      best.closest = closest;
      best.heading_rad = std::atan2(d.y(), d.x());
      // Beyond a vertex the side is taken from the segment's direction, which keeps the sign
      // right on both the inner and outer side of a bend.
      best.lateral_m = std::copysign(std::sqrt(distance_sq), cross(d, point - closest));
    }
  }
  return best;
}

Polyline Polyline::offset(double lateral_m) const {
  if (empty()) return {};
  std::vector<Vec2> shifted;
  shifted.reserve(points_.size());
  const auto normalOf = [this](std::size_t segment) {
    const Vec2 d = (points_[segment + 1] - points_[segment]).normalized();
    return Vec2(-d.y(), d.x());
  };
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (i == 0) {
      shifted.push_back(points_[i] + lateral_m * normalOf(0));
    } else if (i + 1 == points_.size()) {
      shifted.push_back(points_[i] + lateral_m * normalOf(i - 1));
    } else {
      // Mitre: the bisector of the adjacent normals, scaled so both offset lines stay parallel.
      const Vec2 n0 = normalOf(i - 1);
      const Vec2 n1 = normalOf(i);
      const Vec2 bisector = (n0 + n1).normalized();
      const double scale = 1.0 / std::max(0.2, bisector.dot(n0));
      shifted.push_back(points_[i] + lateral_m * scale * bisector);
    }
  }
  return Polyline(std::move(shifted));
}

}  // namespace p2p::geometry
