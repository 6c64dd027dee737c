#pragma once

#include <vector>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/planning/grid_geometry.hpp"
#include "prompts_to_pavement/planning/path.hpp"

namespace p2p::control {

/// The path being followed, prepared for the critics: arc length per pose, the car's
/// progress along it, poses at any arc length, and a grid of distances to the path for
/// cheap lookups from many samples.
class PathTracker {
 public:
  PathTracker() = default;
  /// `field_band_m`: the distance grid covers the path's bounding box plus this band and
  /// saturates at it.
  explicit PathTracker(planning::Path path, double field_resolution_m = 0.2,
                       double field_band_m = 5.0);

  bool empty() const { return path_.poses.empty(); }
  const planning::Path& path() const { return path_; }
  double length() const { return stations_.empty() ? 0.0 : stations_.back(); }
  const geometry::Pose2D& goal() const { return path_.poses.back(); }

  /// Moves the progress index to the path pose nearest to `pose`, searching a window ahead
  /// of the previous index (so a path that passes near itself is followed in order).
  void updateProgress(const geometry::Pose2D& pose);
  std::size_t progressIndex() const { return progress_index_; }
  double progressStation() const { return stations_.empty() ? 0.0 : stations_[progress_index_]; }
  double stationOf(std::size_t index) const { return stations_[index]; }

  /// Pose at arc length `station_m` (clamped to the path), interpolated between poses.
  geometry::Pose2D poseAt(double station_m) const;

  const planning::GridGeometry& fieldGeometry() const { return field_geometry_; }
  /// Metres to the nearest path point, saturated at the band (also off the grid).
  const std::vector<float>& distanceField() const { return distance_field_; }
  float fieldBand() const { return band_m_; }

 private:
  void buildDistanceField(double resolution_m);

  planning::Path path_;
  std::vector<double> stations_;
  std::size_t progress_index_ = 0;
  planning::GridGeometry field_geometry_;
  std::vector<float> distance_field_;
  float band_m_ = 5.0f;
};

}  // namespace p2p::control
