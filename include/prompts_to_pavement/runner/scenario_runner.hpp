#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "prompts_to_pavement/nav/episode.hpp"
#include "prompts_to_pavement/world/result.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::runner {

struct RunnerSettings {
  /// Where config/, trees/ and prompts/ are.
  std::string package_root;
  /// Agents configuration (endpoint, models, timeouts); relative to package_root.
  std::string agents_config = "config/agents.yaml";
  /// The run folder; created when missing. Empty: runs/<scenario>-<UTC time> under the
  /// working directory.
  std::string output_dir;
  /// false runs the baseline tree alone and checks the scenario's `expect.baseline`.
  bool use_agents = true;
  /// Patches tried per goal before the runner raises RequestOperator.
  int max_patch_attempts = 2;
};

/// One line of the timeline the runner prints.
struct TimelineEvent {
  double sim_time_s = 0.0;
  std::string text;
};

struct RunSummary {
  nav::EpisodeResult episode;
  /// How the run ended, in the scenario's terms; nullopt for a timeout, a collision or a
  /// success off the goal, which match no expectation.
  std::optional<world::ExpectedOutcome> outcome;
  world::ExpectedOutcome expected = world::ExpectedOutcome::success;
  bool matchesExpectation() const { return outcome && *outcome == expected; }
  std::vector<TimelineEvent> timeline;
  /// Sim time of the first root FAILURE and of the last swap.
  std::optional<double> failure_time_s;
  std::optional<double> swap_time_s;
  /// Wall-clock milliseconds from each root FAILURE to its swap (agents, validation, swap);
  /// the simulation waits meanwhile, as a car stopped in front of a blockage does.
  std::vector<double> failure_to_swap_ms;
  int pipeline_runs = 0;
  int swaps = 0;
  double wall_time_s = 0.0;
  std::string run_dir;
};

/// Runs a scenario headless (no roscore): the baseline tree over in-process services and,
/// on each root FAILURE, the agent pipeline over HTTP to the configured endpoint, starting
/// the offline rule-based backend in process when the endpoint is its default address and
/// nothing listens there. A validated patch is hot-swapped into the tree's AgentPatch slot
/// and the run resumes toward the same goal. Progress is written to `log` as it happens;
/// the run folder receives report.json, baseline_tree.xml, final_tree.xml,
/// descriptor_frame.png, top_down.png and timeline.txt.
world::Result<RunSummary> runScenario(const std::string& scenario_path,
                                      const RunnerSettings& settings, std::ostream& log);

}  // namespace p2p::runner
