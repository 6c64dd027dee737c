#include "prompts_to_pavement/planning/road_costmap.hpp"

#include <algorithm>
#include <initializer_list>

#include "prompts_to_pavement/planning/distance_transform.hpp"
#include "prompts_to_pavement/planning/lane_fit.hpp"
#include "prompts_to_pavement/world/occupancy_grid.hpp"

namespace p2p::planning {
namespace {

/// The largest laneEdgeAllowance over the road's lanes driven in `direction`.
double edgeAllowance(const world::Road& road, world::LaneDirection direction,
                     const Footprint& footprint, const CircleCover& cover, double resolution_m) {
  double allowance = 0.0;
  for (const world::Lane& lane : road.lanes()) {
    if (lane.direction != direction) continue;
    allowance = std::max(allowance, laneEdgeAllowance(lane.width, footprint, cover, resolution_m));
  }
  return allowance;
}

/// Gives the cells of the classes `into` whose centres lie within `reach_m` of a cell of
/// `lane_class` that class: the lane's surface reaches that far beyond its edges.
void extendLanes(std::vector<CellClass>& classes, const GridGeometry& geometry,
                 CellClass lane_class, std::initializer_list<CellClass> into, double reach_m) {
  if (reach_m <= 0.0) return;
  std::vector<bool> is_lane(classes.size());
  for (std::size_t i = 0; i < classes.size(); ++i) is_lane[i] = classes[i] == lane_class;
  constexpr float kNoLane = 1e9f;
  const std::vector<float> cells =
      distanceTransform(is_lane, geometry.width, geometry.height, kNoLane);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    if (is_lane[i] || std::find(into.begin(), into.end(), classes[i]) == into.end()) continue;
    // A cell's centre lies half a cell beyond the edge of the lane cell next to it.
    if ((cells[i] - 0.5) * geometry.resolution <= reach_m) classes[i] = lane_class;
  }
}

}  // namespace

Footprint footprintOf(const world::VehicleParams& vehicle) {
  return {vehicle.length_m, vehicle.width_m, vehicle.rear_overhang_m};
}

Costmap makeRoadCostmap(const world::Road& road, double resolution_m, const Footprint& footprint,
                        const CostmapSettings& settings, world::LaneDirection own_direction,
                        double margin_m) {
  // The world's road rasteriser with one distinct value per surface yields the class grid.
  const bool forward_is_own = own_direction == world::LaneDirection::forward;
  world::RoadCellCosts surface_codes;
  surface_codes.forward_lane =
      static_cast<std::uint8_t>(forward_is_own ? CellClass::own_lane : CellClass::oncoming_lane);
  surface_codes.backward_lane =
      static_cast<std::uint8_t>(forward_is_own ? CellClass::oncoming_lane : CellClass::own_lane);
  surface_codes.shoulder = static_cast<std::uint8_t>(CellClass::shoulder);
  surface_codes.off_road = static_cast<std::uint8_t>(CellClass::off_road);
  const world::OccupancyGrid grid =
      world::rasterizeRoad(road, resolution_m, surface_codes, margin_m);

  GridGeometry geometry;
  geometry.origin_x = grid.origin().x();
  geometry.origin_y = grid.origin().y();
  geometry.resolution = grid.resolution();
  geometry.width = grid.width();
  geometry.height = grid.height();
  std::vector<CellClass> classes;
  classes.reserve(grid.data().size());
  for (std::uint8_t code : grid.data()) classes.push_back(static_cast<CellClass>(code));
  // Narrow lanes reach beyond their edges, so that the footprint test lets the car stand off
  // its lane's centre as far as it does in a wide lane (laneEdgeAllowance): our lanes into
  // the oncoming lanes and shoulders, the oncoming lanes (the pass lanes) into the shoulders.
  const CircleCover cover = coverWithCircles(footprint, settings.footprint_circles);
  const world::LaneDirection oncoming_direction =
      forward_is_own ? world::LaneDirection::backward : world::LaneDirection::forward;
  extendLanes(classes, geometry, CellClass::own_lane,
              {CellClass::oncoming_lane, CellClass::shoulder},
              edgeAllowance(road, own_direction, footprint, cover, resolution_m));
  extendLanes(classes, geometry, CellClass::oncoming_lane, {CellClass::shoulder},
              edgeAllowance(road, oncoming_direction, footprint, cover, resolution_m));
  return Costmap(geometry, std::move(classes), footprint, settings);
}

}  // namespace p2p::planning
