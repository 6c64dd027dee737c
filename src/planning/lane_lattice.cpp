#include "lane_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::planning {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Stations between the samples of the road's smoothed curvature.
constexpr double kCurvatureStep_m = 0.5;
/// The unit lane of a road given without lanes.
constexpr double kDefaultLaneWidth_m = 3.5;

// d(s) between (s_a, d_a, slope_a) and (s_b, d_b, slope_b) with zero second derivative at
// both ends: a quintic Hermite curve in the road's (station, lateral) coordinates.
struct LateralProfile {
  double s_a = 0.0;
  double s_b = 0.0;
  double d_a = 0.0;
  double d_b = 0.0;
  double slope_a = 0.0;
  double slope_b = 0.0;

  double length() const { return s_b - s_a; }

  // Lateral offset, its first and second derivative with respect to station at `s`.
  void evaluate(double s, double& d, double& d1, double& d2) const {
    const double span = length();
    const double u = std::clamp((s - s_a) / span, 0.0, 1.0);
    const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
    const double va = slope_a * span, vb = slope_b * span;
    const double h0 = 1 - 10 * u3 + 15 * u4 - 6 * u5;
    const double h1 = u - 6 * u3 + 8 * u4 - 3 * u5;
    const double h4 = -4 * u3 + 7 * u4 - 3 * u5;
    const double h5 = 10 * u3 - 15 * u4 + 6 * u5;
    d = d_a * h0 + va * h1 + vb * h4 + d_b * h5;
    const double dh0 = -30 * u2 + 60 * u3 - 30 * u4;
    const double dh1 = 1 - 18 * u2 + 32 * u3 - 15 * u4;
    const double dh4 = -12 * u2 + 28 * u3 - 15 * u4;
    d1 = (d_a * dh0 + va * dh1 + vb * dh4 - d_b * dh0) / span;
    const double ddh0 = -60 * u + 180 * u2 - 120 * u3;
    const double ddh1 = -36 * u + 96 * u2 - 60 * u3;
    const double ddh4 = -24 * u + 84 * u2 - 60 * u3;
    d2 = (d_a * ddh0 + va * ddh1 + vb * ddh4 - d_b * ddh0) / (span * span);
  }
};

enum class EdgeState { unchecked, valid, invalid };

struct Edge {
  int from = 0;  // node indices: station * level_count + level
  int to = 0;
  LateralProfile profile;
  double cost = 0.0;
  EdgeState state = EdgeState::unchecked;
};

class LaneLattice {
 public:
  LaneLattice(const world::Road& road, const Costmap& costmap, const PlannerSettings& settings)
      : road_(road), costmap_(costmap), settings_(settings), lane_width_m_(meanLaneWidth(road)) {}

  std::optional<Path> plan(const geometry::Pose2D& start, const geometry::Pose2D& goal) {
    const geometry::Polyline& centerline = road_.centerline();
    const geometry::PolylineProjection from = centerline.project({start.x, start.y});
    const geometry::PolylineProjection to = centerline.project({goal.x, goal.y});
    const double start_error = geometry::angleDifference(start.yaw, from.heading_rad);
    const double goal_error = geometry::angleDifference(goal.yaw, to.heading_rad);
    const double span = to.station_m - from.station_m;
    if (span < settings_.min_transition_length_m ||
        std::abs(start_error) > settings_.max_lattice_heading_error_rad ||
        std::abs(goal_error) > settings_.max_lattice_heading_error_rad) {
      return std::nullopt;
    }
    station_count_ = static_cast<int>(std::ceil(span / settings_.lattice_station_step_m)) + 1;
    station_step_ = span / (station_count_ - 1);
    first_station_ = from.station_m;
    sampleCurvature(from.station_m, to.station_m);
    // Levels are where the car's body is centred; the start and the goal are reference points.
    const double start_level = from.lateral_m - bodyShift(from.station_m, from.lateral_m);
    const double goal_level = to.lateral_m - bodyShift(to.station_m, to.lateral_m);
    const double start_slope = std::tan(start_error) - bodyShiftSlope(from.station_m, start_level);
    const double goal_slope = std::tan(goal_error) - bodyShiftSlope(to.station_m, goal_level);
    // Lane centres answer most queries; the levels beside them cost more edges to search and
    // are only added when the centres alone leave no way through.
    for (bool beside_centres : {false, true}) {
      buildLevels(start_level, goal_level, beside_centres);
      buildEdges(start_slope, goal_slope);
      if (std::optional<Path> path = search(start, goal)) return path;
    }
    return std::nullopt;
  }

