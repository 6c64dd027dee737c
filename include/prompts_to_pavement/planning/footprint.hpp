#pragma once

#include <vector>

namespace p2p::planning {

/// The car's rectangle relative to its rear axle, which is the pose reference point.
struct Footprint {
  double length_m = 4.7;
  double width_m = 1.9;
  double rear_overhang_m = 0.9;  ///< distance from the rear bumper to the rear axle
};

/// Circles along the car's axis whose union contains the footprint rectangle: checking each
/// centre's clearance against the radius is a conservative, cheap footprint test.
struct CircleCover {
  std::vector<double> offsets_m;  ///< centre positions along the heading, from the rear axle
  double radius_m = 0.0;
};

/// Covers the rectangle, lengthened at the front by `extra_front_m`, with `count` circles.
CircleCover coverWithCircles(const Footprint& footprint, int count, double extra_front_m = 0.0);

}  // namespace p2p::planning
