#include "prompts_to_pavement/verify/verifier.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "port_search.hpp"
#include "text_format.hpp"

namespace p2p::verify {

const char* toString(Decision decision) {
  switch (decision) {
    case Decision::verified:
      return "verified";
    case Decision::tuned:
      return "tuned";
    case Decision::unresolved:
      return "unresolved";
    case Decision::rejected:
      return "rejected";
  }
  return "rejected";
}

Verification verifyAndTune(const PerceivedWorld& world, const std::string& patch_xml,
                           const bt::BehaviorTreeFactory& factory,
                           const VerifierSettings& settings) {
  Verification verification;
  verification.seed = settings.copies.seed;
  verification.screen_batch_size = std::max(0, settings.screen_batch_size);
  verification.full_batch_size = settings.rollout.services.mppi.batch_size;
  if (settings.screen_batch_size > 0 && settings.audit_screen) {
    VerifierSettings unscreened = settings;
    unscreened.screen_batch_size = 0;
    unscreened.progress = nullptr;
    const Verification full = verifyAndTune(world, patch_xml, factory, unscreened);
    verification.audit = ScreenAudit{full.decision, full.chosen, full.wall_ms};
  }
  // The screened verification's own wall time, without the audit's.
  const auto start = std::chrono::steady_clock::now();
  verification.verdict = verifyPatch(world, patch_xml, settings);
  const auto finish = [&] {
    verification.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return verification;
  };
  if (verification.verdict.passed()) {
    verification.decision = Decision::verified;
    verification.xml = patch_xml;
    return finish();
  }
  if (verification.verdict.onlyWaited()) {
    verification.decision = Decision::unresolved;
    verification.xml = patch_xml;
    return finish();
  }
  const auto elapsed_s = [&] {
    return detail::fixed1(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  const auto tell = [&](const std::string& line) {
    if (settings.progress) settings.progress(line);
  };
  const std::vector<TunablePort> ports =
      failingLeavesFirst(tunablePorts(patch_xml, factory), verification.verdict);
  tell("verification: as generated " + std::to_string(verification.verdict.passedCount()) + "/" +
       std::to_string(verification.verdict.copies.size()) + " copies pass (" +
       std::to_string(verification.verdict.ranCount()) + " rolled out) after " + elapsed_s() +
       " s; " +
       (ports.empty() ? std::string("no numeric port to search")
                      : "searching " + std::to_string(ports.size()) + " numeric port(s), up to " +
                            std::to_string(settings.max_search_candidates) + " setting(s)"));
  // The search picks the passing setting with the largest clearance, and a screen's
  // clearances are not the drive's (assumed_length 18 cleared more than 36 under the screen,
  // less at the drive's samples): its trials roll every copy out at the drive's samples.
  VerifierSettings search = settings;
  search.screen_batch_size = 0;
  std::optional<Verdict> best;
  for (const TunablePort& port : ports) {
    for (double value : detail::candidateValues(port)) {
      if (static_cast<int>(verification.trials.size()) >= settings.max_search_candidates) break;
      Verdict trial = verifyPatch(world, withPortValue(patch_xml, port, value), search);
      verification.trials.push_back({port.label(), port.value, value, trial.passedCount(),
                                     trial.ranCount(), trial.minClearance()});
      tell("verification: setting " + std::to_string(verification.trials.size()) + ", " +
           detail::settingText(port, value) + ": " + std::to_string(trial.passedCount()) + "/" +
           std::to_string(trial.copies.size()) + " copies pass (" +
           std::to_string(trial.ranCount()) + " rolled out), " + elapsed_s() + " s so far");
      if (trial.passed() && (!best || trial.minClearance() > best->minClearance())) {
        verification.chosen = detail::settingText(port, value);
        best = std::move(trial);
      }
    }
    // The first port that has a passing setting is the one to change: one change at a time.
    if (best) break;
  }
  if (best) {
    verification.decision = Decision::tuned;
    verification.xml = best->xml;
  }
  return finish();
}

}  // namespace p2p::verify
