#pragma once

#include <vector>

#include "prompts_to_pavement/planning/grid_geometry.hpp"

namespace p2p::control {

/// Nearest-cell reads of a row-major float grid from float world coordinates, with a fixed
/// value off the grid: the inner loop of the grid-reading critics. A batch of reads takes
/// the cell indices of all points first, in a loop the compiler vectorises (cellOf is
/// branch-free), then the loads (plain SSE2 has no gather; the AVX2 and AVX-512 clones of a
/// P2P_BATCH_LOOP function gather them).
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
        stride_(static_cast<float>(geometry.width)),
        outside_(outside) {}

  /// The cell index of (x, y), -1 off the grid. SSE2 has no 32-bit integer multiply, so the
  /// row offset is formed in float (exact below 2^24 cells); the off-grid case is a bit
  /// mask, not a branch.
  int cellOf(float x, float y) const {
    const float fx = (x - origin_x_) * inverse_resolution_;
    const float fy = (y - origin_y_) * inverse_resolution_;
    const int inside = (fx >= 0.0f) & (fy >= 0.0f) & (fx < width_) & (fy < height_);
    const int cell = static_cast<int>(static_cast<float>(static_cast<int>(fy)) * stride_ +
                                      static_cast<float>(static_cast<int>(fx)));
    return (cell & -inside) | (inside - 1);
  }

  /// The value of a cell from cellOf.
  float valueAt(int cell) const {
    const float value = values_[cell < 0 ? 0 : cell];
    return cell < 0 ? outside_ : value;
  }

 private:
  const float* values_;
  float origin_x_, origin_y_, inverse_resolution_, width_, height_, stride_;
  float outside_;
};

}  // namespace p2p::control
