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

}  // namespace

std::string familyOf(const runner::RunRecord& record) {
  return record.family.empty() ? "unlabelled" : record.family;
}

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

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
    mode.longest_wrong_way_m = std::max(mode.longest_wrong_way_m, record.longest_wrong_way_m);
    const bool beyond_goal = record.beyond_goal_m > runner::kBeyondGoalTolerance_m;
    if (record.excess_wrong_way_m > 0.0) ++mode.wrong_way_runs;
    if (beyond_goal) ++mode.beyond_goal_runs;
    if (record.excess_wrong_way_m > 0.0 || beyond_goal) {
      summary.wrong_way.push_back(
          record.scenario + " (" + record.mode + "): " + fixed(record.wrong_way_m, 1) +
          " m against traffic, " + fixed(record.longest_wrong_way_m, 1) + " m at once, " +
          fixed(record.excess_wrong_way_m, 1) + " m beyond what its passes needed, " +
          fixed(record.beyond_goal_m, 1) + " m beyond its goal");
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

/// A part with its id and heading, to be filled.
SummarySection titled(std::string id, std::string title, int level = 2) {
  SummarySection section;
  section.id = std::move(id);
  section.title = std::move(title);
  section.level = level;
  return section;
}

SummarySection passRates(const SuiteSummary& summary, const std::vector<std::string>& modes) {
  SummarySection section = titled("pass_rates", "Pass rate per family");
  section.header = {"family"};
  section.header.insert(section.header.end(), modes.begin(), modes.end());
  for (const auto& family : summary.families()) {
    std::vector<std::string> row = {family};
    for (const auto& mode : modes) {
      const auto& families = summary.modes.at(mode).families;
      const auto found = families.find(family);
      row.push_back(found == families.end() ? "—" : percent(found->second));
    }
    section.rows.push_back(row);
  }
  std::vector<std::string> total = {"all"};
  for (const auto& mode : modes) total.push_back(percent(summary.modes.at(mode).overall));
  section.rows.push_back(total);
  section.total_row = true;
  return section;
}

SummarySection drivingScores(const SuiteSummary& summary, const std::vector<std::string>& modes) {
  SummarySection section =
      titled("driving_score", "Driving score (CARLA Leaderboard 2.0 penalties)");
  section.intro =
      "RC route completion (the farthest point of the route reached before the run ended; an "
      "operator call ends it; the metres driven against traffic beyond what the passes needed "
      "come off it), IS infraction score (pedestrian ×0.50, vehicle ×0.60, static ×0.65 per "
      "collision), DS = RC × IS; means over the runs. Against traffic: metres in lanes of the "
      "other direction, the longest single stretch, those beyond the passes' allowance (the "
      "blockage passed + " +
      fixed(runner::kPassReturnGap_m, 0) + " m return gap + " + fixed(runner::kPassMargin_m, 0) +
      " m margin per stretch), and the runs with any; runs beyond their goal (more than " +
      fixed(runner::kBeyondGoalTolerance_m, 0) + " m). Either fails a run whatever its outcome.";
  section.header = {"mode",
                    "DS",
                    "RC",
                    "IS",
                    "collisions",
                    "against traffic (m / longest / beyond / runs)",
                    "beyond goal",
                    "monitor interventions",
                    "patches verified / tuned / unresolved / rejected"};
  for (const auto& mode : modes) {
    const ModeSummary& result = summary.modes.at(mode);
    std::string interventions = std::to_string(result.interventionCount());
    for (const auto& [kind, count] : result.interventions) {
      interventions += ", " + kind + " " + std::to_string(count);
    }
    const auto verified = [&](const char* decision) {
      const auto found = result.verifications.find(decision);
      return std::to_string(found == result.verifications.end() ? 0 : found->second);
    };
    section.rows.push_back(
        {mode, fixed(result.driving_score, 3), fixed(result.route_completion, 3),
         fixed(result.infraction_score, 3), std::to_string(result.collisions),
         fixed(result.wrong_way_m, 1) + " / " + fixed(result.longest_wrong_way_m, 1) + " / " +
             fixed(result.excess_wrong_way_m, 1) + " / " + std::to_string(result.wrong_way_runs),
         std::to_string(result.beyond_goal_runs), interventions,
         verified("verified") + " / " + verified("tuned") + " / " + verified("unresolved") + " / " +
             verified("rejected")});
  }
  return section;
}

SummarySection scoredInfractions() {
  SummarySection section = titled("infractions", "Which infractions are scored", 3);
  section.header = {"CARLA Leaderboard 2.0 infraction", "here"};
  section.rows = {
      {"collision with a pedestrian (×0.50), a vehicle (×0.60), the layout (×0.65)",
       "scored: the simulator's contacts; cyclists count as vehicles, cones, barriers and the "
       "road edge as layout"},
      {"outside route lanes (off route completion)",
       "scored: driving against traffic beyond what the passes needed; leaving the road is a "
       "road-edge contact"},
      {"agent blocked, route timeout",
       "scored: the run ends there, which ends its route completion"},
      {"running a red light (×0.70), a stop sign (×0.80)", "cannot occur: no junctions or signals"},
      {"route deviation", "cannot occur: one road, one route"},
      {"failure to yield to an emergency vehicle (×0.70)",
       "cannot occur: no vehicle comes from behind"},
      {"scenario timeout (×0.70), minimum speed (×0.7–1.0)", "not scored"}};
  return section;
}

SummarySection operatorCauses(const SuiteSummary& summary, const std::vector<std::string>& modes) {
  SummarySection section = titled("operator_causes", "Operator calls by cause");
  section.intro =
      "planned: the patch asked for the operator; no_verified_patch: every patch failed "
      "verification (the two a scenario's `expect: operator` accepts); the others say which "
      "part failed.";
  section.header = {"mode", "calls", "by cause"};
  for (const auto& mode : modes) {
    int calls = 0;
    std::string causes;
    for (const auto& [cause, count] : summary.modes.at(mode).operator_causes) {
      calls += count;
      causes += (causes.empty() ? "" : ", ") + cause + " " + std::to_string(count);
    }
    section.rows.push_back({mode, std::to_string(calls), causes.empty() ? "—" : causes});
  }
  return section;
}

SummarySection tableOne(const SuiteSummary& summary) {
  SummarySection section = titled("table_1", "Generation efficiency (the paper's Table I)");
  section.intro = "Per scene where the agent pipeline ran (" +
                  std::to_string(summary.pipeline_scenes) +
                  " scenes): generation time GT in seconds and token count TC (prompt + "
                  "completion) of each agent, summed over the scene's pipeline runs; `tokens` "
                  "says whether the server reported them (usage) or they were estimated.";
  // A token count the server did not report is estimated, and its header says so.
  const auto total = summary.agents.find("total");
  const std::string tc = total != summary.agents.end() && total->second.token_source == "estimated"
                             ? "TC (estimated)"
                             : "TC";
  section.header = {"agent",     "GT mean",   "GT p50", "GT p95",   tc + " mean",
                    tc + " p50", tc + " p95", "tokens", "paper GT", "paper TC"};
  for (const char* agent : {"descriptor", "planner", "generator", "total"}) {
    const auto found = summary.agents.find(agent);
    if (found == summary.agents.end()) continue;
    const AgentCost& cost = found->second;
    const bool is_total = std::string(agent) == "total";
    section.rows.push_back({agent, fixed(cost.time_s.mean, 3), fixed(cost.time_s.p50, 3),
                            fixed(cost.time_s.p95, 3), fixed(cost.tokens.mean, 0),
                            fixed(cost.tokens.p50, 0), fixed(cost.tokens.p95, 0), cost.token_source,
                            is_total ? fixed(kPaperTotalTimeS, 2) : "—",
                            is_total ? fixed(kPaperTotalTokens, 0) : "—"});
  }
  if (summary.pipeline_scenes == 0) section.outro = "The pipeline ran in no scene.";
  return section;
}

/// A list of runs under a heading, "None." when there are none.
SummarySection runList(std::string id, std::string title, std::string intro,
                       const std::vector<std::string>& items) {
  SummarySection section = titled(std::move(id), std::move(title));
  section.intro = std::move(intro);
  section.items = items;
  section.if_no_items = "None.";
  return section;
}

}  // namespace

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

