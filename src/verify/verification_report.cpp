#include <set>
#include <sstream>

#include "prompts_to_pavement/verify/verifier.hpp"
#include "text_format.hpp"

namespace p2p::verify {
namespace {

using detail::fixed1;

}  // namespace

std::string Verification::summary() const {
  const int copies = static_cast<int>(verdict.copies.size());
  std::ostringstream out;
  out << "verification: " << toString(decision) << ", as generated " << verdict.passedCount() << "/"
      << copies << " copies pass";
  if (verdict.ranCount() < copies) out << " (" << verdict.ranCount() << " rolled out)";
  if (decision == Decision::verified) {
    out << " (min clearance " << fixed1(verdict.minClearance()) << " m)";
  }
  if (!trials.empty()) {
    out << "; " << trials.size() << " port setting(s) tried";
    if (decision == Decision::tuned) out << ", chosen " << chosen;
  }
  if (decision != Decision::verified && !verdict.findings().empty()) {
    out << "; " << verdict.findings().front();
  }
  if (screen_batch_size > 0) {
    const int screened = verdict.screenPassedCount();
    out << "; the screen (" << screen_batch_size << " MPPI samples) passed " << screened
        << " of the " << verdict.ranCount() << " copies rolled out";
    if (screened < verdict.ranCount()) {
      out << ", the other " << verdict.ranCount() - screened << " again at " << full_batch_size;
    }
    if (audit) {
      out << "; audit without the screen: " << toString(audit->decision);
      if (!audit->chosen.empty()) out << ", chosen " << audit->chosen;
      out << (screenDisagrees() ? " (DISAGREES)" : " (agrees)") << ", " << fixed1(audit->wall_ms)
          << " ms";
    }
  }
  out << "; seed " << seed << ", " << fixed1(wall_ms) << " ms";
  return out.str();
}

bool Verification::screenDisagrees() const {
  return audit && (audit->decision != decision || audit->chosen != chosen);
}

std::string Verification::reason() const {
  std::ostringstream out;
  out << "the patch fails verification in " << verdict.ranCount() - verdict.passedCount() << " of "
      << verdict.ranCount() << " copies of the perceived world rolled out: ";
  const auto findings = verdict.findings();
  for (std::size_t i = 0; i < findings.size(); ++i) out << (i ? "; " : "") << findings[i];
  if (!trials.empty()) {
    std::set<std::string> ports;
    for (const SearchTrial& trial : trials) ports.insert(trial.port);
    out << "; no setting of ";
    bool first = true;
    for (const std::string& port : ports) {
      out << (first ? "" : ", ") << port;
      first = false;
    }
    out << " within the catalog's ranges passes every copy (" << trials.size() << " tried)";
  }
  return out.str();
}

nlohmann::json Verification::toJson() const {
  nlohmann::json outcomes = nlohmann::json::array();
  for (const CopyOutcome& copy : verdict.copies) {
    outcomes.push_back({{"index", copy.index},
                        {"seed", copy.seed},
                        {"reaction_delay_s", copy.reaction_delay_s},
                        {"passed", copy.passed},
                        {"outcome", toString(copy.outcome)},
                        {"finding", copy.finding},
                        {"min_clearance_m", copy.min_clearance_m},
                        {"stood_still", copy.stood_still},
                        {"leaf", copy.leaf},
                        {"end_time_s", copy.end_time_s}});
    if (copy.screen_outcome) outcomes.back()["screen_outcome"] = toString(*copy.screen_outcome);
  }
  nlohmann::json search = nlohmann::json::array();
  for (const SearchTrial& trial : trials) {
    search.push_back({{"port", trial.port},
                      {"from", trial.from},
                      {"to", trial.to},
                      {"passed", trial.passed},
                      {"copies", trial.copies},
                      {"min_clearance_m", trial.min_clearance_m}});
  }
  nlohmann::json rollouts = {{"full_batch_size", full_batch_size},
                             {"screen_batch_size", screen_batch_size}};
  if (screen_batch_size > 0) rollouts["screen_passed"] = verdict.screenPassedCount();
  if (audit) {
    rollouts["audit"] = {{"decision", toString(audit->decision)},
                         {"chosen", audit->chosen},
                         {"agrees", !screenDisagrees()},
                         {"wall_ms", audit->wall_ms}};
  }
  return {{"decision", toString(decision)},
          {"copies", verdict.copies.size()},
          {"seed", seed},
          {"passed", verdict.passedCount()},
          {"rolled_out", verdict.ranCount()},
          {"outcomes", outcomes},
          {"findings", verdict.findings()},
          {"search", search},
          {"chosen", chosen},
          {"rollouts", rollouts},
          {"wall_ms", wall_ms}};
}

}  // namespace p2p::verify
