#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/eval/library_summary.hpp"
#include "prompts_to_pavement/runner/run_record.hpp"

namespace p2p::eval {

/// Mean and percentiles (linear interpolation between closest ranks) of a sample.
struct Stats {
  int count = 0;
  double mean = 0.0;
  double p50 = 0.0;
  double p95 = 0.0;
};
Stats describe(std::vector<double> values);

struct PassRate {
  int passed = 0;
  int total = 0;
  double rate() const { return total > 0 ? static_cast<double>(passed) / total : 0.0; }
};

/// One mode's results over the suite.
struct ModeSummary {
  PassRate overall;
  std::map<std::string, PassRate> families;
  /// Means over the mode's runs of the CARLA-style scores.
  double route_completion = 0.0;
  double infraction_score = 0.0;
  double driving_score = 0.0;
  int collisions = 0;
  /// The collision monitor's interventions over the mode's runs, by kind.
  std::map<std::string, int> interventions;
  /// Candidate patches over the mode's runs by the verification's decision (verified,
  /// tuned, rejected).
  std::map<std::string, int> verifications;
  /// Driving against traffic over the mode's runs: metres in lanes of the other direction,
  /// the metres beyond what the passes needed, and the runs with any such excess.
  double wrong_way_m = 0.0;
  double excess_wrong_way_m = 0.0;
  int wrong_way_runs = 0;
  /// The longest single stretch against traffic of any of the mode's runs, and the runs that
  /// drove beyond their goal.
  double longest_wrong_way_m = 0.0;
  int beyond_goal_runs = 0;
  /// Operator calls over the mode's runs by cause (repair::OperatorCause as text).
  std::map<std::string, int> operator_causes;
  int interventionCount() const;
};

/// Generation time (s) and tokens of one agent per scene, over the scenes where the
/// pipeline ran (the paper's Table I). `token_source` is "estimated" when any count was.
struct AgentCost {
  Stats time_s;
  Stats tokens;
  std::string token_source = "usage";
};

/// The paper's Table I totals (gpt-4o-mini, CARLA + Nav2, 1,000 scenes).
inline constexpr double kPaperTotalTimeS = 21.36;
inline constexpr double kPaperTotalTokens = 45111.0;

struct SuiteSummary {
  int runs = 0;
  std::map<std::string, ModeSummary> modes;  ///< "baseline", "agentic"
  int pipeline_scenes = 0;
  /// descriptor, planner, generator and total.
  std::map<std::string, AgentCost> agents;
  /// "<scenario> (<mode>): <verdict>" of every run that did not pass.
  std::vector<std::string> not_passed;
  /// "<scenario> (<mode>): <count> ..., first at t=<s> s: <reason>" of every run in which the
  /// collision monitor changed the commands.
  std::vector<std::string> intervened;
  /// "<scenario> (<mode>): <m> m against traffic, ..." of every run that drove against
  /// traffic beyond what its passes needed or beyond its goal.
  std::vector<std::string> wrong_way;
  /// The same for runs whose input was unusable (outcome "error": a scenario that does not
  /// load, a car that starts in an obstacle): they say nothing of the stack, so pass rates,
  /// scores and Table I leave them out.
  std::vector<std::string> unusable;
  /// The patch library's reuses (--patch-library); unused without one.
  LibraryUse library;
  std::vector<std::string> families() const;
};

SuiteSummary summarize(const std::vector<runner::RunRecord>& records);

/// One part of the summary as text: a heading, a paragraph, a table, a list. summary.md and
/// report.html render the same parts, so both show the same numbers.
struct SummarySection {
  std::string id;     ///< a name for the part ("pass_rates", "table_1", ...)
  std::string title;  ///< empty: the part goes on from the one before, without a heading
  int level = 2;      ///< the heading's level
  std::string intro;  ///< a paragraph before the table; `backticks` mark names
  std::vector<std::string> header;  ///< the table's columns; empty: no table
  std::vector<std::vector<std::string>> rows;
  bool total_row = false;          ///< the last row is the total of the others (shown bold)
  std::vector<std::string> items;  ///< a list after the table
  std::string if_no_items;         ///< shown instead of an empty list; empty: nothing
  std::string outro;               ///< a paragraph at the end
};
/// "<n> runs, <p> passed (<x> %)", and how many more had unusable input, as a sentence.
std::string summaryHeadline(const SuiteSummary& summary);
/// The parts of the summary in reading order: pass rates per family, driving scores, the
/// scored infractions, driving against traffic, operator causes, Table I, the monitor's
/// interventions, the runs that did not pass, unusable input.
std::vector<SummarySection> summarySections(const SuiteSummary& summary);
/// The modes in the order a reader compares them: the baseline first.
std::vector<std::string> modeOrder(const SuiteSummary& summary);

std::string toMarkdown(const SuiteSummary& summary);
nlohmann::json toJson(const SuiteSummary& summary);

/// The run's family, "unlabelled" when its scenario names none.
std::string familyOf(const runner::RunRecord& record);
/// `value` with `digits` decimals, as the summaries print numbers.
std::string fixed(double value, int digits);

/// True for a run whose input was unusable rather than a run of the stack.
bool isUnusableInput(const runner::RunRecord& record);

/// A JUnit XML report (one test case per run; a run that did not pass is a failure with its
/// verdict, unusable input an error), as CI systems and catkin_test_results read it.
std::string toJUnitXml(const std::vector<runner::RunRecord>& records, const std::string& suite);

}  // namespace p2p::eval
