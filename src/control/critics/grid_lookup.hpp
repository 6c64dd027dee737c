#pragma once

#include <vector>

#include "prompts_to_pavement/planning/grid_geometry.hpp"

namespace p2p::control {

/// Nearest-cell reads of a row-major float grid from float world coordinates, with a fixed
/// value off the grid: the inner loop of the grid-reading critics.
class GridLookup {
 public:
  GridLookup(const std::vector<float>& values, const planning::GridGeometry& geometry,
             float outside)
      : values_(values.data()),
        origin_x_(static_cast<float>(geometry.origin_x)),
        origin_y_(static_cast<float>(geometry.origin_y)),
        inverse_resolution_(static_cast<float>(1.0 / geometry.resolution)),
        width_(static_cast<float>(geometry.width)),
        height_(static_cast<float>(geometry.height)),
        stride_(geometry.width),
        outside_(outside) {}

  float operator()(float x, float y) const {
    const float fx = (x - origin_x_) * inverse_resolution_;
    const float fy = (y - origin_y_) * inverse_resolution_;
    if (!(fx >= 0.0f && fy >= 0.0f && fx < width_ && fy < height_)) return outside_;
    return values_[static_cast<int>(fy) * stride_ + static_cast<int>(fx)];
  }

 private:
  const float* values_;
  float origin_x_, origin_y_, inverse_resolution_, width_, height_;
  int stride_;
  float outside_;
};

}  // namespace p2p::control
