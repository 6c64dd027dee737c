#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <thread>

#include "prompts_to_pavement/verify/verifier.hpp"

namespace p2p::verify {

const char* toString(CopyEnding ending) {
  switch (ending) {
    case CopyEnding::patch_succeeded:
      return "patch_succeeded";
    case CopyEnding::goal_reached:
      return "goal_reached";
    case CopyEnding::collision:
      return "collision";
    case CopyEnding::road_departure:
      return "road_departure";
    case CopyEnding::monitor_stop:
      return "monitor_stop";
    case CopyEnding::patch_failed:
      return "patch_failed";
    case CopyEnding::operator_requested:
      return "operator_requested";
    case CopyEnding::patch_unfinished:
      return "patch_unfinished";
    case CopyEnding::not_run:
      return "not_run";
  }
  return "not_run";
}

bool isPassingOutcome(CopyEnding outcome) {
  return outcome == CopyEnding::patch_succeeded || outcome == CopyEnding::goal_reached;
}

bool CopyOutcome::onlyWaited() const {
  // A patch that fails within a second of the swap failed at its start: it waited for
  // nothing, and swapped it would fail the same way.
  constexpr double kLeastWait_s = 1.0;
  const bool waited_then_failed = outcome == CopyEnding::patch_failed && end_time_s >= kLeastWait_s;
  return !passed && stood_still && (waited_then_failed || outcome == CopyEnding::patch_unfinished);
}

bool Verdict::passed() const {
  return !copies.empty() && passedCount() == static_cast<int>(copies.size());
}

bool Verdict::onlyWaited() const {
  return !passed() && std::all_of(copies.begin(), copies.end(), [](const CopyOutcome& c) {
    return c.passed || c.onlyWaited() || !c.ran();
  });
}

int Verdict::passedCount() const {
  return static_cast<int>(
      std::count_if(copies.begin(), copies.end(), [](const CopyOutcome& c) { return c.passed; }));
}

int Verdict::screenPassedCount() const {
  return static_cast<int>(std::count_if(copies.begin(), copies.end(), [](const CopyOutcome& c) {
    return c.screen_outcome && isPassingOutcome(*c.screen_outcome);
  }));
}

int Verdict::ranCount() const {
  return static_cast<int>(
      std::count_if(copies.begin(), copies.end(), [](const CopyOutcome& c) { return c.ran(); }));
}

std::vector<std::string> Verdict::findings() const {
  // Grouped by what happened and with what, so "collides with T1" in five copies at
  // slightly different times reads as one finding.
  std::map<std::string, std::pair<int, std::string>> groups;
  std::vector<std::string> order;
  for (const CopyOutcome& copy : copies) {
    if (copy.passed || !copy.ran()) continue;
    const std::string key = copy.finding.substr(0, copy.finding.find(" at t = "));
    auto [it, inserted] = groups.try_emplace(key, 0, copy.finding);
    if (inserted) order.push_back(key);
    ++it->second.first;
  }
  std::stable_sort(order.begin(), order.end(), [&](const std::string& a, const std::string& b) {
    return groups[a].first > groups[b].first;
  });
  std::vector<std::string> findings;
  for (const std::string& key : order) {
    const auto& [count, first] = groups[key];
    findings.push_back(first + " (" + std::to_string(count) + " of " + std::to_string(ranCount()) +
                       " copies)");
  }
  return findings;
}

double Verdict::minClearance() const {
  double least = std::numeric_limits<double>::infinity();
  for (const CopyOutcome& copy : copies) {
    if (copy.ran()) least = std::min(least, copy.min_clearance_m);
  }
  return std::isfinite(least) ? least : 0.0;
}

Verdict verifyPatch(const PerceivedWorld& world, const std::string& patch_xml,
                    const VerifierSettings& settings) {
  Verdict verdict;
  verdict.xml = patch_xml;
  const std::vector<WorldCopy> copies =
      makeCopies(world, lanesUsedBy(patch_xml, world), settings.copies);
  verdict.copies.resize(copies.size());
  std::atomic<std::size_t> next{0};
  // The lowest index of a copy that decided the verdict; copies after it are not needed.
  std::atomic<std::size_t> deciding{copies.size()};
  // Every copy drives on the same road: its costmap is made once.
  RolloutSettings full = settings.rollout;
  full.services.own_direction = world.own_direction;
  full.services.road_costmap = std::make_shared<const planning::Costmap>(
      nav::roadCostmap(toScenario(world, {}, 0.0), full.services));
  RolloutSettings screen = full;
  screen.services.mppi.batch_size = settings.screen_batch_size;
  // The copy's outcome: the screen's where it passes, else the full configuration's.
  const auto decide = [&](std::size_t i, const std::function<bool()>& not_needed) {
    if (settings.screen_batch_size <= 0) {
      return rollout(world, copies[i], patch_xml, full, not_needed);
    }
    CopyOutcome screened = rollout(world, copies[i], patch_xml, screen, not_needed);
    screened.screen_outcome = screened.outcome;
    if (not_needed() || screened.passed) return screened;
    CopyOutcome decided = rollout(world, copies[i], patch_xml, full, not_needed);
    decided.screen_outcome = screened.outcome;
    return decided;
  };
  const auto work = [&] {
    for (std::size_t i = next++; i < copies.size(); i = next++) {
      const auto not_needed = [&, i] { return i > deciding.load(); };
      if (not_needed()) continue;
      CopyOutcome outcome = decide(i, not_needed);
      if (settings.stop_at_first_failure && !outcome.passed && !outcome.onlyWaited()) {
        std::size_t lowest = deciding.load();
        while (i < lowest && !deciding.compare_exchange_weak(lowest, i)) {
        }
      }
      verdict.copies[i] = std::move(outcome);
    }
  };
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t threads = std::min<std::size_t>(
      copies.size(), static_cast<std::size_t>(settings.threads > 0 ? settings.threads : hardware));
  std::vector<std::thread> helpers;
  for (std::size_t i = 1; i < threads; ++i) helpers.emplace_back(work);
  work();
  for (std::thread& helper : helpers) helper.join();
  for (std::size_t i = deciding.load() + 1; i < copies.size(); ++i) {
    verdict.copies[i] = CopyOutcome{};
    verdict.copies[i].index = copies[i].index;
    verdict.copies[i].seed = copies[i].seed;
    verdict.copies[i].reaction_delay_s = copies[i].reaction_delay_s;
    verdict.copies[i].outcome = CopyEnding::not_run;
  }
  return verdict;
}

}  // namespace p2p::verify
