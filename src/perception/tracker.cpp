#include "prompts_to_pavement/perception/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include <Eigen/Dense>

namespace p2p::perception {
namespace {

constexpr double kMinEndTolerance_m = 0.1;
/// Confirmed tracks at least this fast along the road are road users followed on their own:
/// the clustering does not join their returns with another such track's. Standing objects are
/// left out, so that the fragments of a parked truck's side still join as they come into view.
constexpr double kRoadUserSpeed_m_s = 1.0;

/// On one axis, the centre of a box of `size` whose visible part spans [low, high], and how
/// far a box grown from `old_size` moves its centre. A box seen from one end shows the face
/// at that end, so the centre is that face plus half the size. Seen from beside, it is the
/// middle of what is visible when both ends lie within `tolerance` of where the filter
/// predicts them (`predicted` is the predicted centre); else the box is anchored at the
/// visible end nearer to its prediction.
std::pair<double, double> anchoredCentre(double sensor, double low, double high, double size,
                                         double old_size, double predicted, double tolerance) {
  const double growth = 0.5 * (size - old_size);
  const double low_error = std::abs(low - (predicted - 0.5 * old_size));
  const double high_error = std::abs(high - (predicted + 0.5 * old_size));
  const bool beside = sensor >= low && sensor <= high;
  if (beside && low_error <= tolerance && high_error <= tolerance) {
    return {0.5 * (low + high), 0.0};
  }
  if (sensor < low || (beside && low_error <= high_error)) return {low + 0.5 * size, growth};
  return {high - 0.5 * size, -growth};
}

}  // namespace

Tracker::Tracker(world::Road road, const TrackerSettings& settings)
    : road_(std::move(road)), settings_(settings) {
  const TrackerSettings& s = settings_;
  if (s.hits_to_confirm < 1 || s.misses_to_delete < 1) {
    throw std::invalid_argument(
        "TrackerSettings: hits_to_confirm and misses_to_delete must be >= 1");
  }
  if (!(s.gate_chi2 > 0.0) || !(s.gate_max_m > 0.0) || !(s.measurement_std_along_m > 0.0) ||
      !(s.measurement_std_across_m > 0.0) || !(s.accel_std_along_m_s2 >= 0.0) ||
      !(s.accel_std_across_m_s2 >= 0.0) || !(s.initial_speed_std_along_m_s > 0.0) ||
      !(s.initial_speed_std_across_m_s > 0.0)) {
    throw std::invalid_argument(
        "TrackerSettings: the gate, the measurement and initial speed deviations must be "
        "positive, the acceleration deviations not negative");
  }
  // Checks the cluster settings once, with no returns.
  clusterReturns(road_, geometry::Vec2::Zero(), {}, settings_.clusters);
}

void Tracker::reset() {
  filters_.clear();
  clusters_.clear();
  last_stamp_s_.reset();
}

void Tracker::predict(Filter& filter, double dt_s) const {
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = dt_s;
  f(1, 3) = dt_s;
  // Piecewise-constant white acceleration on each axis.
  const double q_pp = 0.25 * std::pow(dt_s, 4);
  const double q_pv = 0.5 * std::pow(dt_s, 3);
  const double q_vv = dt_s * dt_s;
  const double along = settings_.accel_std_along_m_s2 * settings_.accel_std_along_m_s2;
  const double across = settings_.accel_std_across_m_s2 * settings_.accel_std_across_m_s2;
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  q(0, 0) = q_pp * along;
  q(0, 2) = q(2, 0) = q_pv * along;
  q(2, 2) = q_vv * along;
  q(1, 1) = q_pp * across;
  q(1, 3) = q(3, 1) = q_pv * across;
  q(3, 3) = q_vv * across;
  filter.x = f * filter.x;
  filter.p = f * filter.p * f.transpose() + q;
}

Tracker::Measurement Tracker::measure(const Filter& filter, const Cluster& cluster,
                                      const Eigen::Vector2d& sensor) const {
  // Neighbouring beams hit a face this far apart at the cluster's range: how well an end is
  // known.
  const double tolerance =
      std::max(kMinEndTolerance_m, cluster.range_m * settings_.clusters.beam_spacing_rad);
  Measurement m;
  m.length_m = std::max(filter.length_m, cluster.length_m());
  m.width_m = std::max(filter.width_m, cluster.width_m());
  std::tie(m.centre.x(), m.shift.x()) =
      anchoredCentre(sensor.x(), cluster.station_min_m, cluster.station_max_m, m.length_m,
                     filter.length_m, filter.x(0), tolerance);
  std::tie(m.centre.y(), m.shift.y()) =
      anchoredCentre(sensor.y(), cluster.lateral_min_m, cluster.lateral_max_m, m.width_m,
                     filter.width_m, filter.x(1), tolerance);
  return m;
}

std::optional<double> Tracker::gateDistance(const Filter& filter,
                                            const Measurement& measurement) const {
  const Eigen::Vector2d innovation = measurement.centre - (filter.x.head<2>() + measurement.shift);
  if (innovation.norm() > settings_.gate_max_m) return std::nullopt;
  Eigen::Matrix2d s = filter.p.topLeftCorner<2, 2>();
  s(0, 0) += settings_.measurement_std_along_m * settings_.measurement_std_along_m;
  s(1, 1) += settings_.measurement_std_across_m * settings_.measurement_std_across_m;
  const double distance = innovation.dot(s.ldlt().solve(innovation));
  if (distance > settings_.gate_chi2) return std::nullopt;
  return distance;
}

void Tracker::correct(Filter& filter, const Measurement& measurement) const {
  filter.x.head<2>() += measurement.shift;
  filter.length_m = measurement.length_m;
  filter.width_m = measurement.width_m;
  Eigen::Matrix2d r = Eigen::Matrix2d::Zero();
  r(0, 0) = settings_.measurement_std_along_m * settings_.measurement_std_along_m;
  r(1, 1) = settings_.measurement_std_across_m * settings_.measurement_std_across_m;
  const Eigen::Matrix2d s = filter.p.topLeftCorner<2, 2>() + r;
  // K = P H^T S^-1 with H = [I 0].
  const Eigen::Matrix<double, 4, 2> gain =
      s.ldlt().solve(filter.p.leftCols<2>().transpose()).transpose();
  filter.x += gain * (measurement.centre - filter.x.head<2>());
  const Eigen::Matrix4d i_kh = Eigen::Matrix4d::Identity() - [&] {
    Eigen::Matrix4d kh = Eigen::Matrix4d::Zero();
    kh.leftCols<2>() = gain;
    return kh;
  }();
  // Joseph form: stays symmetric and positive definite.
  filter.p = i_kh * filter.p * i_kh.transpose() + gain * r * gain.transpose();
  ++filter.hits;
  filter.misses = 0;
  if (filter.hits >= settings_.hits_to_confirm) filter.confirmed = true;
}

void Tracker::update(const geometry::Vec2& sensor, const std::vector<geometry::Vec2>& points,
                     double stamp_s) {
  if (last_stamp_s_ && stamp_s < *last_stamp_s_) {
    throw std::invalid_argument("Tracker::update: scan at " + std::to_string(stamp_s) +
                                " s is older than the previous one at " +
                                std::to_string(*last_stamp_s_) + " s");
  }
  const double dt_s = last_stamp_s_ ? stamp_s - *last_stamp_s_ : 0.0;
  last_stamp_s_ = stamp_s;
  for (Filter& filter : filters_) predict(filter, dt_s);
  std::vector<KnownExtent> road_users;
  for (const Filter& filter : filters_) {
    if (!filter.confirmed || std::abs(filter.x(2)) < kRoadUserSpeed_m_s) continue;
    road_users.push_back({filter.x(0) - 0.5 * filter.length_m, filter.x(0) + 0.5 * filter.length_m,
                          filter.x(1) - 0.5 * filter.width_m, filter.x(1) + 0.5 * filter.width_m});
  }
  clusters_ = clusterReturns(road_, sensor, points, settings_.clusters, road_users);
  const auto sensor_on_road = road_.locate(sensor);
  const Eigen::Vector2d sensor_sl(sensor_on_road.station_m, sensor_on_road.lateral_m);

  struct Pair {
    double distance;
    std::size_t filter;
    std::size_t cluster;
  };
  std::vector<Pair> pairs;
  for (std::size_t f = 0; f < filters_.size(); ++f) {
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      const auto distance =
          gateDistance(filters_[f], measure(filters_[f], clusters_[c], sensor_sl));
      if (distance) pairs.push_back({*distance, f, c});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return std::tie(a.distance, a.filter, a.cluster) < std::tie(b.distance, b.filter, b.cluster);
  });
  std::vector<bool> filter_taken(filters_.size(), false);
  std::vector<bool> cluster_taken(clusters_.size(), false);
  for (const Pair& pair : pairs) {
    if (filter_taken[pair.filter] || cluster_taken[pair.cluster]) continue;
    filter_taken[pair.filter] = cluster_taken[pair.cluster] = true;
    Filter& filter = filters_[pair.filter];
    correct(filter, measure(filter, clusters_[pair.cluster], sensor_sl));
  }

