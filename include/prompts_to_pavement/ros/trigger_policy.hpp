#pragma once

/// What the trigger accepts from the ROS graph and when it runs the agents: input bounds,
/// per-incident budgets, coalescing and a rate limit. ROS-free, so that it is tested
/// without a roscore.

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include "prompts_to_pavement/repair/incident_budget.hpp"

namespace p2p::ros_nodes {

struct TriggerLimits {
  std::size_t max_instruction_chars = 500;  ///< ~max_instruction_chars
  std::size_t max_failure_bytes = 16384;    ///< ~max_failure_bytes: a serialized BtFailure
  int max_arrivals_per_window = 5;          ///< ~max_requests_per_window
  double window_s = 10.0;                   ///< ~request_window: sim seconds
};

/// Why an operator instruction is refused (empty, too long), or nullopt. The text never
/// contains the instruction.
std::optional<std::string> instructionRefusal(std::string_view instruction,
                                              const TriggerLimits& limits);

/// Why a failure report of `bytes` serialized bytes is refused, or nullopt.
std::optional<std::string> failureSizeRefusal(std::size_t bytes, const TriggerLimits& limits);

/// How the navigator's /bt/status begins once the goal is reached.
inline constexpr char kGoalReachedStatus[] = "GOAL REACHED";

/// The reason the navigator reports when an action server is gone, e.g.
/// "planner_server unavailable"; isServerUnavailable() recognises it inside a longer text.
std::string serverUnavailableReason(std::string_view server);
bool isServerUnavailable(std::string_view reason);

using repair::Incident;

/// What to do with an arrival.
enum class Admission {
  run,                ///< start a pipeline run now
  follow_up,          ///< a run is going on: this is now its one follow-up (latest wins)
  superseded,         ///< a run is going on and an instruction waits: this failure is dropped
  rate_limited,       ///< more arrivals in the window than allowed
  budget_spent,       ///< the incident's runs are used up: ask the operator
  budget_spent_again  ///< the same, and the operator was already asked for this incident
};

const char* toString(Admission admission);

/// Decides which arrivals become pipeline runs. One run at a time; arrivals during a run
/// coalesce into at most one follow-up, the latest (a waiting operator instruction is kept
/// over a later failure). The pipeline runs of a failure-triggered run count against the
/// budget of its incident (repair::IncidentBudget, the headless runner's too); an operator
/// instruction always gets its own run. Arrivals that would start or queue a run count
/// against the rate limit. Times are the caller's clock (sim seconds).
/// Not thread-safe: the caller serialises calls.
class IncidentGate {
 public:
  enum class Kind { failure, instruction };

  IncidentGate(TriggerLimits limits, repair::BudgetSettings budget);

  Admission offerFailure(const Incident& incident, double now_s);
  Admission offerInstruction(double now_s);
  /// The current run ended after `pipeline_runs` pipeline runs, which a failure-triggered
  /// run spends from its incident's budget. Returns the kind of the follow-up to start now
  /// (already counted as running), or nullopt when the gate is idle again.
  std::optional<Kind> finishRun(int pipeline_runs);
  /// The goal succeeded or a new goal arrived: every budget starts over.
  void reset();

  bool running() const { return running_; }
  /// Pipeline runs the current incident has used, and has left (what the running
  /// failure-triggered run may use).
  int incidentRuns() const { return budget_.spent(); }
  int incidentRunsLeft() const { return budget_.runsLeft(); }

 private:
  /// Records an arrival in the window; false when the window is full.
  bool admitRate(double now_s);
  /// Marks a run as going on; a failure run makes its incident the current one (a new
  /// incident starts a new budget).
  void startRun(Kind kind, const std::optional<Incident>& incident);

  TriggerLimits limits_;
  repair::IncidentBudget budget_;
  bool running_ = false;
  std::optional<Kind> running_kind_;
  std::optional<Kind> follow_up_;
  /// The incident of the waiting failure follow-up, entered when it starts.
  std::optional<Incident> follow_up_incident_;
  bool operator_asked_ = false;
  std::deque<double> arrivals_s_;
};

}  // namespace p2p::ros_nodes