 private:
  /// The lateral shift of one of the road's lanes, the unit of lane_change_length_m and
  /// lane_change_cost: a lane change on a road of 2.75 m lanes is as long and costs as much as
  /// one on a road of 3.5 m lanes.
  static double meanLaneWidth(const world::Road& road) {
    double sum = 0.0;
    for (const world::Lane& lane : road.lanes()) sum += lane.width;
    return road.lanes().empty() ? kDefaultLaneWidth_m : sum / road.lanes().size();
  }

  std::optional<Path> search(const geometry::Pose2D& start, const geometry::Pose2D& goal) {
    const int start_node = 0 * levelCount() + start_level_;
    const int goal_node = (station_count_ - 1) * levelCount() + goal_level_;
    // Lazy search: every round finds the cheapest sequence over the edges not known to be
    // invalid and checks its unchecked edges; it ends when a sequence checks out entirely.
    for (;;) {
      const std::vector<int> sequence = cheapestSequence(start_node, goal_node);
      if (sequence.empty()) return std::nullopt;
      bool all_valid = true;
      for (int edge_index : sequence) {
        Edge& edge = edges_[edge_index];
        if (edge.state == EdgeState::unchecked) {
          edge.state = isEdgeFree(edge.profile) ? EdgeState::valid : EdgeState::invalid;
        }
        if (edge.state == EdgeState::invalid) {
          all_valid = false;
          break;
        }
      }
      if (all_valid) return toPath(sequence, start, goal);
    }
  }

  int levelCount() const { return static_cast<int>(levels_.size()); }

  void buildLevels(double start_lateral, double goal_lateral, bool beside_centres) {
    levels_.clear();
    for (const world::Lane& lane : road_.lanes()) {
      levels_.push_back(lane.offset);
      if (beside_centres) {
        levels_.push_back(lane.offset - settings_.lattice_level_shift_m);
        levels_.push_back(lane.offset + settings_.lattice_level_shift_m);
      }
    }
    start_level_ = levelCount();
    levels_.push_back(start_lateral);
    goal_level_ = levelCount();
    levels_.push_back(goal_lateral);
  }

  bool isOwnLateral(double lateral) const {
    const geometry::Vec2 point = road_.centerline().offsetPoint(
        first_station_ + 0.5 * station_step_ * (station_count_ - 1), lateral);
    return costmap_.cellClass(point.x(), point.y()) == CellClass::own_lane;
  }

  void buildEdges(double start_slope, double goal_slope) {
    edges_.clear();
    std::vector<bool> is_own;
    for (double lateral : levels_) is_own.push_back(isOwnLateral(lateral));
    const int last = station_count_ - 1;
    for (int k = 0; k < last; ++k) {
      for (int from_level = 0; from_level < levelCount(); ++from_level) {
        if (k == 0 && from_level != start_level_) continue;
        const double slope_a = k == 0 ? start_slope : 0.0;
        for (int to_level = 0; to_level < levelCount(); ++to_level) {
          const double shift = std::abs(levels_[to_level] - levels_[from_level]);
          if (shift < 1e-9 && std::abs(slope_a) < 1e-6) {
            addEdge(k, from_level, k + 1, to_level, slope_a, k + 1 == last ? goal_slope : 0.0,
                    is_own);
            continue;
          }
          const double wanted_length =
              std::max(settings_.min_transition_length_m,
                       settings_.lane_change_length_m * shift / lane_width_m_);
          // A heading error at the start or the goal wants a transition of its own length;
          // offer several and let the curvature limit and the costmap choose.
          for (double scale : {0.5, 0.75, 1.0, 1.5}) {
            if (scale != 1.0 && std::abs(slope_a) < 1e-6 && std::abs(goal_slope) < 1e-6) continue;
            const double length =
                std::max(0.5 * settings_.min_transition_length_m, scale * wanted_length);
            int steps = std::max(1, static_cast<int>(std::ceil(length / station_step_)));
            // A transition that would overshoot the goal ends there if not much shorter.
            if (k + steps > last) {
              if ((last - k) * station_step_ < 0.7 * length) continue;
              steps = last - k;
            }
            const int k_to = k + steps;
            addEdge(k, from_level, k_to, to_level, slope_a, k_to == last ? goal_slope : 0.0,
                    is_own);
          }
        }
      }
    }
  }

