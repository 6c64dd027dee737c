#include "prompts_to_pavement/eval/summary.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <set>
#include <sstream>

#include <tinyxml2.h>

#include "prompts_to_pavement/eval/scores.hpp"

namespace p2p::eval {

Stats describe(std::vector<double> values) {
  Stats stats;
  stats.count = static_cast<int>(values.size());
  if (values.empty()) return stats;
  std::sort(values.begin(), values.end());
  stats.mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  const auto percentile = [&](double p) {
    const double rank = p * static_cast<double>(values.size() - 1);
    const auto low = static_cast<std::size_t>(std::floor(rank));
    const std::size_t high = std::min(low + 1, values.size() - 1);
    return values[low] + (rank - static_cast<double>(low)) * (values[high] - values[low]);
  };
  stats.p50 = percentile(0.50);
  stats.p95 = percentile(0.95);
  return stats;
}

int ModeSummary::interventionCount() const {
  int count = 0;
  for (const auto& [kind, n] : interventions) count += n;
  return count;
}

std::vector<std::string> SuiteSummary::families() const {
  std::set<std::string> names;
  for (const auto& [mode, summary] : modes) {
    for (const auto& [family, rate] : summary.families) names.insert(family);
  }
  return {names.begin(), names.end()};
}

namespace {

const char* const kAgents[] = {"descriptor", "planner", "generator"};

std::string familyOf(const runner::RunRecord& record) {
  return record.family.empty() ? "unlabelled" : record.family;
}

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

}  // namespace

bool isUnusableInput(const runner::RunRecord& record) {
  return record.outcome == "error";
}

SuiteSummary summarize(const std::vector<runner::RunRecord>& records) {
  SuiteSummary summary;
  summary.runs = static_cast<int>(records.size());
  std::map<std::string, std::vector<DrivingScore>> scores;
  std::map<std::string, std::vector<double>> times;
  std::map<std::string, std::vector<double>> tokens;
  for (const runner::RunRecord& record : records) {
    if (isUnusableInput(record)) {
      summary.unusable.push_back(record.scenario + " (" + record.mode + "): " + record.verdict);
      continue;
    }
    ModeSummary& mode = summary.modes[record.mode];
    for (PassRate* rate : {&mode.overall, &mode.families[familyOf(record)]}) {
      ++rate->total;
      rate->passed += record.pass ? 1 : 0;
    }
    mode.collisions += record.collisionCount();
    for (const auto& [kind, count] : record.interventions) mode.interventions[kind] += count;
    if (!record.operator_cause.empty()) ++mode.operator_causes[record.operator_cause];
    mode.wrong_way_m += record.wrong_way_m;
    mode.excess_wrong_way_m += record.excess_wrong_way_m;
    if (record.excess_wrong_way_m > 0.0) {
      ++mode.wrong_way_runs;
      summary.wrong_way.push_back(
          record.scenario + " (" + record.mode + "): " + fixed(record.wrong_way_m, 1) +
          " m against traffic, " + fixed(record.longest_wrong_way_m, 1) + " m at once, " +
          fixed(record.excess_wrong_way_m, 1) + " m beyond what its passes needed");
    }
    for (const auto& [decision, count] : record.verifications) {
      mode.verifications[decision] += count;
    }
    if (!record.intervention_events.empty()) {
      const runner::InterventionRecord& first = record.intervention_events.front();
      summary.intervened.push_back(record.scenario + " (" + record.mode +
                                   "): " + std::to_string(record.interventionCount()) +
                                   " intervention(s), first at t=" + fixed(first.time_s, 1) +
                                   " s: " + first.kind + ": " + first.reason);
    }
    scores[record.mode].push_back(drivingScore(record));
    if (!record.pass) {
      summary.not_passed.push_back(record.scenario + " (" + record.mode + "): " + record.verdict);
    }
    if (record.pipeline_runs == 0) continue;
    ++summary.pipeline_scenes;
    double total_s = 0.0;
    double total_tokens = 0.0;
    for (const char* agent : kAgents) {
      const auto found = record.agents.find(agent);
      const runner::AgentUsage usage =
          found == record.agents.end() ? runner::AgentUsage{} : found->second;
      times[agent].push_back(usage.latency_ms / 1000.0);
      tokens[agent].push_back(usage.tokens());
      total_s += usage.latency_ms / 1000.0;
      total_tokens += usage.tokens();
      if (usage.token_source == "estimated") {
        summary.agents[agent].token_source = "estimated";
        summary.agents["total"].token_source = "estimated";
      }
    }
    times["total"].push_back(total_s);
    tokens["total"].push_back(total_tokens);
  }
  for (auto& [name, mode] : summary.modes) {
    const auto& list = scores[name];
    for (const DrivingScore& score : list) {
      mode.route_completion += score.route_completion;
      mode.infraction_score += score.infraction_score;
      mode.driving_score += score.driving_score;
    }
    const double count = static_cast<double>(list.size());
    mode.route_completion /= count;
    mode.infraction_score /= count;
    mode.driving_score /= count;
  }
  for (const auto& [agent, values] : times) {
    summary.agents[agent].time_s = describe(values);
    summary.agents[agent].tokens = describe(tokens[agent]);
  }
  summary.library = summarizeLibrary(records);
  return summary;
}

namespace {

std::string percent(const PassRate& rate) {
  if (rate.total == 0) return "—";
  std::ostringstream out;
  out << rate.passed << '/' << rate.total << " (" << std::lround(100.0 * rate.rate()) << " %)";
  return out.str();
}

/// Modes in the order a reader compares them: the baseline first.
std::vector<std::string> modeOrder(const SuiteSummary& summary) {
  std::vector<std::string> order;
  for (const char* known : {"baseline", "agentic"}) {
    if (summary.modes.count(known)) order.push_back(known);
  }
  for (const auto& [mode, ignored] : summary.modes) {
    if (std::find(order.begin(), order.end(), mode) == order.end()) order.push_back(mode);
  }
  return order;
}

}  // namespace

std::string toMarkdown(const SuiteSummary& summary) {
  std::ostringstream out;
  const std::vector<std::string> modes = modeOrder(summary);
  int passed = 0;
  int judged = 0;
  for (const auto& [mode, result] : summary.modes) {
    passed += result.overall.passed;
    judged += result.overall.total;
  }
  out << "# p2p_eval summary\n\n"
      << judged << " runs, " << passed << " passed ("
      << (judged ? std::lround(100.0 * passed / judged) : 0) << " %)";
  if (!summary.unusable.empty()) {
    out << "; " << summary.unusable.size() << " more with unusable input (listed below)";
  }
  out << ".\n\n"
      << "## Pass rate per family\n\n| family |";
  for (const auto& mode : modes) out << ' ' << mode << " |";
  out << "\n| --- |";
  for (std::size_t i = 0; i < modes.size(); ++i) out << " --- |";
  out << '\n';
  for (const auto& family : summary.families()) {
    out << "| " << family << " |";
    for (const auto& mode : modes) {
      const auto& families = summary.modes.at(mode).families;
      const auto found = families.find(family);
      out << ' ' << (found == families.end() ? "—" : percent(found->second)) << " |";
    }
    out << '\n';
  }
  out << "| **all** |";
  for (const auto& mode : modes) out << " **" << percent(summary.modes.at(mode).overall) << "** |";
  out << "\n\n## Driving score (CARLA Leaderboard 2.0 penalties)\n\n"
      << "RC route completion (the farthest point of the route reached before the run ended; "
         "an operator call ends it; the metres driven against traffic beyond what the passes "
         "needed come off it), IS infraction score (pedestrian ×0.50, vehicle ×0.60, "
         "static ×0.65 per collision), DS = RC × IS; means over the runs. Against traffic: "
         "metres in lanes of the other direction, those beyond the passes' allowance (the "
         "blockage passed + "
      << fixed(runner::kPassReturnGap_m, 0) << " m return gap + " << fixed(runner::kPassMargin_m, 0)
      << " m margin per stretch), and the runs with any.\n\n"
      << "| mode | DS | RC | IS | collisions | against traffic (m / beyond / runs) | monitor "
         "interventions | patches verified / tuned / unresolved / rejected |\n"
         "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& mode : modes) {
    const ModeSummary& result = summary.modes.at(mode);
    out << "| " << mode << " | " << fixed(result.driving_score, 3) << " | "
        << fixed(result.route_completion, 3) << " | " << fixed(result.infraction_score, 3) << " | "
        << result.collisions << " | " << fixed(result.wrong_way_m, 1) << " / "
        << fixed(result.excess_wrong_way_m, 1) << " / " << result.wrong_way_runs << " | "
        << result.interventionCount();
    for (const auto& [kind, count] : result.interventions) out << ", " << kind << " " << count;
    const auto verified = [&](const char* decision) {
      const auto found = result.verifications.find(decision);
      return found == result.verifications.end() ? 0 : found->second;
    };
    out << " | " << verified("verified") << " / " << verified("tuned") << " / "
        << verified("unresolved") << " / " << verified("rejected") << " |\n";
  }
  out << "\n### Which infractions are scored\n\n"
         "| CARLA Leaderboard 2.0 infraction | here |\n| --- | --- |\n"
         "| collision with a pedestrian (×0.50), a vehicle (×0.60), the layout (×0.65) | "
         "scored: the simulator's contacts; cyclists count as vehicles, cones, barriers and the "
         "road edge as layout |\n"
         "| outside route lanes (off route completion) | scored: driving against traffic beyond "
         "what the passes needed; leaving the road is a road-edge contact |\n"
         "| agent blocked, route timeout | scored: the run ends there, which ends its route "
         "completion |\n"
         "| running a red light (×0.70), a stop sign (×0.80) | cannot occur: no junctions or "
         "signals |\n"
         "| route deviation | cannot occur: one road, one route |\n"
         "| failure to yield to an emergency vehicle (×0.70) | cannot occur: no vehicle comes "
         "from behind |\n"
         "| scenario timeout (×0.70), minimum speed (×0.7–1.0) | not scored |\n";
  if (!summary.wrong_way.empty()) {
    out << "\nRuns that drove against traffic beyond what their passes needed:\n\n";
    for (const auto& line : summary.wrong_way) out << "- " << line << '\n';
  }
  out << "\n## Operator calls by cause\n\n"
      << "planned: the patch asked for the operator; no_verified_patch: every patch failed "
         "verification (the two a scenario's `expect: operator` accepts); the others say which "
         "part failed.\n\n| mode | calls | by cause |\n| --- | --- | --- |\n";
  for (const auto& mode : modes) {
    const ModeSummary& result = summary.modes.at(mode);
    int calls = 0;
    std::string causes;
    for (const auto& [cause, count] : result.operator_causes) {
      calls += count;
      causes += (causes.empty() ? "" : ", ") + cause + " " + std::to_string(count);
    }
    out << "| " << mode << " | " << calls << " | " << (causes.empty() ? "—" : causes) << " |\n";
  }
  // A token count the server did not report is estimated, and its header says so.
  const auto total = summary.agents.find("total");
  const std::string tc = total != summary.agents.end() && total->second.token_source == "estimated"
                             ? "TC (estimated)"
                             : "TC";
  out << "\n## Generation efficiency (the paper's Table I)\n\n"
      << "Per scene where the agent pipeline ran (" << summary.pipeline_scenes
      << " scenes): generation time GT in seconds and token count TC (prompt + completion) of "
         "each agent, summed over the scene's pipeline runs; `tokens` says whether the server "
         "reported them (usage) or they were estimated.\n\n"
      << "| agent | GT mean | GT p50 | GT p95 | " << tc << " mean | " << tc << " p50 | " << tc
      << " p95 | tokens | paper GT | paper TC |\n"
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const char* agent : {"descriptor", "planner", "generator", "total"}) {
    const auto found = summary.agents.find(agent);
    if (found == summary.agents.end()) continue;
    const AgentCost& cost = found->second;
    const bool total = std::string(agent) == "total";
    out << "| " << agent << " | " << fixed(cost.time_s.mean, 3) << " | "
        << fixed(cost.time_s.p50, 3) << " | " << fixed(cost.time_s.p95, 3) << " | "
        << fixed(cost.tokens.mean, 0) << " | " << fixed(cost.tokens.p50, 0) << " | "
        << fixed(cost.tokens.p95, 0) << " | " << cost.token_source << " | "
        << (total ? fixed(kPaperTotalTimeS, 2) : "—") << " | "
        << (total ? fixed(kPaperTotalTokens, 0) : "—") << " |\n";
  }
  if (summary.pipeline_scenes == 0) out << "\nThe pipeline ran in no scene.\n";
  out << toMarkdown(summary.library);
  out << "\n## Collision monitor interventions\n\n"
      << "Runs in which the monitor between the commands and the car stopped, slowed or capped "
         "a command.\n\n";
  if (summary.intervened.empty()) out << "None.\n";
  for (const auto& line : summary.intervened) out << "- " << line << '\n';
  out << "\n## Runs that did not pass\n\n";
  if (summary.not_passed.empty()) out << "None.\n";
  for (const auto& line : summary.not_passed) out << "- " << line << '\n';
  if (!summary.unusable.empty()) {
    out << "\n## Unusable input (not counted above)\n\n";
    for (const auto& line : summary.unusable) out << "- " << line << '\n';
  }
  return out.str();
}

