#include "prompts_to_pavement/planning/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "lane_lattice.hpp"
#include "ompl_search.hpp"

namespace p2p::planning {
namespace {

using geometry::describe;

bool isPathFree(const Path& path, const Costmap& costmap) {
  for (const geometry::Pose2D& pose : path.poses) {
    if (!costmap.isFootprintFree(pose)) return false;
  }
  return true;
}

}  // namespace

const char* toString(PlanFailureKind kind) {
  switch (kind) {
    case PlanFailureKind::start_in_collision:
      return "start_in_collision";
    case PlanFailureKind::goal_in_collision:
      return "goal_in_collision";
    case PlanFailureKind::goal_off_drivable_area:
      return "goal_off_drivable_area";
    case PlanFailureKind::no_path_within_budget:
      return "no_path_within_budget";
  }
  return "no_path_within_budget";
}

Planner::Planner(PlannerSettings settings, const world::Road* road)
    : settings_(settings), road_(road) {}

PlanResult Planner::plan(const geometry::Pose2D& start, const geometry::Pose2D& goal,
                         const Costmap& costmap) const {
  const auto same = [](const geometry::Pose2D& a, const geometry::Pose2D& b) {
    return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
  };
  {
    std::lock_guard<std::mutex> lock(remembered_->mutex);
    for (const RememberedQueries::Query& query : remembered_->queries) {
      if (query.costmap_revision == costmap.revision() && same(query.start, start) &&
          same(query.goal, goal)) {
        ++remembered_->repeated;
        return query.answer;
      }
    }
  }
  bool depends_on_more = false;
  PlanResult answer = search(start, goal, costmap, depends_on_more);
  if (!depends_on_more) {
    std::lock_guard<std::mutex> lock(remembered_->mutex);
    remembered_->queries.push_back({start, goal, costmap.revision(), answer});
    if (remembered_->queries.size() > kRememberedQueries) remembered_->queries.pop_front();
  }
  return answer;
}

std::size_t Planner::repeatedQueries() const {
  std::lock_guard<std::mutex> lock(remembered_->mutex);
  return remembered_->repeated;
}

PlanResult Planner::search(const geometry::Pose2D& start, const geometry::Pose2D& goal,
                           const Costmap& costmap, bool& depends_on_more) const {
  const auto begin = std::chrono::steady_clock::now();
  const std::string policy(toString(costmap.lanePolicy()));
  if (!costmap.isFootprintFree(start)) {
    // What follows depends on obstacles that the lane policy's surfaces hide from the
    // costmap's revision (a post on the shoulder under keep_lane).
    depends_on_more = true;
    if (auto back = planBackIntoPolicy(start, goal, costmap, depends_on_more)) return *back;
    return PlanFailure{PlanFailureKind::start_in_collision,
                       "start " + describe(start) +
                           ": the car's footprint overlaps an obstacle "
                           "or a surface not drivable under " +
                           policy + "; back up or clear the costmap before planning"};
  }
  if (costmap.staticFootprintMargin(goal) <= 0.0) {
    return PlanFailure{PlanFailureKind::goal_off_drivable_area,
                       "goal " + describe(goal) +
                           ": the car's footprint there leaves the area drivable under " + policy +
                           " or comes within its safety margin of the edge; choose a goal "
                           "inside a permitted lane or change the lane policy"};
  }
  if (!costmap.isFootprintFree(goal)) {
    return PlanFailure{PlanFailureKind::goal_in_collision,
                       "goal " + describe(goal) +
                           ": the car's footprint there overlaps an "
                           "obstacle (with " +
                           std::to_string(costmap.footprintMargin(goal)) +
                           " m margin); choose a goal clear of obstacles"};
  }

  if (settings_.use_lane_lattice && road_ != nullptr) {
    std::optional<Path> path = planOnLaneLattice(start, goal, *road_, costmap, settings_);
    if (path) return PlannedPath{std::move(*path), PlanStage::lane_lattice};
  }
  // RRTConnect checks states settings_.ompl_check_resolution_m of arc apart; on curves of
  // the turning radius the cover's first circle then moves less than a cell between them,
  // so a search is hopeless when the free cells do not connect start and goal.
  const double circle_step_m =
      settings_.ompl_check_resolution_m *
      std::hypot(1.0, costmap.footprintCover().offsets_m.front() / settings_.turning_radius_m);
  if (circle_step_m < costmap.geometry().resolution && !costmap.isConnected(start, goal)) {
    return PlanFailure{PlanFailureKind::no_path_within_budget,
                       "no collision-free path from " + describe(start) + " to " + describe(goal) +
                           " under " + policy +
                           ": the space free for the car's footprint around the start does not "
                           "reach the goal"};
  }
  if (settings_.use_ompl) {
    const double used_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    OmplSearch found =
        planWithOmpl(start, goal, costmap, settings_, 1e-3 * settings_.time_budget_ms - used_s);
    depends_on_more = depends_on_more || found.out_of_time;
    if (found.path && isPathFree(*found.path, costmap)) {
      return PlannedPath{std::move(*found.path), PlanStage::ompl};
    }
  }
  return PlanFailure{PlanFailureKind::no_path_within_budget,
                     "no collision-free path from " + describe(start) + " to " + describe(goal) +
                         " under " + policy + " (lane lattice and " +
                         std::to_string(settings_.ompl_max_iterations) +
                         " RRTConnect iterations found none)"};
}

std::optional<PlanResult> Planner::planBackIntoPolicy(const geometry::Pose2D& start,
                                                      const geometry::Pose2D& goal,
                                                      const Costmap& costmap,
                                                      bool& depends_on_more) const {
  if (road_ == nullptr) return std::nullopt;
  const geometry::PolylineProjection at = road_->locate(geometry::position(start));
  std::vector<const world::Lane*> lanes;
  for (const world::Lane& lane : road_->lanes()) lanes.push_back(&lane);
  std::sort(lanes.begin(), lanes.end(), [&](const world::Lane* a, const world::Lane* b) {
    return std::abs(a->offset - at.lateral_m) < std::abs(b->offset - at.lateral_m);
  });
  for (const LanePolicy wider : {LanePolicy::allow_shoulder, LanePolicy::allow_oncoming}) {
    if (wider == costmap.lanePolicy()) continue;
    Costmap widened = costmap;
    widened.setLanePolicy(wider);
    if (!widened.isFootprintFree(start)) continue;
    for (const world::Lane* lane : lanes) {
      const double forward = lane->direction == world::LaneDirection::forward ? 1.0 : -1.0;
      for (double ahead = kRejoinAheadMin_m; ahead <= kRejoinAheadMax_m; ahead += 4.0) {
        const geometry::Pose2D rejoin = road_->lanePoseAt(*lane, at.station_m + forward * ahead);
        // A lane of the car's direction, where the query's own policy permits the car.
        if (std::cos(rejoin.yaw - start.yaw) <= 0.0 || !costmap.isFootprintFree(rejoin)) continue;
        const PlanResult back = search(start, rejoin, widened, depends_on_more);
        if (!back.ok()) continue;
        const PlanResult rest = search(rejoin, goal, costmap, depends_on_more);
        if (!rest.ok()) return rest;
        Path joined = back.path();
        joined.poses.insert(joined.poses.end(), rest.path().poses.begin() + 1,
                            rest.path().poses.end());
        return PlanResult(PlannedPath{std::move(joined), back.stage()});
      }
    }
  }
  return std::nullopt;
}

}  // namespace p2p::planning
