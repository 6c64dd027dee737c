#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/planning/costmap.hpp"
#include "prompts_to_pavement/planning/path.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::planning {

enum class PlanFailureKind {
  start_in_collision,
  goal_in_collision,
  goal_off_drivable_area,
  no_path_within_budget,
};

const char* toString(PlanFailureKind kind);

struct PlanFailure {
  PlanFailureKind kind = PlanFailureKind::no_path_within_budget;
  std::string message;  ///< what failed, at which pose, under which lane policy
};

/// Which stage of the planner produced a path.
enum class PlanStage { lane_lattice, ompl };

struct PlannedPath {
  Path path;
  PlanStage stage = PlanStage::lane_lattice;
};

/// A path or a typed failure.
class PlanResult {
 public:
  PlanResult(PlannedPath planned) : data_(std::move(planned)) {}
  PlanResult(PlanFailure failure) : data_(std::move(failure)) {}

  bool ok() const { return std::holds_alternative<PlannedPath>(data_); }
  const Path& path() const { return std::get<PlannedPath>(data_).path; }
  PlanStage stage() const { return std::get<PlannedPath>(data_).stage; }
  const PlanFailure& failure() const { return std::get<PlanFailure>(data_); }

 private:
  std::variant<PlannedPath, PlanFailure> data_;
};

struct PlannerSettings {
  /// Wall-clock safety net for one query. The search itself is bounded by
  /// `ompl_max_iterations`, so that a query ends alike on an idle and a loaded machine.
  double time_budget_ms = 2000.0;
  double path_spacing_m = 0.25;
  /// Smallest turning radius a path may use; above the car's 4.2 m minimum for comfort.
  double turning_radius_m = 6.0;

  // Lane lattice: stations along the road, lateral levels at and beside lane centres, smooth
  // (quintic) lateral transitions between them.
  bool use_lane_lattice = true;
  double lattice_station_step_m = 2.0;
  double lattice_level_shift_m = 0.6;  ///< extra levels this far either side of lane centres
  double lane_change_length_m = 20.0;  ///< for a shift of one of the road's lanes; scales with it
  double min_transition_length_m = 8.0;
  double max_lattice_heading_error_rad = 0.6;  ///< start/goal heading against the road
  double lane_change_cost = 10.0;              ///< per lane's width of lateral shift
  double off_own_lane_cost = 1.0;              ///< extra per metre outside our own lanes

  // OMPL fallback: RRTConnect in the Reeds-Shepp space.
  bool use_ompl = true;
  double ompl_range_m = 8.0;
  double ompl_check_resolution_m = 0.1;
  /// RRTConnect iterations per query (about 0.2 s on an idle 2-core machine).
  std::size_t ompl_max_iterations = 2000;
  unsigned int seed = 1;
};

/// Plans collision-free SE2 paths for the car over a Costmap (its footprint check and lane
/// policy). A deterministic lane lattice along the road answers the road-shaped queries,
/// bends included, in a few milliseconds (bench_planner); what it cannot solve (a start
/// across the road, a goal behind the car, no road given) goes to OMPL's RRTConnect on
/// Reeds-Shepp curves, simplified and smoothed, within what remains of the time budget,
/// unless the free space does not connect start and goal at all (Costmap::isConnected):
/// that query fails at once, as a blocked lane under keep_lane does at every replan. Every
/// returned pose passes the costmap's footprint check.
class Planner {
 public:
  /// `road` (may be null) enables the lane lattice; it must outlive the planner.
  explicit Planner(PlannerSettings settings = {}, const world::Road* road = nullptr);

  const PlannerSettings& settings() const { return settings_; }

  /// A query repeated from the same start to the same goal over a costmap of the same
  /// revision as one of the last kRememberedQueries is answered with the earlier answer,
  /// unless the wall-time safety net had ended that search or the start lay outside the lane
  /// policy's area: the answer depends on nothing else, so a car standing in a world that
  /// does not change does not search again (a tree replanning each second while it waits, to
  /// each of the goals a pass tries beside a blockage). A start outside the lane policy's
  /// area but clear under a wider one is planned back into a permitted lane first
  /// (planBackIntoPolicy).
  PlanResult plan(const geometry::Pose2D& start, const geometry::Pose2D& goal,
                  const Costmap& costmap) const;
  /// How many queries were answered with an earlier answer.
  std::size_t repeatedQueries() const;
  /// A start outside the area the lane policy permits rejoins a permitted lane this far
  /// ahead (planBackIntoPolicy).
  static constexpr double kRejoinAheadMin_m = 8.0;
  static constexpr double kRejoinAheadMax_m = 16.0;

 private:
  /// Queries answered by a search that the wall time did not cut short, the newest last.
  struct RememberedQueries {
    struct Query {
      geometry::Pose2D start;
      geometry::Pose2D goal;
      std::uint64_t costmap_revision = 0;
      PlanResult answer;
    };
    std::mutex mutex;
    std::deque<Query> queries;
    std::size_t repeated = 0;
  };
  /// Enough for the goals a pass tries beside a blockage in each of the copies that
  /// verification rolls out at once.
  static constexpr std::size_t kRememberedQueries = 32;

  /// Sets `depends_on_more` where the answer depends on more than the start, the goal and
  /// the costmap's revision (the wall time cut the search short, or the start lay outside
  /// the lane policy's area): such an answer is not remembered.
  PlanResult search(const geometry::Pose2D& start, const geometry::Pose2D& goal,
                    const Costmap& costmap, bool& depends_on_more) const;
  /// For a start outside the area the costmap's lane policy permits but clear under a wider
  /// one (the car moved toward the shoulder for a car cutting in, or stopped turned): a path
  /// back into a permitted lane of the car's direction, at most kRejoinAheadMax_m ahead,
  /// planned under the wider policy, then the query's path from there under its own. The
  /// query's failure from the rejoin pose where only that part fails; nullopt where the
  /// start is not clear under any wider policy or no way back is found.
  std::optional<PlanResult> planBackIntoPolicy(const geometry::Pose2D& start,
                                               const geometry::Pose2D& goal, const Costmap& costmap,
                                               bool& depends_on_more) const;

  PlannerSettings settings_;
  const world::Road* road_;
  /// Shared by copies, which have the same settings and road.
  std::shared_ptr<RememberedQueries> remembered_ = std::make_shared<RememberedQueries>();
};

}  // namespace p2p::planning
