#include "prompts_to_pavement/eval/diff.hpp"

#include <iomanip>
#include <map>
#include <sstream>
#include <utility>

namespace p2p::eval {
namespace {

using runner::RunRecord;

std::string diffRunName(const RunRecord& record) {
  return record.scenario + " (" + record.mode + ")";
}

std::string withDigits(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::string diffCountsText(const std::map<std::string, int>& counts) {
  if (counts.empty()) return "none";
  std::string text;
  for (const auto& [name, count] : counts) {
    text += (text.empty() ? "" : ", ") + name + " " + std::to_string(count);
  }
  return text;
}

std::string orNone(const std::string& text) {
  return text.empty() ? "none" : text;
}

/// The compared fields of a run, each as the text a change line shows.
std::vector<std::pair<const char*, std::string>> comparedFields(const RunRecord& record) {
  return {{"outcome", record.outcome},
          {"pass", record.pass ? "PASS" : "FAIL"},
          {"sim time", withDigits(record.sim_time_s, 1) + " s"},
          {"distance to goal", withDigits(record.distance_to_goal_m, 2) + " m"},
          {"collisions", diffCountsText(record.collisions)},
          {"verifications", diffCountsText(record.verifications)},
          {"operator cause", orNone(record.operator_cause)}};
}

}  // namespace

bool ResultsDiff::regressed() const {
  for (const RunChange& change : changed) {
    if (change.newly_failing) return true;
  }
  return false;
}

ResultsDiff diffResults(const std::vector<RunRecord>& before, const std::vector<RunRecord>& after) {
  ResultsDiff diff;
  std::map<std::string, const RunRecord*> after_by_run;
  for (const RunRecord& record : after) after_by_run[diffRunName(record)] = &record;
  for (const RunRecord& old_run : before) {
    const std::string name = diffRunName(old_run);
    const auto found = after_by_run.find(name);
    if (found == after_by_run.end()) {
      diff.only_before.push_back(name);
      continue;
    }
    const RunRecord& new_run = *found->second;
    after_by_run.erase(found);
    ++diff.compared;
    RunChange change;
    change.run = name;
    const auto old_fields = comparedFields(old_run);
    const auto new_fields = comparedFields(new_run);
    for (std::size_t i = 0; i < old_fields.size(); ++i) {
      if (old_fields[i].second == new_fields[i].second) continue;
      change.fields.push_back(std::string(old_fields[i].first) + ": " + old_fields[i].second +
                              " -> " + new_fields[i].second);
    }
    change.newly_failing = old_run.pass && !new_run.pass;
    if (!change.fields.empty()) diff.changed.push_back(std::move(change));
  }
  for (const auto& [name, record] : after_by_run) diff.only_after.push_back(name);
  return diff;
}

std::string formatDiff(const ResultsDiff& diff) {
  std::ostringstream out;
  for (const RunChange& change : diff.changed) {
    out << change.run << (change.newly_failing ? "  NOW FAILS" : "") << '\n';
    for (const std::string& field : change.fields) out << "  " << field << '\n';
  }
  for (const std::string& name : diff.only_before) out << name << "  only before\n";
  for (const std::string& name : diff.only_after) out << name << "  only after\n";
  out << diff.compared << " runs compared, " << diff.changed.size() << " changed";
  int failing = 0;
  for (const RunChange& change : diff.changed) failing += change.newly_failing ? 1 : 0;
  if (failing > 0) out << ", " << failing << " passed before and fail now";
  out << '\n';
  return out.str();
}

}  // namespace p2p::eval
