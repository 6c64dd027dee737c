#pragma once

#include <vector>

#include "prompts_to_pavement/geometry/vec2.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::perception {

struct ClusterSettings {
  /// Returns closer than this to each other (along and across the road) are one object.
  double gap_m = 1.0;
  /// Angle between neighbouring beams of the LiDAR (the simulator's: 360 beams on a circle).
  /// A surface along the road seen at a grazing angle returns points far apart (a truck's
  /// side seen from the next lane: one return every few metres): groups whose lateral extents
  /// overlap (within gap_m) beside the sensor are one object when the gap along the road
  /// between them spans less than this angle as the sensor sees it, so that no beam could
  /// fall into it (0: never). Groups in the sensor's own lateral band are never joined so.
  double beam_spacing_rad = 0.017453292519943295;
};

/// The returns of one object: a box aligned with the road around them.
struct Cluster {
  double station_min_m = 0.0;
  double station_max_m = 0.0;
  double lateral_min_m = 0.0;
  double lateral_max_m = 0.0;
  geometry::Vec2 centroid;  ///< mean of the returns, world
  geometry::Vec2 center;    ///< centre of the box, world
  double range_m = 0.0;     ///< from the sensor to the nearest return
  int point_count = 0;

  double length_m() const { return station_max_m - station_min_m; }
  double width_m() const { return lateral_max_m - lateral_min_m; }
};

/// Where a road user the tracker follows on its own is expected in a scan (its predicted box,
/// in the road's frame).
struct KnownExtent {
  double station_min_m = 0.0;
  double station_max_m = 0.0;
  double lateral_min_m = 0.0;
  double lateral_max_m = 0.0;
};

/// How close to the road's edges a return is taken for the curb or the verge, not an object:
/// `at_sensor_m` plus `per_metre` for each metre from the sensor, since a heading error of
/// the car's pose estimate moves a return sideways in proportion to its range.
struct CurbMargin {
  double at_sensor_m = 0.0;
  double per_metre = 0.0;
};

/// The points of `points` (returns seen from `sensor`) on the carriageway, in order: within
/// the road's ends and more than the curb margin inside its edges.
std::vector<geometry::Vec2> carriagewayReturns(const world::Road& road,
                                               const geometry::Vec2& sensor,
                                               const std::vector<geometry::Vec2>& points,
                                               const CurbMargin& curb_margin);

/// Groups world points (one scan's returns from `sensor`) into clusters in the road's frame;
/// clusters are ordered by their lowest station, then lateral offset. Groups that lie in two
/// different `separate` extents (road users tracked apart, e.g. two cyclists one behind the
/// other seen from just off their line) are not joined as one grazing surface: one scan
/// cannot tell a gap hidden behind the nearer one from a surface, the tracks can. Throws
/// std::invalid_argument when a setting is not positive.
std::vector<Cluster> clusterReturns(const world::Road& road, const geometry::Vec2& sensor,
                                    const std::vector<geometry::Vec2>& points,
                                    const ClusterSettings& settings = {},
                                    const std::vector<KnownExtent>& separate = {});

}  // namespace p2p::perception