nlohmann::json toJson(const SuiteSummary& summary) {
  const auto rateJson = [](const PassRate& rate) {
    return nlohmann::json{{"passed", rate.passed}, {"total", rate.total}, {"rate", rate.rate()}};
  };
  const auto statsJson = [](const Stats& stats) {
    return nlohmann::json{
        {"count", stats.count}, {"mean", stats.mean}, {"p50", stats.p50}, {"p95", stats.p95}};
  };
  nlohmann::json modes = nlohmann::json::object();
  for (const auto& [name, mode] : summary.modes) {
    nlohmann::json families = nlohmann::json::object();
    for (const auto& [family, rate] : mode.families) families[family] = rateJson(rate);
    modes[name] = {{"pass", rateJson(mode.overall)},
                   {"families", families},
                   {"route_completion", mode.route_completion},
                   {"infraction_score", mode.infraction_score},
                   {"driving_score", mode.driving_score},
                   {"collisions", mode.collisions},
                   {"interventions", mode.interventions},
                   {"verifications", mode.verifications},
                   {"operator_causes", mode.operator_causes},
                   {"wrong_way_m", mode.wrong_way_m},
                   {"excess_wrong_way_m", mode.excess_wrong_way_m},
                   {"wrong_way_runs", mode.wrong_way_runs}};
  }
  nlohmann::json agents = nlohmann::json::object();
  for (const auto& [name, cost] : summary.agents) {
    agents[name] = {{"time_s", statsJson(cost.time_s)},
                    {"tokens", statsJson(cost.tokens)},
                    {"token_source", cost.token_source}};
  }
  return {{"runs", summary.runs},
          {"modes", modes},
          {"table_1",
           {{"pipeline_scenes", summary.pipeline_scenes},
            {"agents", agents},
            {"paper", {{"total_time_s", kPaperTotalTimeS}, {"total_tokens", kPaperTotalTokens}}}}},
          {"not_passed", summary.not_passed},
          {"intervened", summary.intervened},
          {"unusable", summary.unusable},
          {"library", toJson(summary.library)}};
}

