#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/nav/in_process_services.hpp"
#include "prompts_to_pavement/verify/perceived_world.hpp"

namespace p2p::verify {

/// What the perturbed copies of the perceived world vary, and how.
struct CopySettings {
  int copies = 16;
  std::uint64_t seed = 1;
  /// The car's reaction delay: it stands still this long before the patch's first tick
  /// while the world moves on (and the rollout's tracker sees the tracks move). Copy 0, the
  /// unperturbed world, takes `nominal_reaction_delay_s`.
  double nominal_reaction_delay_s = 0.5;
  double min_reaction_delay_s = 0.3;
  double max_reaction_delay_s = 1.0;
  /// Only the sides of a box that the LiDAR cannot see grow: the far side of an object
  /// beside the car by up to this share of its width, the far end of one whose far end is
  /// unseen by up to `unseen_extra_length_m` (else by its station uncertainty). The faces
  /// turned toward the car stay where they were seen.
  double max_width_growth = 0.1;
  double unseen_extra_length_m = 6.0;
  /// Unseen traffic (every copy but 0): in each lane the patch uses, a car that was just
  /// beyond the LiDAR's range, `sensor_range_m` plus up to `unseen_extra_distance_m` along
  /// the lane (ahead in a lane of the other direction, behind in one of ours), driving
  /// toward the car at a speed drawn from the plausible range. Like a driver it keeps its
  /// lane, edges past a car that sticks part-way into it and, `unseen_reaction_s` after it
  /// sees a car that leaves it no room within `unseen_sight_m` (or its stopping distance
  /// plus `unseen_margin_m`, when farther), brakes at `unseen_decel_m_s2`.
  bool unseen_traffic = true;
  double sensor_range_m = 100.0;
  double unseen_extra_distance_m = 40.0;
  double min_unseen_speed_m_s = 5.0;
  double max_unseen_speed_m_s = 8.0;
  double unseen_reaction_s = 1.0;
  double unseen_decel_m_s2 = 3.0;
  double unseen_margin_m = 5.0;
  double unseen_sight_m = 60.0;
};

/// A car of the unseen traffic: which object of the copy it is, the lane it keeps, its speed
/// and how it reacts (CopySettings).
struct UnseenVehicle {
  std::size_t object_index = 0;
  std::string lane;
  double speed_m_s = 0.0;
  double reaction_s = 1.0;
  double decel_m_s2 = 3.0;
  double margin_m = 5.0;
  double sight_m = 60.0;
};

/// One perturbed copy of the perceived world.
struct WorldCopy {
  int index = 0;
  std::uint64_t seed = 0;
  double reaction_delay_s = 0.0;
  std::vector<PerceivedObject> objects;
  std::vector<UnseenVehicle> unseen;
};

/// The lanes (ids) a patch may drive in besides the car's own: the lanes its PassObstacle
/// and ChangeLane leaves name (PassObstacle's default is "left"), and every lane of the
/// other direction when it allows the oncoming lanes. Names are resolved from the car's pose.
std::vector<std::string> lanesUsedBy(const std::string& patch_xml, const PerceivedWorld& world);

/// `settings.copies` copies, deterministic for `settings.seed`: copy 0 is the perceived world
/// itself, the others draw the hidden extents of the objects (never bringing a face the car
/// sees nearer to it), their speeds, the reaction delay and the unseen traffic in `lanes`
/// from their own seed.
std::vector<WorldCopy> makeCopies(const PerceivedWorld& world,
                                  const std::vector<std::string>& lanes,
                                  const CopySettings& settings);

/// How one copy is driven: the baseline tree with the patch in its AgentPatch slot, the
/// in-process services (the same leaves, planner and controller as the real drive).
struct RolloutSettings {
  std::string tree_path;
  nav::InProcessSettings services;
  double tick_rate_hz = 10.0;
  /// Sim seconds after the reaction delay before a patch that has not finished fails.
  double horizon_s = 60.0;
  /// Sim seconds the baseline drives on after the patch succeeded, to see it take over.
  double settle_s = 2.0;
};

/// The rollout configuration: the drive's services with `batch_size` MPPI samples (0 keeps
/// the drive's); a rollout never renders the camera. Fewer samples than the drive's 1500 end
/// passes through tight gaps that the drive makes: at 400, 800 and 1000 the unperturbed copy
/// of truck_shifted_toward_centre stops `blocked` at the truck's corner, at 1500 it passes.
nav::InProcessSettings rolloutServices(nav::InProcessSettings full, int batch_size = 0);

/// How a copy ended: patch_succeeded and goal_reached pass it; not_run: it was not rolled
/// out to its end, a copy of lower index had already decided the verdict.
enum class CopyEnding {
  patch_succeeded,
  goal_reached,
  collision,
  road_departure,
  monitor_stop,
  patch_failed,
  operator_requested,
  patch_unfinished,
  not_run
};
/// The ending's name, as report.json writes it.
const char* toString(CopyEnding ending);

/// How one copy ended.
struct CopyOutcome {
  int index = 0;
  std::uint64_t seed = 0;
  double reaction_delay_s = 0.0;
  bool passed = false;
  CopyEnding outcome = CopyEnding::not_run;
  /// Plain words for the agents, with time and place: "collides with T2 (car) at t = 7.4 s
  /// at (71.2, 1.6)".
  std::string finding;
  /// Smallest gap between the car's footprint and any obstacle's over the rollout, m.
  double min_clearance_m = 0.0;
  /// The patch failed or did not finish with the car never 0.5 m from where it stood: it
  /// only waited.
  bool stood_still = false;
  double end_time_s = 0.0;
  /// The patch's leaf (registration ID) that last started running or failed: where the
  /// patch was when the copy ended ("" when it never got that far).
  std::string leaf;

