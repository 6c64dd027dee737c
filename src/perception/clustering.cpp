#include "prompts_to_pavement/perception/clustering.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace p2p::perception {
namespace {

using geometry::Vec2;

struct DisjointSets {
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  bool join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
  std::vector<std::size_t> parent;
};

struct RoadReturn {
  double station_m;
  double lateral_m;
  Vec2 world;
};

std::int64_t cellKey(std::int64_t along, std::int64_t across) {
  return (along << 32) ^ (across & 0xffffffff);
}

void addToCluster(Cluster& cluster, const RoadReturn& point, double range_m) {
  if (cluster.point_count == 0) {
    cluster.station_min_m = cluster.station_max_m = point.station_m;
    cluster.lateral_min_m = cluster.lateral_max_m = point.lateral_m;
    cluster.centroid = Vec2::Zero();
    cluster.range_m = range_m;
  }
  cluster.station_min_m = std::min(cluster.station_min_m, point.station_m);
  cluster.station_max_m = std::max(cluster.station_max_m, point.station_m);
  cluster.lateral_min_m = std::min(cluster.lateral_min_m, point.lateral_m);
  cluster.lateral_max_m = std::max(cluster.lateral_max_m, point.lateral_m);
  cluster.centroid += point.world;
  cluster.range_m = std::min(cluster.range_m, range_m);
  ++cluster.point_count;
}

/// Extends `into` by `from` (both built by addToCluster; centroids still sums).
void mergeCluster(Cluster& into, const Cluster& from) {
  into.station_min_m = std::min(into.station_min_m, from.station_min_m);
  into.station_max_m = std::max(into.station_max_m, from.station_max_m);
  into.lateral_min_m = std::min(into.lateral_min_m, from.lateral_min_m);
  into.lateral_max_m = std::max(into.lateral_max_m, from.lateral_max_m);
  into.centroid += from.centroid;
  into.range_m = std::min(into.range_m, from.range_m);
  into.point_count += from.point_count;
}

/// The sensor's place in road coordinates.
struct SensorOnRoad {
  double station_m = 0.0;
  double lateral_m = 0.0;
};

bool isOneSurface(const Cluster& a, const Cluster& b, const SensorOnRoad& sensor,
                  const ClusterSettings& settings) {
  const double band_low = std::max(a.lateral_min_m, b.lateral_min_m);
  const double band_high = std::min(a.lateral_max_m, b.lateral_max_m);
  if (band_low - band_high >= settings.gap_m) return false;
  const Cluster& nearer_start = a.station_min_m <= b.station_min_m ? a : b;
  const Cluster& farther_start = &nearer_start == &a ? b : a;
  const double gap_begin_m = nearer_start.station_max_m;
  const double gap_end_m = farther_start.station_min_m;
  // Side by side along the road with touching lateral bands: one object.
  if (gap_end_m <= gap_begin_m) return true;
  // Groups one after the other on the sensor's own line face it: its beams hit them head on,
  // nothing grazes, and they are two objects (a truck behind the car and a bus ahead in its
  // lane, two cyclists one behind the other), however far apart beams fall at their range.
  if (sensor.lateral_m >= band_low && sensor.lateral_m <= band_high) return false;
  // The returns of the shared band nearest to the sensor are the grazing surface; hits of
  // neighbouring beams fall about range^2 * spacing / lateral distance apart on it. A gap
  // joins when it is below that spacing at the farther group's range and also spans less than
  // two beam spacings as the sensor sees it, so that no beam can have passed through it: the
  // side of a truck just passed and a bus far ahead in its lane stay two objects.
  const double lateral_distance = std::max(
      settings.gap_m, sensor.lateral_m > band_high ? sensor.lateral_m - band_high
                                                   : std::max(0.0, band_low - sensor.lateral_m));
  const double range = std::max(a.range_m, b.range_m);
  if (gap_end_m - gap_begin_m >= range * range * settings.beam_spacing_rad / lateral_distance) {
    return false;
  }
  const double angle_span = std::abs(std::atan2(lateral_distance, gap_begin_m - sensor.station_m) -
                                     std::atan2(lateral_distance, gap_end_m - sensor.station_m));
  return angle_span < 2.0 * settings.beam_spacing_rad;
}

/// The index of the extent in `separate` that the group lies in (the one nearest to its
/// centre among those it overlaps), or -1.
int knownExtentOf(const Cluster& group, const std::vector<KnownExtent>& separate) {
  int nearest = -1;
  double nearest_distance = 0.0;
  const double station = 0.5 * (group.station_min_m + group.station_max_m);
  const double lateral = 0.5 * (group.lateral_min_m + group.lateral_max_m);
  for (std::size_t i = 0; i < separate.size(); ++i) {
    const KnownExtent& known = separate[i];
    const bool overlaps =
        group.station_max_m >= known.station_min_m && group.station_min_m <= known.station_max_m &&
        group.lateral_max_m >= known.lateral_min_m && group.lateral_min_m <= known.lateral_max_m;
    if (!overlaps) continue;
    const double distance = std::hypot(station - 0.5 * (known.station_min_m + known.station_max_m),
                                       lateral - 0.5 * (known.lateral_min_m + known.lateral_max_m));
    if (nearest < 0 || distance < nearest_distance) {
      nearest = static_cast<int>(i);
      nearest_distance = distance;
    }
  }
  return nearest;
}

}  // namespace

