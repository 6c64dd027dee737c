#include "prompts_to_pavement/planning/road_costmap.hpp"

#include "prompts_to_pavement/world/occupancy_grid.hpp"

namespace p2p::planning {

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
  return Costmap(geometry, std::move(classes), footprint, settings);
}

}  // namespace p2p::planning
