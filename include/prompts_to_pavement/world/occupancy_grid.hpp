#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/geometry/vec2.hpp"

namespace p2p::world {

class Road;
struct Obstacle;

/// Cell values follow the costmap_2d / Nav2 convention.
namespace cost {
inline constexpr std::uint8_t kFree = 0;
inline constexpr std::uint8_t kInscribed = 253;
inline constexpr std::uint8_t kLethal = 254;
inline constexpr std::uint8_t kUnknown = 255;
}  // namespace cost

struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell& other) const { return x == other.x && y == other.y; }
};

/// A row-major grid of 8-bit cells. `origin` is the world position of the outer corner of
/// cell (0, 0); cell (x, y) covers [origin + (x, y) * res, origin + (x + 1, y + 1) * res).
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(geometry::Vec2 origin, double resolution_m, int width, int height,
                std::uint8_t fill = cost::kFree);

  const geometry::Vec2& origin() const { return origin_; }
  double resolution() const { return resolution_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& data() const { return cells_; }
  std::vector<std::uint8_t>& data() { return cells_; }

  bool contains(const Cell& cell) const {
    return cell.x >= 0 && cell.y >= 0 && cell.x < width_ && cell.y < height_;
  }
  /// The cell containing a world point, nullopt outside the grid.
  std::optional<Cell> worldToCell(const geometry::Vec2& point) const;
  /// The cell index a world point falls in, without bounds checking (may be outside).
  Cell worldToCellUnchecked(const geometry::Vec2& point) const;
  geometry::Vec2 cellCenter(const Cell& cell) const;

  std::uint8_t at(const Cell& cell) const { return cells_[index(cell)]; }
  void set(const Cell& cell, std::uint8_t value) { cells_[index(cell)] = value; }
  /// Value at a world point; `outside` when it is not on the grid.
  std::uint8_t valueAt(const geometry::Vec2& point, std::uint8_t outside = cost::kLethal) const;
  void fill(std::uint8_t value);

  /// Raises every cell whose centre lies inside `box` to at least `value`.
  void rasterizeBox(const geometry::OrientedBox& box, std::uint8_t value = cost::kLethal);

 private:
  std::size_t index(const Cell& cell) const {
    return static_cast<std::size_t>(cell.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(cell.x);
  }

  geometry::Vec2 origin_ = geometry::Vec2::Zero();
  double resolution_ = 1.0;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> cells_;
};

/// Cost of each road surface in a rasterised road (cell centre decides). The defaults give
/// a keep_lane map: our-direction lanes free, oncoming lanes, shoulders and off-road lethal.
struct RoadCellCosts {
  std::uint8_t forward_lane = cost::kFree;
  std::uint8_t backward_lane = cost::kLethal;
  std::uint8_t shoulder = cost::kLethal;
  std::uint8_t off_road = cost::kLethal;
};

/// A grid at `resolution_m` covering the road's bounding box plus `margin_m`, every cell
/// set from the surface under its centre.
OccupancyGrid rasterizeRoad(const Road& road, double resolution_m, const RoadCellCosts& costs = {},
                            double margin_m = 2.0);

/// Marks the footprints of `obstacles` at sim time `t` as `value` (max-combined).
void rasterizeObstacles(OccupancyGrid& grid, const std::vector<Obstacle>& obstacles, double t,
                        std::uint8_t value = cost::kLethal);

}  // namespace p2p::world