std::vector<Vec2> carriagewayReturns(const world::Road& road, const Vec2& sensor,
                                     const std::vector<Vec2>& points,
                                     const CurbMargin& curb_margin) {
  std::vector<Vec2> kept;
  for (const Vec2& point : points) {
    const auto at = road.locate(point);
    if (at.station_m <= 0.0 || at.station_m >= road.length()) continue;
    const double margin = curb_margin.at_sensor_m + curb_margin.per_metre * (point - sensor).norm();
    if (at.lateral_m > road.edgeRight() + margin && at.lateral_m < road.edgeLeft() - margin) {
      kept.push_back(point);
    }
  }
  return kept;
}

std::vector<Cluster> clusterReturns(const world::Road& road, const Vec2& sensor,
                                    const std::vector<Vec2>& points,
                                    const ClusterSettings& settings,
                                    const std::vector<KnownExtent>& separate) {
  if (!(settings.gap_m > 0.0) || !(settings.beam_spacing_rad >= 0.0)) {
    throw std::invalid_argument(
        "ClusterSettings: gap_m must be positive and beam_spacing_rad not negative");
  }
  std::vector<RoadReturn> returns;
  returns.reserve(points.size());
  for (const Vec2& point : points) {
    const auto at = road.locate(point);
    returns.push_back({at.station_m, at.lateral_m, point});
  }

  // Returns within gap_m of each other are linked through a grid of gap_m cells: only the 3x3
  // cells around a return can hold its neighbours.
  std::vector<std::pair<std::int64_t, std::size_t>> cells(returns.size());
  auto cellOf = [&](double value) {
    return static_cast<std::int64_t>(std::floor(value / settings.gap_m));
  };
  for (std::size_t i = 0; i < returns.size(); ++i) {
    cells[i] = {cellKey(cellOf(returns[i].station_m), cellOf(returns[i].lateral_m)), i};
  }
  std::sort(cells.begin(), cells.end());
  DisjointSets linked(returns.size());
  const double gap_squared = settings.gap_m * settings.gap_m;
  for (const RoadReturn& point : returns) {
    const std::size_t self = static_cast<std::size_t>(&point - returns.data());
    const std::int64_t along = cellOf(point.station_m);
    const std::int64_t across = cellOf(point.lateral_m);
    for (std::int64_t da = -1; da <= 1; ++da) {
      for (std::int64_t dc = -1; dc <= 1; ++dc) {
        const std::int64_t key = cellKey(along + da, across + dc);
        auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(key, std::size_t{0}));
        for (; it != cells.end() && it->first == key; ++it) {
          if (it->second <= self) continue;
          const RoadReturn& other = returns[it->second];
          const double ds = other.station_m - point.station_m;
          const double dl = other.lateral_m - point.lateral_m;
          if (ds * ds + dl * dl < gap_squared) linked.join(self, it->second);
        }
      }
    }
  }

  std::vector<Cluster> groups;
  std::vector<int> group_of(returns.size(), -1);
  for (std::size_t i = 0; i < returns.size(); ++i) {
    const std::size_t root = linked.find(i);
    if (group_of[root] < 0) {
      group_of[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    addToCluster(groups[group_of[root]], returns[i], (returns[i].world - sensor).norm());
  }

  // Groups along one grazing surface join until no pair does; a group that grew is checked
  // against the others again. A joined group keeps the known extent of either part.
  const geometry::PolylineProjection sensor_at = road.locate(sensor);
  const SensorOnRoad sensor_on_road{sensor_at.station_m, sensor_at.lateral_m};
  std::vector<int> known(groups.size());
  for (std::size_t i = 0; i < groups.size(); ++i) known[i] = knownExtentOf(groups[i], separate);
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t a = 0; a < groups.size(); ++a) {
      for (std::size_t b = a + 1; b < groups.size();) {
        const bool tracked_apart = known[a] >= 0 && known[b] >= 0 && known[a] != known[b];
        if (tracked_apart || !isOneSurface(groups[a], groups[b], sensor_on_road, settings)) {
          ++b;
          continue;
        }
        mergeCluster(groups[a], groups[b]);
        known[a] = std::max(known[a], known[b]);
        groups[b] = groups.back();
        known[b] = known.back();
        groups.pop_back();
        known.pop_back();
        joined = true;
      }
    }
  }

  for (Cluster& cluster : groups) {
    cluster.centroid /= cluster.point_count;
    cluster.center =
        road.centerline().offsetPoint(0.5 * (cluster.station_min_m + cluster.station_max_m),
                                      0.5 * (cluster.lateral_min_m + cluster.lateral_max_m));
  }
  std::sort(groups.begin(), groups.end(), [](const Cluster& a, const Cluster& b) {
    return std::tie(a.station_min_m, a.lateral_min_m) < std::tie(b.station_min_m, b.lateral_min_m);
  });
  return groups;
}

}  // namespace p2p::perception