  void addEdge(int k_from, int from_level, int k_to, int to_level, double slope_a, double slope_b,
               const std::vector<bool>& is_own) {
    if (k_to == station_count_ - 1 && to_level != goal_level_) return;
    Edge edge;
    edge.from = k_from * levelCount() + from_level;
    edge.to = k_to * levelCount() + to_level;
    edge.profile = {first_station_ + k_from * station_step_,
                    first_station_ + k_to * station_step_,
                    levels_[from_level],
                    levels_[to_level],
                    slope_a,
                    slope_b};
    if (!isCurvatureFeasible(edge.profile)) return;
    const double length = edge.profile.length();
    const double shift = std::abs(levels_[to_level] - levels_[from_level]);
    const double off_own =
        0.5 * ((is_own[from_level] ? 0.0 : 1.0) + (is_own[to_level] ? 0.0 : 1.0));
    edge.cost = length + settings_.lane_change_cost * shift / lane_width_m_ +
                settings_.off_own_lane_cost * off_own * length;
    edges_.push_back(edge);
  }

  bool isCurvatureFeasible(const LateralProfile& profile) const {
    const double max_curvature = 1.0 / settings_.turning_radius_m;
    constexpr int kSamples = 16;
    for (int i = 0; i <= kSamples; ++i) {
      double d, d1, d2;
      profile.evaluate(profile.s_a + profile.length() * i / kSamples, d, d1, d2);
      const double slope_term = 1.0 + d1 * d1;  // curvature: |d2| / slope_term^(3/2)
      if (std::abs(d2) > max_curvature * slope_term * std::sqrt(slope_term)) return false;
    }
    return true;
  }

  geometry::Pose2D poseAt(const LateralProfile& profile, double station) const {
    double d, d1, d2;
    profile.evaluate(station, d, d1, d2);
    const geometry::Vec2 point = road_.centerline().offsetPoint(station, d + bodyShift(station, d));
    return {point.x(), point.y(),
            geometry::normalizeAngle(road_.centerline().headingAt(station) +
                                     std::atan(d1 + bodyShiftSlope(station, d)))};
  }

  // The road's curvature (> 0 to the left) from start to goal, each sample averaged over the
  // length of the car's cover ahead of and behind it: a rounded vertex's arc begins with a
  // jump in curvature that the shift below must not copy.
  void sampleCurvature(double from_m, double to_m) {
    const std::vector<double>& offsets = costmap_.footprintCover().offsets_m;
    double reach_m = 1.0;
    double largest_sq = 0.0;
    double smallest_sq = kInfinity;
    for (double offset : offsets) {
      reach_m = std::max(reach_m, std::abs(offset));
      largest_sq = std::max(largest_sq, offset * offset);
      smallest_sq = std::min(smallest_sq, offset * offset);
    }
    // On a circle of radius R under the reference point, a circle of the cover `o` ahead
    // lies o^2 / 2R outside it: the reference point goes halfway between the innermost
    // and the outermost circle inside the lane's centre.
    shift_per_curvature_ = offsets.empty() ? 0.0 : 0.25 * (largest_sq + smallest_sq);
    const geometry::Polyline& centerline = road_.centerline();
    curvature_from_m_ = from_m;
    const int count = static_cast<int>(std::ceil((to_m - from_m) / kCurvatureStep_m)) + 2;
    curvature_.assign(static_cast<std::size_t>(count), 0.0);
    for (int i = 0; i < count; ++i) {
      const double station = from_m + i * kCurvatureStep_m;
      curvature_[i] = geometry::angleDifference(centerline.headingAt(station + reach_m),
                                                centerline.headingAt(station - reach_m)) /
                      (2.0 * reach_m);
    }
  }