  std::vector<Filter> kept;
  kept.reserve(filters_.size() + clusters_.size());
  for (std::size_t f = 0; f < filters_.size(); ++f) {
    Filter& filter = filters_[f];
    if (!filter_taken[f]) ++filter.misses;
    const bool on_road = filter.x(0) >= 0.0 && filter.x(0) <= road_.length();
    const bool lost = filter.misses > (filter.confirmed ? settings_.misses_to_delete : 0);
    if (on_road && !lost) kept.push_back(std::move(filter));
  }
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    if (cluster_taken[c]) continue;
    Filter filter;
    filter.id = next_id_++;
    filter.born_s = stamp_s;
    const Measurement first = measure(filter, clusters_[c], sensor_sl);
    filter.x.head<2>() = first.centre;
    filter.p = Eigen::Vector4d(
                   settings_.measurement_std_along_m, settings_.measurement_std_across_m,
                   settings_.initial_speed_std_along_m_s, settings_.initial_speed_std_across_m_s)
                   .array()
                   .square()
                   .matrix()
                   .asDiagonal();
    filter.length_m = first.length_m;
    filter.width_m = first.width_m;
    filter.hits = 1;
    filter.confirmed = settings_.hits_to_confirm <= 1;
    kept.push_back(std::move(filter));
  }
  filters_ = std::move(kept);
}

