#pragma once

#include <optional>

#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/planning/path.hpp"
#include "prompts_to_pavement/planning/planner.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::planning {

/// Searches a lattice in road coordinates (station, lateral offset): stations every
/// lattice_station_step_m between start and goal, lateral levels at every lane centre, the
/// start and the goal; edges keep the level or move to another one along a quintic lateral
/// profile (zero curvature at both ends). The cheapest sequence is found by dynamic
/// programming over the stations; edges are checked against the costmap lazily, only when
/// they lie on the current best sequence, which is re-searched after each invalid edge.
/// A start heading against the centerline searches along the road described from its other
/// end (world::reversed), so the map's backward lanes plan as its forward ones do.
/// Returns nullopt when the query is not road-shaped (goal behind the start, headings
/// against the road) or no sequence is collision-free.
std::optional<Path> planOnLaneLattice(const geometry::Pose2D& start, const geometry::Pose2D& goal,
                                      const world::Road& road, const Costmap& costmap,
                                      const PlannerSettings& settings);

}  // namespace p2p::planning
