#pragma once

#include "prompts_to_pavement/planning/road_costmap.hpp"
#include "prompts_to_pavement/world/road.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p::planning::test {

/// The scenario files' road: a straight centerline along +x, the ego lane (forward) right
/// of it, the oncoming lane (backward) left of it, 3.5 m lanes and 1 m shoulders.
inline world::Road makeTwoLaneRoad(double length_m) {
  return world::Road(geometry::Polyline({{0.0, 0.0}, {length_m, 0.0}}),
                     {{"ego", -1.75, 3.5, world::LaneDirection::forward},
                      {"oncoming", 1.75, 3.5, world::LaneDirection::backward}},
                     1.0);
}

inline Costmap makeTwoLaneCostmap(const world::Road& road) {
  return makeRoadCostmap(road, 0.2, footprintOf(world::VehicleParams{}));
}

}  // namespace p2p::planning::test
