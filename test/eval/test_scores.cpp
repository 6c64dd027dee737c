#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "prompts_to_pavement/eval/plots.hpp"
#include "prompts_to_pavement/eval/scores.hpp"
#include "prompts_to_pavement/eval/summary.hpp"

namespace p2p::eval {
namespace {

using runner::RunRecord;

RunRecord record(const std::string& scenario, const std::string& family, const std::string& mode,
                 bool pass, double route_completion) {
  RunRecord r;
  r.scenario = scenario;
  r.family = family;
  r.file = scenario + ".yaml";
  r.mode = mode;
  r.pass = pass;
  r.outcome = pass ? "success" : "collision";
  r.expected = "success";
  r.verdict = pass ? "success as expected" : "collision, expected success";
  r.route_completion = route_completion;
  return r;
}

TEST(DrivingScore, IsRouteCompletionTimesOnePenaltyPerCollision) {
  RunRecord r = record("a", "static", "agentic", false, 0.5);
  r.collisions = {{"pedestrian", 1}, {"car", 2}, {"cone", 1}};
  const DrivingScore score = drivingScore(r);
  EXPECT_DOUBLE_EQ(score.route_completion, 0.5);
  EXPECT_NEAR(score.infraction_score, 0.50 * 0.60 * 0.60 * 0.65, 1e-12);
  EXPECT_NEAR(score.driving_score, 0.5 * 0.50 * 0.36 * 0.65, 1e-12);
}

TEST(DrivingScore, CleanCompletedRouteScoresOne) {
  const DrivingScore score = drivingScore(record("a", "static", "agentic", true, 1.0));
  EXPECT_DOUBLE_EQ(score.infraction_score, 1.0);
  EXPECT_DOUBLE_EQ(score.driving_score, 1.0);
}

TEST(DrivingScore, CyclistsAndFireTrucksAreVehiclesAndTheRoadEdgeIsStatic) {
  EXPECT_EQ(collisionCategory("cyclist"), CollisionCategory::vehicle);
  EXPECT_EQ(collisionCategory("fire_truck"), CollisionCategory::vehicle);
  EXPECT_EQ(collisionCategory("road_edge"), CollisionCategory::static_object);
  EXPECT_EQ(collisionCategory("barrier"), CollisionCategory::static_object);
  EXPECT_EQ(collisionCategory("pedestrian"), CollisionCategory::pedestrian);
}

TEST(Stats, InterpolatesPercentilesBetweenClosestRanks) {
  const Stats stats = describe({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(stats.count, 4);
  EXPECT_DOUBLE_EQ(stats.mean, 2.5);
  EXPECT_DOUBLE_EQ(stats.p50, 2.5);
  EXPECT_NEAR(stats.p95, 3.85, 1e-12);
  EXPECT_EQ(describe({}).count, 0);
}

TEST(Summary, CountsPassRatesPerFamilyAndModeAndAveragesScores) {
  std::vector<RunRecord> records = {
      record("a", "static", "baseline", true, 1.0), record("b", "static", "baseline", false, 0.2),
      record("a", "static", "agentic", true, 1.0), record("c", "curve", "agentic", false, 0.4)};
  records[1].collisions = {{"truck", 1}};
  const SuiteSummary summary = summarize(records);
  EXPECT_EQ(summary.runs, 4);
  const ModeSummary& baseline = summary.modes.at("baseline");
  EXPECT_EQ(baseline.overall.passed, 1);
  EXPECT_EQ(baseline.overall.total, 2);
  EXPECT_EQ(baseline.collisions, 1);
  EXPECT_NEAR(baseline.route_completion, 0.6, 1e-12);
  EXPECT_NEAR(baseline.infraction_score, 0.8, 1e-12);
  EXPECT_NEAR(baseline.driving_score, (1.0 + 0.2 * 0.6) / 2.0, 1e-12);
  const ModeSummary& agentic = summary.modes.at("agentic");
  EXPECT_EQ(agentic.families.at("curve").passed, 0);
  EXPECT_EQ(agentic.families.at("static").passed, 1);
  EXPECT_EQ(summary.families(), (std::vector<std::string>{"curve", "static"}));
  ASSERT_EQ(summary.not_passed.size(), 2u);
  EXPECT_EQ(summary.not_passed[0], "b (baseline): collision, expected success");
}

TEST(Summary, CountsTheMonitorsInterventionsPerModeAndListsTheRuns) {
  std::vector<RunRecord> records = {record("a", "static", "baseline", true, 1.0),
                                    record("a", "static", "agentic", true, 1.0),
                                    record("b", "static", "agentic", true, 1.0)};
  records[1].interventions = {{"approach", 2}, {"stop", 1}};
  records[1].intervention_events = {{12.5, "approach", {}, "the commanded path meets the curb"},
                                    {13.0, "stop", {}, "in the stop zone"},
                                    {20.0, "approach", {}, "again"}};
  records[2].interventions = {{"slowdown", 1}};
  records[2].intervention_events = {{3.0, "slowdown", {}, "in the slowdown zone"}};
  const SuiteSummary summary = summarize(records);
  EXPECT_EQ(summary.modes.at("baseline").interventionCount(), 0);
  EXPECT_EQ(summary.modes.at("agentic").interventionCount(), 4);
  EXPECT_EQ(summary.modes.at("agentic").interventions.at("approach"), 2);
  ASSERT_EQ(summary.intervened.size(), 2u);
  EXPECT_EQ(summary.intervened[0],
            "a (agentic): 3 intervention(s), first at t=12.5 s: approach: the commanded path "
            "meets the curb");
  const std::string markdown = toMarkdown(summary);
  EXPECT_NE(markdown.find("| collisions | against traffic (m / longest / beyond / runs) | "
                          "beyond goal | monitor interventions |"),
            std::string::npos);
  EXPECT_NE(markdown.find("| 0 | 0.0 / 0.0 / 0.0 / 0 | 0 | 4, approach 2, slowdown 1, stop 1 |"),
            std::string::npos)
      << markdown;
  EXPECT_EQ(toJson(summary).at("modes").at("agentic").at("interventions").at("stop"), 1);
}

TEST(Summary, ShowsTheLongestStretchAgainstTrafficAndTheRunsBeyondTheirPassOrGoal) {
  std::vector<RunRecord> records = {record("truck", "moving_blocker", "agentic", true, 1.0),
                                    record("stayed", "moving_blocker", "agentic", false, 0.4)};
  records[0].wrong_way_m = 35.2;
  records[0].longest_wrong_way_m = 35.2;
  records[1].wrong_way_m = 330.0;
  records[1].longest_wrong_way_m = 330.0;
  records[1].excess_wrong_way_m = 275.0;
  records[1].beyond_goal_m = 275.0;
  const SuiteSummary summary = summarize(records);
  const ModeSummary& agentic = summary.modes.at("agentic");
  EXPECT_EQ(agentic.longest_wrong_way_m, 330.0);
  EXPECT_EQ(agentic.wrong_way_runs, 1);
  EXPECT_EQ(agentic.beyond_goal_runs, 1);
  ASSERT_EQ(summary.wrong_way.size(), 1u);
  EXPECT_EQ(summary.wrong_way[0],
            "stayed (agentic): 330.0 m against traffic, 330.0 m at once, 275.0 m beyond what its "
            "passes needed, 275.0 m beyond its goal");
  const std::string markdown = toMarkdown(summary);
  EXPECT_NE(markdown.find("| 365.2 / 330.0 / 275.0 / 1 | 1 |"), std::string::npos) << markdown;
  EXPECT_EQ(toJson(summary).at("modes").at("agentic").at("longest_wrong_way_m"), 330.0);
  // One run alone: its stretch is the mode's longest.
  EXPECT_NE(toMarkdown(summarize({records[0]})).find("| 35.2 / 35.2 / 0.0 / 0 | 0 |"),
            std::string::npos);
}

TEST(Summary, TableOneCoversOnlyScenesWhereThePipelineRanAndMarksEstimates) {
  RunRecord ran = record("a", "static", "agentic", true, 1.0);
  ran.pipeline_runs = 1;
  ran.agents["descriptor"] = {1, 2000.0, 800, 200, "usage"};
  ran.agents["planner"] = {1, 1000.0, 700, 100, "usage"};
  ran.agents["generator"] = {3, 3000.0, 1500, 300, "estimated"};
  RunRecord ran_twice = ran;
  ran_twice.scenario = "b";
  ran_twice.agents["generator"].latency_ms = 5000.0;
  ran_twice.agents["generator"].token_source = "usage";
  const RunRecord idle = record("c", "clear", "agentic", true, 1.0);
  const SuiteSummary summary = summarize({ran, ran_twice, idle});
  EXPECT_EQ(summary.pipeline_scenes, 2);
  EXPECT_DOUBLE_EQ(summary.agents.at("descriptor").time_s.mean, 2.0);
  EXPECT_DOUBLE_EQ(summary.agents.at("generator").time_s.mean, 4.0);
  EXPECT_DOUBLE_EQ(summary.agents.at("total").time_s.p50, 7.0);
  EXPECT_DOUBLE_EQ(summary.agents.at("total").tokens.mean, 3600.0);
  EXPECT_EQ(summary.agents.at("descriptor").token_source, "usage");
  EXPECT_EQ(summary.agents.at("generator").token_source, "estimated");
  EXPECT_EQ(summary.agents.at("total").token_source, "estimated");

  const std::string markdown = toMarkdown(summary);
  EXPECT_NE(markdown.find("| total | 7.000 | 7.000 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| estimated | 21.36 | 45111 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| TC (estimated) mean | TC (estimated) p50 | TC (estimated) p95 |"),
            std::string::npos)
      << markdown;
  const auto json = toJson(summary);
  EXPECT_EQ(json.at("table_1").at("pipeline_scenes"), 2);
  EXPECT_DOUBLE_EQ(json.at("table_1").at("paper").at("total_time_s").get<double>(), 21.36);
}

TEST(Summary, UnusableInputIsListedApartAndLeftOutOfRatesAndScores) {
  RunRecord broken = record("typo", "", "baseline", false, 0.0);
  broken.outcome = "error";
  broken.verdict = "unusable input (exit 2): typo.yaml:3: obstacels: unknown key";
  const SuiteSummary summary = summarize({record("a", "static", "baseline", true, 0.5), broken});
  EXPECT_EQ(summary.modes.at("baseline").overall.total, 1);
  EXPECT_DOUBLE_EQ(summary.modes.at("baseline").route_completion, 0.5);
  EXPECT_EQ(summary.modes.at("baseline").families.count("unlabelled"), 0u);
  EXPECT_TRUE(summary.not_passed.empty());
  ASSERT_EQ(summary.unusable.size(), 1u);
  EXPECT_EQ(summary.unusable[0],
            "typo (baseline): unusable input (exit 2): typo.yaml:3: obstacels: unknown key");
  const std::string markdown = toMarkdown(summary);
  EXPECT_NE(markdown.find("1 runs, 1 passed (100 %); 1 more with unusable input"),
            std::string::npos)
      << markdown;
  const std::string xml = toJUnitXml({broken}, "suite");
  EXPECT_NE(xml.find("failures=\"0\" errors=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<error message="), std::string::npos) << xml;
}

/// Runs of pixels of `color` down column x.
int verticalRuns(const cv::Mat& image, int x, const cv::Vec3b& color) {
  int runs = 0;
  bool inside = false;
  for (int y = 0; y < image.rows; ++y) {
    const bool hit = image.at<cv::Vec3b>(y, x) == color;
    runs += hit && !inside ? 1 : 0;
    inside = hit;
  }
  return runs;
}

TEST(Plots, PassRatesGiveEveryFamilyItsOwnBarsRightOfTheLongestName) {
  const std::string long_name = "static_blocker_beside_a_parked_bus_on_a_narrow_two_lane_road";
  std::vector<RunRecord> records;
  for (int f = 0; f < 20; ++f) {
    const std::string family = f == 7 ? long_name : "family_" + std::to_string(f);
    for (const char* mode : {"baseline", "agentic"}) {
      records.push_back(record("s" + std::to_string(f), family, mode, true, 1.0));
    }
  }
  const cv::Mat image = plotPassRates(summarize(records));
  const cv::Vec3b baseline(200, 130, 40);
  const cv::Vec3b agentic(60, 170, 60);
  // The bars start where the "all" row's baseline bar does, at the bottom.
  int bars_left = image.cols;
  for (int y = image.rows - 40; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      if (image.at<cv::Vec3b>(y, x) == baseline) bars_left = std::min(bars_left, x);
    }
  }
  int baseline_of_text = 0;
  const int name_width =
      cv::getTextSize(long_name, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline_of_text).width;
  EXPECT_GT(bars_left, 10 + name_width);
  // Down a column through every bar (clear of the legend's swatches): one bar per family and
  // mode and one for all, none merged with another.
  EXPECT_EQ(verticalRuns(image, bars_left + 100, baseline), 21);
  EXPECT_EQ(verticalRuns(image, bars_left + 100, agentic), 21);
}

TEST(JUnit, EachRunIsATestCaseAndEachMissAFailureWithItsVerdict) {
  const std::string xml = toJUnitXml({record("a", "static", "baseline", true, 1.0),
                                      record("b<&>", "static", "agentic", false, 0.1)},
                                     "suite");
  EXPECT_NE(xml.find("tests=\"2\" failures=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"b&lt;&amp;&gt;\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure message=\"collision, expected success\">"), std::string::npos)
      << xml;
}

}  // namespace
}  // namespace p2p::eval
