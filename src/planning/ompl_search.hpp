#pragma once

#include <optional>

#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/planning/path.hpp"
#include "prompts_to_pavement/planning/planner.hpp"

namespace p2p::planning {

struct OmplSearch {
  /// Unset when no exact solution was found.
  std::optional<Path> path;
  /// The wall-time safety net ended the search (or left it no time): the answer depends on
  /// the machine, not on the query alone.
  bool out_of_time = false;
};

/// RRTConnect in OMPL's Reeds-Shepp space over the costmap's grid, with the costmap's
/// footprint test as state validity, then OMPL's simplification (shortcuts, vertex
/// reduction, B-spline smoothing) and interpolation to the path spacing, within
/// `settings.ompl_max_iterations` iterations (or, as a safety net, `budget_s` of wall time).
OmplSearch planWithOmpl(const geometry::Pose2D& start, const geometry::Pose2D& goal,
                        const Costmap& costmap, const PlannerSettings& settings, double budget_s);

}  // namespace p2p::planning
