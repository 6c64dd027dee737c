#pragma once

#include <cmath>

namespace p2p::planning {

/// Placement of a row-major grid in the world: cell (ix, iy) covers
/// [origin_x + ix*resolution, origin_x + (ix+1)*resolution) and likewise in y.
struct GridGeometry {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 0.2;
  int width = 0;
  int height = 0;

  int cellCount() const { return width * height; }
  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  int cellX(double x) const { return static_cast<int>(std::floor((x - origin_x) / resolution)); }
  int cellY(double y) const { return static_cast<int>(std::floor((y - origin_y) / resolution)); }
  int index(int ix, int iy) const { return iy * width + ix; }
  double centerX(int ix) const { return origin_x + (ix + 0.5) * resolution; }
  double centerY(int iy) const { return origin_y + (iy + 0.5) * resolution; }
};

}  // namespace p2p::planning
