#pragma once

#include <string>
#include <vector>

#include "prompts_to_pavement/runner/run_record.hpp"

namespace p2p::eval {

/// What changed in one run (a scenario in one mode) between two result sets.
struct RunChange {
  std::string run;  ///< "<scenario> (<mode>)"
  /// One line per field that changed: "outcome: failure -> success".
  std::vector<std::string> fields;
  bool newly_failing = false;  ///< passed before, not after
};

struct ResultsDiff {
  int compared = 0;  ///< runs present in both sets
  std::vector<RunChange> changed;
  std::vector<std::string> only_before;
  std::vector<std::string> only_after;

  /// Some run that passed before does not pass after.
  bool regressed() const;
};

/// Compares two result sets run for run, matching runs by scenario and mode: outcome, pass,
/// sim time (to 0.1 s), distance to the goal (to 0.01 m), collisions, the verifications'
/// decisions and the operator's cause. Wall times and agent latencies, which vary from run to
/// run, are not compared.
ResultsDiff diffResults(const std::vector<runner::RunRecord>& before,
                        const std::vector<runner::RunRecord>& after);

/// The diff as text: a line per changed field under each run, then the runs in one set only,
/// then a count.
std::string formatDiff(const ResultsDiff& diff);

}  // namespace p2p::eval
