#include "prompts_to_pavement/world/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "prompts_to_pavement/world/obstacle.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::world {

using geometry::Vec2;

OccupancyGrid::OccupancyGrid(Vec2 origin, double resolution_m, int width, int height,
                             std::uint8_t fill)
    : origin_(std::move(origin)),
      resolution_(resolution_m),
      width_(std::max(0, width)),
      height_(std::max(0, height)),
      cells_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), fill) {}

Cell OccupancyGrid::worldToCellUnchecked(const Vec2& point) const {
  return {static_cast<int>(std::floor((point.x() - origin_.x()) / resolution_)),
          static_cast<int>(std::floor((point.y() - origin_.y()) / resolution_))};
}

std::optional<Cell> OccupancyGrid::worldToCell(const Vec2& point) const {
  const Cell cell = worldToCellUnchecked(point);
  if (!contains(cell)) return std::nullopt;
  return cell;
}

Vec2 OccupancyGrid::cellCenter(const Cell& cell) const {
  return origin_ + resolution_ * Vec2(cell.x + 0.5, cell.y + 0.5);
}

std::uint8_t OccupancyGrid::valueAt(const Vec2& point, std::uint8_t outside) const {
  const auto cell = worldToCell(point);
  return cell ? at(*cell) : outside;
}

void OccupancyGrid::fill(std::uint8_t value) {
  std::fill(cells_.begin(), cells_.end(), value);
}

void OccupancyGrid::rasterizeBox(const geometry::OrientedBox& box, std::uint8_t value) {
  Vec2 low = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 high = -low;
  for (const Vec2& corner : box.corners()) {
    low = low.cwiseMin(corner);
    high = high.cwiseMax(corner);
  }
  const Cell first = worldToCellUnchecked(low);
  const Cell last = worldToCellUnchecked(high);
  for (int y = std::max(0, first.y); y <= std::min(height_ - 1, last.y); ++y) {
    for (int x = std::max(0, first.x); x <= std::min(width_ - 1, last.x); ++x) {
      const Cell cell{x, y};
      if (box.contains(cellCenter(cell))) set(cell, std::max(at(cell), value));
    }
  }
}

OccupancyGrid rasterizeRoad(const Road& road, double resolution_m, const RoadCellCosts& costs,
                            double margin_m) {
  Vec2 low = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 high = -low;
  for (const geometry::Polyline* edge : {&road.leftEdgeLine(), &road.rightEdgeLine()}) {
    for (const Vec2& point : edge->points()) {
      low = low.cwiseMin(point);
      high = high.cwiseMax(point);
    }
  }
  if (!std::isfinite(low.x())) return {};
  low -= Vec2::Constant(margin_m);
  high += Vec2::Constant(margin_m);
  // The tolerance keeps an exact multiple of the resolution from gaining a cell to rounding.
  const auto cellsOver = [resolution_m](double extent) {
    return static_cast<int>(std::ceil(extent / resolution_m - 1e-6));
  };
  const int width = cellsOver(high.x() - low.x());
  const int height = cellsOver(high.y() - low.y());
  OccupancyGrid grid(low, resolution_m, width, height, costs.off_road);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Cell cell{x, y};
      const Vec2 center = grid.cellCenter(cell);
      if (const auto lane = road.laneAt(center)) {
        grid.set(cell, lane->direction == LaneDirection::forward ? costs.forward_lane
                                                                 : costs.backward_lane);
      } else if (road.surfaceAt(center) == Surface::shoulder) {
        grid.set(cell, costs.shoulder);
      }
    }
  }
  return grid;
}

void rasterizeObstacles(OccupancyGrid& grid, const std::vector<Obstacle>& obstacles, double t,
                        std::uint8_t value) {
  for (const Obstacle& obstacle : obstacles) grid.rasterizeBox(obstacle.footprintAt(t), value);
}

}  // namespace p2p::world
