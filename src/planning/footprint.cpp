#include "prompts_to_pavement/planning/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace p2p::planning {

CircleCover coverWithCircles(const Footprint& footprint, int count, double extra_front_m) {
  const int circles = std::max(1, count);
  const double length = footprint.length_m + extra_front_m;
  const double segment = length / circles;
  CircleCover cover;
  // Each circle circumscribes one of `circles` equal slices of the rectangle.
  cover.radius_m = std::hypot(0.5 * segment, 0.5 * footprint.width_m);
  for (int i = 0; i < circles; ++i) {
    cover.offsets_m.push_back(-footprint.rear_overhang_m + (i + 0.5) * segment);
  }
  return cover;
}

}  // namespace p2p::planning