std::string summaryHeadline(const SuiteSummary& summary) {
  int passed = 0;
  int judged = 0;
  for (const auto& [mode, result] : summary.modes) {
    passed += result.overall.passed;
    judged += result.overall.total;
  }
  std::string line = std::to_string(judged) + " runs, " + std::to_string(passed) + " passed (" +
                     std::to_string(judged ? std::lround(100.0 * passed / judged) : 0) + " %)";
  if (!summary.unusable.empty()) {
    line +=
        "; " + std::to_string(summary.unusable.size()) + " more with unusable input (listed below)";
  }
  return line + ".";
}

std::vector<SummarySection> summarySections(const SuiteSummary& summary) {
  const std::vector<std::string> modes = modeOrder(summary);
  std::vector<SummarySection> sections = {passRates(summary, modes), drivingScores(summary, modes),
                                          scoredInfractions()};
  if (!summary.wrong_way.empty()) {
    SummarySection wrong_way = titled("wrong_way", "");
    wrong_way.intro =
        "Runs that drove against traffic beyond what their passes needed or beyond their goal:";
    wrong_way.items = summary.wrong_way;
    sections.push_back(wrong_way);
  }
  sections.push_back(operatorCauses(summary, modes));
  sections.push_back(tableOne(summary));
  if (summary.library.used()) sections.push_back(librarySection(summary.library));
  sections.push_back(runList("interventions", "Collision monitor interventions",
                             "Runs in which the monitor between the commands and the car stopped, "
                             "slowed or capped a command.",
                             summary.intervened));
  sections.push_back(runList("not_passed", "Runs that did not pass", "", summary.not_passed));
  if (!summary.unusable.empty()) {
    SummarySection unusable = titled("unusable", "Unusable input (not counted above)");
    unusable.items = summary.unusable;
    sections.push_back(unusable);
  }
  return sections;
}

