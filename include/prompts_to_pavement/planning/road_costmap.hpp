#pragma once

#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/world/road.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::planning {

/// The footprint of the vehicle description (rear-axle reference).
Footprint footprintOf(const world::VehicleParams& vehicle);

/// A costmap over the road's bounding box plus `margin_m`, each cell classified by the
/// surface under its centre; lanes driven in `own_direction` are the car's own lanes.
Costmap makeRoadCostmap(const world::Road& road, double resolution_m, const Footprint& footprint,
                        const CostmapSettings& settings = {},
                        world::LaneDirection own_direction = world::LaneDirection::forward,
                        double margin_m = 2.0);

}  // namespace p2p::planning
