#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/nav/episode.hpp"
#include "prompts_to_pavement/nav/pass_allowance.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::runner {

/// Where a root FAILURE came from: the baseline tree, or a patch swapped into its slot.
enum class FailureSource { baseline, patch };
const char* toString(FailureSource source);

struct FailureRecord {
  double time_s = 0.0;
  geometry::Pose2D pose;
  FailureSource source = FailureSource::baseline;
  std::string reason;  ///< never empty
};

/// One time the collision monitor changed the commands on their way to the car.
struct InterventionRecord {
  double time_s = 0.0;
  std::string kind;  ///< stop | slowdown | approach
  geometry::Pose2D pose;
  std::string reason;
};

/// One swap's repair: where its patch came from and what it cost, from the root FAILURE to
/// the swap.
struct RepairRecord {
  std::string source;  ///< "agents" | "library"
  double repair_ms = 0.0;
  int tokens = 0;
  /// A library patch: what generating it had cost the agents, which this reuse saved.
  int tokens_saved = 0;
  double ms_saved = 0.0;
};

/// One agent's share of a run: every call it made, summed.
struct AgentUsage {
  int calls = 0;
  double latency_ms = 0.0;
  int prompt_tokens = 0;
  int completion_tokens = 0;
  /// "usage" when every call's counts came from the server, "estimated" otherwise.
  std::string token_source = "usage";
  int tokens() const { return prompt_tokens + completion_tokens; }
};

/// One scenario run in one mode, as `p2p_run_scenario --record` writes it and `p2p_eval`
/// collects it (one JSON object per line of results.jsonl).
struct RunRecord {
  std::string scenario;
  std::string family;
  std::string file;
  std::string mode;  ///< "baseline" | "agentic"
  /// success | failure | operator | collision | timeout | finished_off_goal | error
  std::string outcome;
  std::string expected;
  bool pass = false;
  /// Why the run passed or did not, in a sentence.
  std::string verdict;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  /// Contact onsets by obstacle type ("fire_truck", "pedestrian", ...) and "road_edge".
  std::map<std::string, int> collisions;
  /// Fraction of the route (start to goal along the road) driven, 0..1.
  double route_completion = 0.0;
  double distance_to_goal_m = 0.0;
  /// Sim seconds with the car's reference point in a lane of the other direction, and on a
  /// shoulder.
  double oncoming_lane_s = 0.0;
  double shoulder_s = 0.0;
  /// Metres in lanes of the other direction, the longest stretch, and the metres beyond what
  /// the passes needed (LaneOccupancy), which CARLA's outside-route-lanes rule takes off the
  /// route completion.
  double wrong_way_m = 0.0;
  double longest_wrong_way_m = 0.0;
  double excess_wrong_way_m = 0.0;
  /// How far along the road the car drove beyond its goal (0 when it never did).
  double beyond_goal_m = 0.0;
  int pipeline_runs = 0;
  int swaps = 0;
  int operator_calls = 0;
  /// Why the operator was called (repair::OperatorCause as text); empty without a call.
  std::string operator_cause;
  /// Candidate patches by the verification's decision: verified | tuned | rejected.
  std::map<std::string, int> verifications;
  /// Verifications that decided otherwise without the screen (the screen audit).
  int screen_disagreements = 0;
  /// The collision monitor's interventions, counted by kind and each as it began.
  std::map<std::string, int> interventions;
  std::vector<InterventionRecord> intervention_events;
  /// descriptor | planner | generator, over every pipeline run of the scenario.
  std::map<std::string, AgentUsage> agents;
  /// Wall milliseconds of each pipeline run.
  std::vector<double> pipeline_ms;
  std::vector<FailureRecord> failures;
  /// Every swap's repair, in order (agents or library, --patch-library).
  std::vector<RepairRecord> repairs;
  /// Failures for which the library was looked up, and patches it stored after their goal.
  int library_lookups = 0;
  int library_stored = 0;
  std::string run_dir;

  int collisionCount() const;
  int interventionCount() const;
};

nlohmann::json toJson(const RunRecord& record);
/// Throws nlohmann::json::exception on a malformed record.
RunRecord runRecordFromJson(const nlohmann::json& json);

/// The route's length: the stations of the start and the goal along the road's centerline
/// apart.
double routeLength(const world::Scenario& scenario);

/// The station progress toward the goal along the road's centerline over a trajectory, as
/// a fraction of the start-to-goal distance (1 when the goal was reached).
double routeCompletion(const world::Scenario& scenario,
                       const std::vector<nav::TrajectorySample>& trajectory, bool goal_reached);

/// What one stretch in lanes of the other direction may drive before the excess counts as
/// driving against traffic: nav::passAllowance of the length along the road of the blockage
/// it passes (the obstacles outside those lanes beside the stretch, where they stood at its
/// start or its middle), the one definition PassObstacle keeps its passes within.
using nav::kPassMargin_m;
using nav::kPassReturnGap_m;

struct LaneOccupancy {
  /// Sim seconds with the car's reference point in a lane of the other direction, and on a
  /// shoulder.
  double oncoming_lane_s = 0.0;
  double shoulder_s = 0.0;
  /// Metres driven in lanes of the other direction, the longest single stretch, and the sum
  /// over the stretches of what each drove beyond its allowance (kPassReturnGap_m,
  /// kPassMargin_m).
  double wrong_way_m = 0.0;
  double longest_wrong_way_m = 0.0;
  double excess_wrong_way_m = 0.0;
};
LaneOccupancy laneOccupancy(const world::Scenario& scenario,
                            const std::vector<nav::TrajectorySample>& trajectory);

/// How far along the road beyond the goal's station the car drove, at most (0 when it never
/// got past it); more than kBeyondGoalTolerance_m fails a run whatever its outcome.
double beyondGoal(const world::Scenario& scenario,
                  const std::vector<nav::TrajectorySample>& trajectory);
/// Less than a car's length: MPPI's approach may overshoot the goal by about a metre and
/// back onto it; a car that drives on past its goal goes further.
inline constexpr double kBeyondGoalTolerance_m = 3.0;

}  // namespace p2p::runner