std::string toMarkdown(const SuiteSummary& summary) {
  std::ostringstream out;
  out << "# p2p_eval summary\n\n" << summaryHeadline(summary) << "\n";
  for (const SummarySection& section : summarySections(summary)) {
    out << '\n';
    if (!section.title.empty()) {
      out << std::string(section.level, '#') << ' ' << section.title << "\n\n";
    }
    if (!section.intro.empty()) out << section.intro << "\n\n";
    if (!section.header.empty()) {
      out << '|';
      for (const auto& column : section.header) out << ' ' << column << " |";
      out << "\n|";
      for (std::size_t i = 0; i < section.header.size(); ++i) out << " --- |";
      out << '\n';
      for (std::size_t r = 0; r < section.rows.size(); ++r) {
        const char* bold = section.total_row && r + 1 == section.rows.size() ? "**" : "";
        out << '|';
        for (const auto& cell : section.rows[r]) out << ' ' << bold << cell << bold << " |";
        out << '\n';
      }
    }
    if (section.items.empty() && !section.if_no_items.empty()) {
      out << section.if_no_items << '\n';
    }
    for (const auto& item : section.items) out << "- " << item << '\n';
    if (!section.outro.empty()) out << '\n' << section.outro << '\n';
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
                   {"wrong_way_runs", mode.wrong_way_runs},
                   {"longest_wrong_way_m", mode.longest_wrong_way_m},
                   {"beyond_goal_runs", mode.beyond_goal_runs}};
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
