#include "prompts_to_pavement/control/path_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/planning/distance_transform.hpp"

namespace p2p::control {
namespace {

// The progress search looks this far along the path beyond the previous progress point.
constexpr double kProgressWindow_m = 15.0;

}  // namespace

PathTracker::PathTracker(planning::Path path, double field_resolution_m, double field_band_m)
    : path_(std::move(path)), band_m_(static_cast<float>(field_band_m)) {
  stations_.reserve(path_.poses.size());
  double station = 0.0;
  for (size_t i = 0; i < path_.poses.size(); ++i) {
    if (i > 0) {
      station += std::hypot(path_.poses[i].x - path_.poses[i - 1].x,
                            path_.poses[i].y - path_.poses[i - 1].y);
    }
    stations_.push_back(station);
  }
  if (!path_.poses.empty()) buildDistanceField(field_resolution_m);
}

void PathTracker::updateProgress(const geometry::Pose2D& pose) {
  if (path_.poses.empty()) return;
  const double window_end = stations_[progress_index_] + kProgressWindow_m;
  double best = std::numeric_limits<double>::infinity();
  size_t best_index = progress_index_;
  for (size_t i = progress_index_; i < path_.poses.size() && stations_[i] <= window_end; ++i) {
    const double distance = std::hypot(path_.poses[i].x - pose.x, path_.poses[i].y - pose.y);
    if (distance < best) {
      best = distance;
      best_index = i;
    }
  }
  progress_index_ = best_index;
}

geometry::Pose2D PathTracker::poseAt(double station_m) const {
  if (path_.poses.size() < 2) return path_.poses.empty() ? geometry::Pose2D{} : path_.poses[0];
  const double station = std::clamp(station_m, 0.0, stations_.back());
  const size_t upper = std::min<size_t>(
      path_.poses.size() - 1,
      std::max<size_t>(
          1, std::upper_bound(stations_.begin(), stations_.end(), station) - stations_.begin()));
  const geometry::Pose2D& a = path_.poses[upper - 1];
  const geometry::Pose2D& b = path_.poses[upper];
  const double span = stations_[upper] - stations_[upper - 1];
  const double t = span > 0.0 ? (station - stations_[upper - 1]) / span : 0.0;
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
          geometry::normalizeAngle(a.yaw + t * geometry::angleDifference(b.yaw, a.yaw))};
}

void PathTracker::buildDistanceField(double resolution_m) {
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min;
  double x_max = -x_min, y_max = -x_min;
  for (const geometry::Pose2D& pose : path_.poses) {
    x_min = std::min(x_min, pose.x);
    x_max = std::max(x_max, pose.x);
    y_min = std::min(y_min, pose.y);
    y_max = std::max(y_max, pose.y);
  }
  field_geometry_.resolution = resolution_m;
  field_geometry_.origin_x = x_min - band_m_;
  field_geometry_.origin_y = y_min - band_m_;
  field_geometry_.width = static_cast<int>(std::ceil((x_max - x_min + 2 * band_m_) / resolution_m));
  field_geometry_.height =
      static_cast<int>(std::ceil((y_max - y_min + 2 * band_m_) / resolution_m));
  // Rasterise the path densely enough that every cell it crosses becomes a source.
  std::vector<bool> on_path(field_geometry_.cellCount(), false);
  auto mark = [&](double x, double y) {
    const int ix = field_geometry_.cellX(x), iy = field_geometry_.cellY(y);
    if (field_geometry_.contains(ix, iy)) on_path[field_geometry_.index(ix, iy)] = true;
  };
  mark(path_.poses[0].x, path_.poses[0].y);
  for (size_t i = 1; i < path_.poses.size(); ++i) {
    const geometry::Pose2D& a = path_.poses[i - 1];
    const geometry::Pose2D& b = path_.poses[i];
    const int pieces = std::max(
        1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / (0.5 * resolution_m))));
    for (int k = 1; k <= pieces; ++k) {
      const double t = static_cast<double>(k) / pieces;
      mark(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
    }
  }
  distance_field_ =
      planning::distanceTransform(on_path, field_geometry_.width, field_geometry_.height, 1.0e6f);
  const float cell = static_cast<float>(resolution_m);
  for (float& value : distance_field_) value = std::min(value * cell, band_m_);
}

}  // namespace p2p::control
