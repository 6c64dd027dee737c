#pragma once

#include "prompts_to_pavement/planning/footprint.hpp"

namespace p2p::planning {

// How the car fits a lane: the in-lane tolerances and the lane policy's margin at a lane's
// edges follow from the lane's width and the car's footprint (config/vehicle.yaml), so that a
// 2.75 m lane and a 3.75 m one are driven alike.

/// The largest in-lane tolerance: a 1.9 m car in a 3.5 m lane counts as back in it within
/// 0.3 m of the centre.
inline constexpr double kMaxInLaneTolerance_m = 0.3;

/// How far the car's reference point may lie from its lane's centre and still count as in
/// the lane (back from a pass, able to plan under keep_lane): sideOverLineOffset, at most
/// kMaxInLaneTolerance_m.
double inLaneTolerance(double lane_width_m, double car_width_m);

/// How far from its lane's centre the car may lie before its side may be over the lane line
/// (its cover, the controller's wander): half the room the lane leaves beside the car on each
/// side (0.4 m for a 1.9 m car in a 3.5 m lane).
double sideOverLineOffset(double lane_width_m, double car_width_m);

/// How far beyond its edges a lane's surface reaches in a costmap of `resolution_m` cells
/// whose footprint test uses `cover`: far enough that the car, its reference point within
/// inLaneTolerance of the lane's centre, passes the test. The cover's circles reach beyond
/// the car's sides, the clearance field gives up √2 cells to its discretisation and a
/// circle's centre falls anywhere in its cell. Only cells whose centres lie within the
/// allowance take the lane's class, so a 3.5 m lane (0.05 m for the 1.9 m car at 0.2 m
/// cells, less than half a cell) keeps its edges where the map has them. The car's body
/// itself stays inside the lane wherever the test lets it stand.
double laneEdgeAllowance(double lane_width_m, const Footprint& footprint, const CircleCover& cover,
                         double resolution_m);

}  // namespace p2p::planning