  /// With a screen (VerifierSettings::screen_batch_size), how the screen's rollout ended the
  /// copy: a copy it passed keeps that rollout; one it failed was rolled out again with the
  /// full configuration, whose outcome is the copy's. Empty without a screen.
  std::optional<CopyEnding> screen_outcome;

  bool ran() const { return outcome != CopyEnding::not_run; }
  /// Failed, and only by standing and waiting (see Verdict::onlyWaited).
  bool onlyWaited() const;
};

/// Whether a copy's `outcome` passes it: patch_succeeded or goal_reached.
bool isPassingOutcome(CopyEnding outcome);

/// Rolls the patch out in one copy. `cancelled`, when given, is asked after every tick; the
/// rollout ends at once when it says true (its outcome is then of no use).
CopyOutcome rollout(const PerceivedWorld& world, const WorldCopy& copy,
                    const std::string& patch_xml, const RolloutSettings& settings,
                    const std::function<bool()>& cancelled = {});

struct VerifierSettings {
  bool enabled = true;
  CopySettings copies;
  RolloutSettings rollout;
  /// Rollouts in parallel; 0: one per hardware thread. Verdicts do not depend on it.
  int threads = 0;
  /// Settings of the patch's numeric ports tried when it fails some copy (each costs one
  /// verification).
  int max_search_candidates = 8;
  /// Stop rolling out once a copy fails other than by only waiting: the verdict is then
  /// decided (not passed, not only waited) whatever the other copies do. The copies after
  /// the lowest such one are `not_run`, so the verdict still does not depend on threads.
  bool stop_at_first_failure = true;
  /// MPPI samples per iteration of a first, cheaper rollout of every copy; 0: none. A copy
  /// the screen passes passes; a copy it fails is rolled out again with `rollout`, which
  /// decides it. With fewer samples the controller ends some passes through tight gaps that
  /// the drive's makes (those copies cost both rollouts), and passes a few that the drive's
  /// leaves waiting; on the scenario suite every verification decides as without it (the
  /// screen audit, README).
  int screen_batch_size = 0;
  /// Also verify without the screen, every copy with `rollout`, and record that decision
  /// (Verification::audit): measures the screen, at the cost of both verifications. The
  /// decision stays the screened one.
  bool audit_screen = false;
  /// Told, in one line each, how the verification goes while it runs: the verdict on the
  /// patch as generated and each port setting the search tried, with wall times (a search
  /// can take minutes on a loaded machine). Unset: nothing is told.
  std::function<void(const std::string&)> progress;
};

/// Every copy of one patch text.
struct Verdict {
  std::string xml;
  std::vector<CopyOutcome> copies;

