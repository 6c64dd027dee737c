#include "prompts_to_pavement/planning/lane_fit.hpp"

#include <algorithm>
#include <cmath>

namespace p2p::planning {

double inLaneTolerance(double lane_width_m, double car_width_m) {
  return std::min(sideOverLineOffset(lane_width_m, car_width_m), kMaxInLaneTolerance_m);
}

double sideOverLineOffset(double lane_width_m, double car_width_m) {
  return std::max(0.0, 0.25 * (lane_width_m - car_width_m));
}

double laneEdgeAllowance(double lane_width_m, const Footprint& footprint, const CircleCover& cover,
                         double resolution_m) {
  // A circle's centre falls anywhere in its cell, up to half a cell nearer the lane's edge.
  const double reach = cover.radius_m + (std::sqrt(2.0) + 0.5) * resolution_m;
  return std::max(0.0,
                  inLaneTolerance(lane_width_m, footprint.width_m) + reach - 0.5 * lane_width_m);
}

}  // namespace p2p::planning