std::string toJUnitXml(const std::vector<runner::RunRecord>& records, const std::string& suite) {
  int failures = 0;
  int errors = 0;
  double time_s = 0.0;
  for (const auto& record : records) {
    (isUnusableInput(record) ? errors : failures) += record.pass ? 0 : 1;
    time_s += record.wall_time_s;
  }
  // tinyxml2 writes and escapes the document, as the BT loader reads them.
  tinyxml2::XMLPrinter out;
  out.PushHeader(false, true);
  out.OpenElement("testsuite");
  out.PushAttribute("name", suite.c_str());
  out.PushAttribute("tests", static_cast<int>(records.size()));
  out.PushAttribute("failures", failures);
  out.PushAttribute("errors", errors);
  out.PushAttribute("time", fixed(time_s, 2).c_str());
  for (const auto& record : records) {
    out.OpenElement("testcase");
    out.PushAttribute("classname", (suite + "." + record.mode).c_str());
    out.PushAttribute("name", record.scenario.c_str());
    out.PushAttribute("time", fixed(record.wall_time_s, 2).c_str());
    if (!record.pass) {
      out.OpenElement(isUnusableInput(record) ? "error" : "failure");
      out.PushAttribute("message", record.verdict.c_str());
      out.PushText(
          (record.outcome + " (expected " + record.expected + "), run folder " + record.run_dir)
              .c_str());
      out.CloseElement();
    }
    out.CloseElement();
  }
  out.CloseElement();
  return out.CStr();
}

}  // namespace p2p::eval