  bool passed() const;
  int passedCount() const;
  /// The copies rolled out to their end (all but the not_run ones).
  int ranCount() const;
  /// Some copy failed, and in every failed copy the car only stood and waited: it did not
  /// finish, or failed after waiting at least a second (a patch that fails at its start is
  /// no wait).
  bool onlyWaited() const;
  /// The distinct findings of the failed copies, most frequent first, each with its count.
  std::vector<std::string> findings() const;
  double minClearance() const;
  /// The copies that the screen passed (and so did not roll out again).
  int screenPassedCount() const;
};

Verdict verifyPatch(const PerceivedWorld& world, const std::string& patch_xml,
                    const VerifierSettings& settings);

/// What the car perceives at the first root FAILURE of the tree at `tree_path` driving
/// `scenario` in process, sensed as the runner senses it there; nullopt when the episode
/// does not start or the tree never fails.
std::optional<PerceivedWorld> perceivedWorldAtFailure(const world::Scenario& scenario,
                                                      const std::string& tree_path,
                                                      const nav::InProcessSettings& services);

/// A numeric port of a catalog leaf in the patch that the search may set: distances, speeds,
/// wait times, clearances, within the catalog's range.
struct TunablePort {
  int element_index = 0;  ///< the element's position in document order
  std::string node_id;
  std::string port;
  double value = 0.0;  ///< as written, or the port's default
  double min = 0.0;
  double max = 0.0;

  std::string label() const { return node_id + "." + port; }
};

/// The tunable ports of `patch_xml`, motion leaves before conditions, in document order.
std::vector<TunablePort> tunablePorts(const std::string& patch_xml,
                                      const bt::BehaviorTreeFactory& factory);
/// `ports` with those of the leaves where failed copies of `verdict` ended first (in the
/// order of the copies), the others after them, each group in its given order: the search
/// changes first what the patch was doing when it failed.
std::vector<TunablePort> failingLeavesFirst(std::vector<TunablePort> ports, const Verdict& verdict);
/// `patch_xml` with `port` set to `value`.
std::string withPortValue(const std::string& patch_xml, const TunablePort& port, double value);

/// One setting the search tried.
struct SearchTrial {
  std::string port;
  double from = 0.0;
  double to = 0.0;
  int passed = 0;
  int copies = 0;  ///< rolled out (VerifierSettings::stop_at_first_failure)
  double min_clearance_m = 0.0;
};

/// verified: every copy passes; tuned: a port setting passes every copy; unresolved: the
/// patch only waits, standing, where it does not finish (the perceived world keeps a
/// standing object standing, so nothing it waits for ever happens there) and is swapped as
/// it would be unverified; rejected: neither.
enum class Decision { verified, tuned, unresolved, rejected };
const char* toString(Decision decision);

/// What the same verification decides without the screen (VerifierSettings::audit_screen).
struct ScreenAudit {
  Decision decision = Decision::rejected;
  std::string chosen;
  double wall_ms = 0.0;
};

/// The verification of one candidate patch: the verdict on it as generated, the settings the
/// search tried and, unless rejected, the patch to swap.
struct Verification {
  Decision decision = Decision::rejected;
  std::uint64_t seed = 0;
  Verdict verdict;
  std::vector<SearchTrial> trials;
  /// The chosen setting ("PassObstacle.return_gap 20 -> 40"), when tuned.
  std::string chosen;
  std::string xml;  ///< the patch to swap; empty when rejected
  double wall_ms = 0.0;
  /// MPPI samples of the screen's and of the full rollouts (the screen's 0: no screen).
  int screen_batch_size = 0;
  int full_batch_size = 0;
  std::optional<ScreenAudit> audit;

  /// The audit decided otherwise, or chose another setting.
  bool screenDisagrees() const;

  /// One line for the timeline.
  std::string summary() const;
  /// Why it was rejected, in plain words for the agents and the operator.
  std::string reason() const;
  nlohmann::json toJson() const;
};

/// Verifies `patch_xml` in copies of `world`; when some copy fails, searches its numeric
/// ports (`factory` has their ranges), those of the leaves where copies failed first, and
/// keeps the passing setting with the widest minimum clearance.
Verification verifyAndTune(const PerceivedWorld& world, const std::string& patch_xml,
                           const bt::BehaviorTreeFactory& factory,
                           const VerifierSettings& settings);

}  // namespace p2p::verify
