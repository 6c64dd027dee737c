#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/runner/run_record.hpp"

namespace p2p::eval {

/// The library of verified patches over a suite (`p2p_eval --patch-library`): how often a
/// failure was repaired from it, what that saved, and Table I's generation time and tokens
/// for incidents the agents repaired against those the library did.
struct LibraryUse {
  int lookups = 0;  ///< failures the library was looked up for
  int stored = 0;   ///< agents' patches it stored after they reached their goal
  /// Per swapped repair, by source: wall seconds from the root FAILURE to the swap, tokens.
  std::vector<double> generated_s, generated_tokens;
  std::vector<double> reused_s, reused_tokens;
  /// What the reused entries had cost the agents to generate.
  double tokens_saved = 0.0;
  double agents_s_saved = 0.0;

  bool used() const { return lookups > 0; }
  /// Reused repairs per lookup.
  double reuseRate() const;
};

struct SummarySection;

LibraryUse summarizeLibrary(const std::vector<runner::RunRecord>& records);
/// The summary's section on the library (reuse rate, savings, Table I by source), for runs
/// that used one.
SummarySection librarySection(const LibraryUse& use);
nlohmann::json toJson(const LibraryUse& use);

}  // namespace p2p::eval
