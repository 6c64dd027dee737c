#pragma once

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/agents/report.hpp"
#include "prompts_to_pavement/nav/episode.hpp"
#include "prompts_to_pavement/repair/incident_budget.hpp"
#include "prompts_to_pavement/repair/repair_loop.hpp"
#include "prompts_to_pavement/runner/run_record.hpp"
#include "prompts_to_pavement/world/result.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::runner {

struct RunnerSettings {
  /// Where config/, trees/ and prompts/ are.
  std::string package_root;
  /// Agents configuration (endpoint, models, timeouts); relative to package_root.
  std::string agents_config = "config/agents.yaml";
  /// Set: verify patches before the swap (true) or not, whatever the configuration says.
  std::optional<bool> verify;
  /// Set: LiDAR and localisation noise on (true) or off, whatever config/perception.yaml's
  /// `sensing_noise.enabled` says.
  std::optional<bool> sensing_noise;
  /// true: also verify each patch without the screen, and fail the run where that decides
  /// otherwise, whatever the configuration says (verification.audit_screen).
  bool audit_screen = false;
  /// The run folder; created when missing. Empty: runs/<scenario>-<UTC time> under the
  /// working directory.
  std::string output_dir;
  /// false runs the baseline tree alone and checks the scenario's `expect.baseline`.
  bool use_agents = true;
  /// Pipeline runs per incident before the runner raises RequestOperator.
  repair::BudgetSettings budget;
  /// The library of verified patches (docs/patch_library.md), looked up before the agents
  /// and given the agents' patches that reach their goal; empty: none. A file that cannot
  /// be used is warned about and the run goes on without it.
  std::string patch_library;
};

/// One line of the timeline the runner prints.
struct TimelineEvent {
  double sim_time_s = 0.0;
  std::string text;
};

struct RunSummary {
  world::Scenario scenario;
  /// "baseline" (the baseline tree alone) or "agentic".
  std::string mode;
  nav::EpisodeResult episode;
  /// How the run ended, in the scenario's terms; nullopt for a timeout, a collision, a
  /// success off the goal, or an expected failure outside `expect.failure_near`, which
  /// match no expectation.
  std::optional<world::ExpectedOutcome> outcome;
  world::ExpectedOutcome expected = world::ExpectedOutcome::success;
  /// The outcome is the expected one; where the baseline alone is expected to succeed, the
  /// agents were not needed; the car drove no further against traffic than its passes
  /// needed (nav::passAllowance) and not beyond its goal.
  bool passed = false;
  bool matchesExpectation() const { return passed; }
  /// The outcome as results name it: success | failure | operator | collision | timeout |
  /// finished_off_goal | failure_elsewhere.
  std::string outcome_label;
  /// Why the run passed or did not, in one sentence.
  std::string verdict;
  std::vector<TimelineEvent> timeline;
  /// Every root FAILURE, with whether the baseline or a patch failed.
  std::vector<FailureRecord> failures;
  /// Sim time of the last swap.
  std::optional<double> swap_time_s;
  /// Wall-clock milliseconds from each root FAILURE to its swap (agents, validation, swap);
  /// the simulation waits meanwhile, as a car stopped in front of a blockage does.
  std::vector<double> failure_to_swap_ms;
  /// Every agent call of every pipeline run, and each run's wall milliseconds.
  std::vector<agents::AgentCall> agent_calls;
  std::vector<double> pipeline_ms;
  int pipeline_runs = 0;
  int swaps = 0;
  /// Why the operator was called, when it was: the repair loop's cause, or `planned` when
  /// the tree itself asked (a patch's RequestOperator). Only planned and no_verified_patch
  /// match `expect: operator`.
  std::optional<repair::OperatorCause> operator_cause;
  /// Candidate patches by the verification's decision: verified | tuned | rejected.
  std::map<std::string, int> verifications;
  /// Verifications that decided otherwise without the screen, or chose another setting
  /// (verification.audit_screen); any fails the run.
  int screen_disagreements = 0;
  /// Contact onsets, each with the obstacle type or "road_edge".
  std::vector<std::pair<double, std::string>> collisions;
  double wall_time_s = 0.0;
  std::string run_dir;
  /// The Descriptor frames written, one per pipeline run (descriptor_frame_<k>.png).
  std::vector<std::string> frames;
  /// Every swap's repair: agents or library, its wall time and tokens.
  std::vector<RepairRecord> repairs;
  /// Failures the library was looked up for, and patches it stored.
  int library_lookups = 0;
  int library_stored = 0;
  /// Why the library given was not used; empty when it was, or none was given.
  std::string library_warning;
};

/// The record of a run for results.jsonl (`p2p_run_scenario --record`, `p2p_eval`).
RunRecord toRunRecord(const RunSummary& summary);

/// Runs a scenario headless (no roscore): the baseline tree over in-process services and,
/// on each root FAILURE, the agent pipeline over HTTP to the configured endpoint, starting
/// the offline rule-based backend in process when the endpoint is its default address and
/// nothing listens there. A validated patch is verified (`verification:` of the agents
/// configuration): rolled out in perturbed copies of the world the car perceives and swapped
/// only when every copy passes, else with the setting of its numeric ports that passes them
/// all; when none does, the agents are asked again with the findings while patch attempts
/// remain, then the operator is called. A swapped patch goes into the tree's AgentPatch slot
/// and the run resumes toward the same goal. Progress is written to `log` as it happens;
/// the run folder receives report.json, baseline_tree.xml, final_tree.xml (the tree as it
/// ended), patched_tree_<k>.xml for each swap, descriptor_frame_<k>.png for each pipeline
/// run, top_down.png, timeline.txt and trajectory.csv (the car at every tick).
/// Errors (exit code 2 of p2p_run_scenario) are unusable input: a scenario file that does
/// not load, a car that starts inside an obstacle or off the road, a missing configuration.
world::Result<RunSummary> runScenario(const std::string& scenario_path,
                                      const RunnerSettings& settings, std::ostream& log);

/// Sets `outcome`, `outcome_label`, `passed` and `verdict` of a finished run from its
/// episode, its scenario's expectation, its pipeline runs, the screen audit's disagreements,
/// its driving against traffic beyond the passes' allowance and beyond its goal (runScenario
/// calls it once the episode has ended).
void judgeRun(RunSummary& summary);

}  // namespace p2p::runner
