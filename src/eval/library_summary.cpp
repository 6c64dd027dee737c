#include "prompts_to_pavement/eval/library_summary.hpp"

#include <iomanip>
#include <numeric>
#include <sstream>

#include "prompts_to_pavement/eval/summary.hpp"

namespace p2p::eval {
namespace {

nlohmann::json describedJson(const Stats& stats) {
  return {{"count", stats.count}, {"mean", stats.mean}, {"p50", stats.p50}, {"p95", stats.p95}};
}

}  // namespace

double LibraryUse::reuseRate() const {
  return lookups > 0 ? static_cast<double>(reused_s.size()) / lookups : 0.0;
}

LibraryUse summarizeLibrary(const std::vector<runner::RunRecord>& records) {
  LibraryUse use;
  for (const runner::RunRecord& record : records) {
    if (isUnusableInput(record)) continue;
    use.lookups += record.library_lookups;
    use.stored += record.library_stored;
    for (const runner::RepairRecord& repair : record.repairs) {
      const bool reused = repair.source == "library";
      (reused ? use.reused_s : use.generated_s).push_back(repair.repair_ms / 1000.0);
      (reused ? use.reused_tokens : use.generated_tokens).push_back(repair.tokens);
      if (!reused) continue;
      use.tokens_saved += repair.tokens_saved;
      use.agents_s_saved += repair.ms_saved / 1000.0;
    }
  }
  return use;
}

SummarySection librarySection(const LibraryUse& use) {
  SummarySection section;
  section.id = "patch_library";
  section.title = "Patch library";
  section.intro = std::to_string(use.lookups) + " failures looked up, " +
                  std::to_string(use.reused_s.size()) + " repaired from the library (reuse rate " +
                  fixed(100.0 * use.reuseRate(), 0) + " %), " + std::to_string(use.stored) +
                  " patches stored; the reuses saved " + fixed(use.tokens_saved, 0) +
                  " tokens and " + fixed(use.agents_s_saved, 2) +
                  " s of the agents' generation. Table I by source, per swapped repair: wall "
                  "time from the root FAILURE to the swap (agents or lookup, validation, "
                  "verification) and tokens.";
  section.header = {"source",     "repairs",     "time mean s", "time p50 s",
                    "time p95 s", "tokens mean", "tokens p95"};
  const auto row = [&section](const char* source, const std::vector<double>& seconds,
                              const std::vector<double>& tokens) {
    const Stats time = describe(seconds);
    const Stats count = describe(tokens);
    section.rows.push_back({source, std::to_string(time.count), fixed(time.mean, 3),
                            fixed(time.p50, 3), fixed(time.p95, 3), fixed(count.mean, 0),
                            fixed(count.p95, 0)});
  };
  row("agents (generated)", use.generated_s, use.generated_tokens);
  row("library (reused)", use.reused_s, use.reused_tokens);
  return section;
}

nlohmann::json toJson(const LibraryUse& use) {
  return {{"lookups", use.lookups},
          {"stored", use.stored},
          {"reused", use.reused_s.size()},
          {"reuse_rate", use.reuseRate()},
          {"tokens_saved", use.tokens_saved},
          {"agents_s_saved", use.agents_s_saved},
          {"table_1",
           {{"generated",
             {{"time_s", describedJson(describe(use.generated_s))},
              {"tokens", describedJson(describe(use.generated_tokens))}}},
            {"reused",
             {{"time_s", describedJson(describe(use.reused_s))},
              {"tokens", describedJson(describe(use.reused_tokens))}}}}}};
}

}  // namespace p2p::eval
