#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/bt/tree.hpp"
#include "prompts_to_pavement/nav/in_process_services.hpp"
#include "prompts_to_pavement/world/result.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::nav {

/// How an episode ended.
enum class EpisodeOutcome {
  goal_reached,        ///< the root returned SUCCESS within goal_tolerance_m of the goal
  finished_off_goal,   ///< the root returned SUCCESS farther from the goal
  root_failure,        ///< the root returned FAILURE and the failure handler did not resume
  operator_requested,  ///< a RequestOperator leaf raised the operator flag
  timeout,             ///< the time limit passed first
  stopped,             ///< the tick observer ended it
};

const char* toString(EpisodeOutcome outcome);

struct EpisodeSettings {
  /// The tree document; relative paths are taken as they are (from the working directory).
  std::string tree_path;
  double tick_rate_hz = 10.0;
  /// Sim seconds; 0 takes the scenario's time_limit.
  double time_limit_s = 0.0;
  double goal_tolerance_m = 1.0;
  InProcessSettings services;
};

/// Settings with the tick rate and goal tolerance of `<config_dir>/navigation.yaml` and the
/// services of loadInProcessSettings(config_dir); the tree path is left to the caller.
world::Result<EpisodeSettings> loadEpisodeSettings(const std::string& config_dir);

struct TrajectorySample {
  double time_s = 0.0;
  Pose2D pose;
  double speed_m_s = 0.0;
};

/// A root FAILURE, with what a failure report needs.
struct RootFailure {
  double time_s = 0.0;
  Pose2D pose;
  /// "<node path>: <why>" of the last navigation leaf that failed or, when none said why,
  /// "<path of the last leaf that failed>: returned FAILURE ..."; never empty.
  std::string reason;
};

/// What to do after a root FAILURE: end the episode, or tick the tree again (after, e.g.,
/// swapping a patch into its slot with `episode.tree().replaceSubtree(...)`).
enum class FailureResponse { end_episode, resume };

using FailureHandler = std::function<FailureResponse(class Episode&, const RootFailure&)>;

/// Called after every tick that did not end the episode, with the root's status; returning
/// false ends it (outcome `stopped`). A shadow rollout watches and ends its run through it.
using TickObserver = std::function<bool(class Episode&, bt::NodeStatus)>;

struct EpisodeResult {
  EpisodeOutcome outcome = EpisodeOutcome::timeout;
  double end_time_s = 0.0;
  double distance_to_goal_m = 0.0;
  int collision_count = 0;
  /// One sample per tick.
  std::vector<TrajectorySample> trajectory;
  std::vector<RootFailure> failures;
  /// Operator request message, when there was one.
  std::string operator_message;
  /// Each time the collision monitor changed the commands.
  std::vector<control::Intervention> interventions;
};

/// One scenario run in process: the simulator, planner and controller behind
/// InProcessServices, the navigation leaves, and the tree, ticked at tick_rate_hz of sim
/// time with the sim advanced between ticks. The goal is the scenario's, written to the
/// root blackboard as {goal}.
///
///   auto episode = nav::Episode::create(scenario, settings);   // world::Result
///   if (!episode) { std::cerr << episode.error(); return 1; }
///   nav::EpisodeResult result = (*episode)->run([&](nav::Episode& e, const nav::RootFailure& f) {
///     auto swapped = e.tree().replaceSubtree("AgentPatch", patch_xml);
///     return swapped ? nav::FailureResponse::resume : nav::FailureResponse::end_episode;
///   });
class Episode {
 public:
  /// Builds everything; the error names the tree file and the loader's problems.
  static world::Result<std::unique_ptr<Episode>> create(world::Scenario scenario,
                                                        const EpisodeSettings& settings);
  ~Episode();

  /// Ticks and steps until an outcome. On each root FAILURE the car is stopped and
  /// `on_failure` (if any) decides whether to go on; without one the episode ends.
  /// `after_tick` (if any) may end it early.
  EpisodeResult run(const FailureHandler& on_failure = {}, const TickObserver& after_tick = {});

  bt::Tree& tree();
  bt::BehaviorTreeFactory& factory();
  InProcessServices& services();
  const std::shared_ptr<InProcessServices>& servicesPtr() const;
  const world::Scenario& scenario() const;
  const EpisodeSettings& settings() const;

 private:
  struct State;
  class FailedLeafTracker;
  explicit Episode(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace p2p::nav