Track Tracker::makeTrack(const Filter& filter) const {
  Track track;
  track.id = filter.id;
  track.station_m = filter.x(0);
  track.lateral_m = filter.x(1);
  track.station_rate_m_s = filter.x(2);
  track.lateral_rate_m_s = filter.x(3);
  track.length_m = filter.length_m;
  track.width_m = filter.width_m;
  track.position = road_.centerline().offsetPoint(track.station_m, track.lateral_m);
  track.heading_rad = road_.centerline().headingAt(track.station_m);
  const geometry::Vec2 along = geometry::headingVector(track.heading_rad);
  const geometry::Vec2 left(-along.y(), along.x());
  track.velocity = track.station_rate_m_s * along + track.lateral_rate_m_s * left;
  track.covariance = filter.p;
  track.stamp_s = last_stamp_s_.value_or(filter.born_s);
  track.age_s = track.stamp_s - filter.born_s;
  track.hits = filter.hits;
  track.misses = filter.misses;
  if (const auto lane = road_.laneAt(track.position)) track.lane = lane->lane->id;
  return track;
}

std::vector<Track> Tracker::tracks() const {
  std::vector<Track> confirmed;
  for (const Filter& filter : filters_) {
    if (filter.confirmed) confirmed.push_back(makeTrack(filter));
  }
  std::sort(confirmed.begin(), confirmed.end(),
            [](const Track& a, const Track& b) { return a.id < b.id; });
  return confirmed;
}

}  // namespace p2p::perception