  double curvatureAt(double station) const {
    const double at = std::clamp((station - curvature_from_m_) / kCurvatureStep_m, 0.0,
                                 static_cast<double>(curvature_.size() - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(at), curvature_.size() - 2);
    const double f = at - static_cast<double>(i);
    return (1.0 - f) * curvature_[i] + f * curvature_[i + 1];
  }

  // How far the reference point lies inside the level `lateral` at `station` (> 0 left), so
  // that the car's body rather than its rear axle is centred there on a bend.
  double bodyShift(double station, double lateral) const {
    const double curvature = curvatureAt(station);
    const double along_level = 1.0 - curvature * lateral;  // the level's radius / the road's
    if (along_level < 0.1) return 0.0;
    return shift_per_curvature_ * curvature / along_level;
  }

  double bodyShiftSlope(double station, double lateral) const {
    const double step = kCurvatureStep_m;
    return (bodyShift(station + step, lateral) - bodyShift(station - step, lateral)) / (2.0 * step);
  }

  // The stations where an edge is checked and where its path poses are taken: the same,
  // so that a checked edge yields only checked poses.
  int sampleCount(const LateralProfile& profile) const {
    return std::max(1, static_cast<int>(std::ceil(profile.length() / settings_.path_spacing_m)));
  }

  bool isEdgeFree(const LateralProfile& profile) const {
    const int samples = sampleCount(profile);
    for (int i = 0; i <= samples; ++i) {
      const double station = profile.s_a + profile.length() * i / samples;
      if (!costmap_.isFootprintFree(poseAt(profile, station))) return false;
    }
    return true;
  }

  // Edges of the cheapest start-to-goal sequence over edges not known to be invalid; empty
  // when the goal is unreachable. Edges are stored by increasing source station, so one pass
  // in storage order relaxes them in topological order.
  std::vector<int> cheapestSequence(int start_node, int goal_node) const {
    const int node_count = station_count_ * levelCount();
    std::vector<double> cost(node_count, kInfinity);
    std::vector<int> via(node_count, -1);
    cost[start_node] = 0.0;
    for (int i = 0; i < static_cast<int>(edges_.size()); ++i) {
      const Edge& edge = edges_[i];
      if (edge.state == EdgeState::invalid || cost[edge.from] == kInfinity) continue;
      const double candidate = cost[edge.from] + edge.cost;
      if (candidate < cost[edge.to]) {
        cost[edge.to] = candidate;
        via[edge.to] = i;
      }
    }
    std::vector<int> sequence;
    if (cost[goal_node] == kInfinity) return sequence;
    for (int node = goal_node; node != start_node; node = edges_[via[node]].from) {
      sequence.push_back(via[node]);
    }
    std::reverse(sequence.begin(), sequence.end());
    return sequence;
  }

  Path toPath(const std::vector<int>& sequence, const geometry::Pose2D& start,
              const geometry::Pose2D& goal) const {
    Path path;
    path.poses.push_back(start);
    for (int edge_index : sequence) {
      const LateralProfile& profile = edges_[edge_index].profile;
      const int samples = sampleCount(profile);
      for (int i = 1; i <= samples; ++i) {
        path.poses.push_back(poseAt(profile, profile.s_a + profile.length() * i / samples));
      }
    }
    path.poses.back() = goal;
    return path;
  }

  const world::Road& road_;
  const Costmap& costmap_;
  const PlannerSettings& settings_;
  const double lane_width_m_;
  std::vector<double> levels_;
  int start_level_ = 0;
  int goal_level_ = 0;
  int station_count_ = 0;
  double station_step_ = 0.0;
  double first_station_ = 0.0;
  std::vector<Edge> edges_;
  std::vector<double> curvature_;
  double curvature_from_m_ = 0.0;
  double shift_per_curvature_ = 0.0;
};

}  // namespace

std::optional<Path> planOnLaneLattice(const geometry::Pose2D& start, const geometry::Pose2D& goal,
                                      const world::Road& road, const Costmap& costmap,
                                      const PlannerSettings& settings) {
  // The lattice runs along the centerline: a car whose lanes run against it (the map's
  // backward lanes) searches the same road described from its other end.
  const double heading = road.centerline().project({start.x, start.y}).heading_rad;
  if (std::abs(geometry::angleDifference(start.yaw, heading)) > 0.5 * geometry::kPi) {
    return LaneLattice(world::reversed(road), costmap, settings).plan(start, goal);
  }
  return LaneLattice(road, costmap, settings).plan(start, goal);
}

}  // namespace p2p::planning
