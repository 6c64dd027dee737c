#include "prompts_to_pavement/eval/library_summary.hpp"

#include <iomanip>
#include <numeric>
#include <sstream>

#include "prompts_to_pavement/eval/summary.hpp"

namespace p2p::eval {
namespace {

std::string decimals(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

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

std::string toMarkdown(const LibraryUse& use) {
  if (!use.used()) return "";
  std::ostringstream out;
  out << "\n## Patch library\n\n"
      << use.lookups << " failures looked up, " << use.reused_s.size() << " repaired from the "
      << "library (reuse rate " << decimals(100.0 * use.reuseRate(), 0) << " %), " << use.stored
      << " patches stored; the reuses saved " << decimals(use.tokens_saved, 0) << " tokens and "
      << decimals(use.agents_s_saved, 2) << " s of the agents' generation.\n\n"
      << "Table I by source, per swapped repair: wall time from the root FAILURE to the swap "
         "(agents or lookup, validation, verification) and tokens.\n\n"
      << "| source | repairs | time mean s | time p50 s | time p95 s | tokens mean | tokens p95 |\n"
         "| --- | --- | --- | --- | --- | --- | --- |\n";
  const auto row = [&out](const char* source, const std::vector<double>& seconds,
                          const std::vector<double>& tokens) {
    const Stats time = describe(seconds);
    const Stats count = describe(tokens);
    out << "| " << source << " | " << time.count << " | " << decimals(time.mean, 3) << " | "
        << decimals(time.p50, 3) << " | " << decimals(time.p95, 3) << " | "
        << decimals(count.mean, 0) << " | " << decimals(count.p95, 0) << " |\n";
  };
  row("agents (generated)", use.generated_s, use.generated_tokens);
  row("library (reused)", use.reused_s, use.reused_tokens);
  return out.str();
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
