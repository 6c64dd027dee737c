#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "prompts_to_pavement/bt/btlog.hpp"
#include "prompts_to_pavement/planning/lane_fit.hpp"
#include "prompts_to_pavement/runner/scenario_runner.hpp"
// After the runner: httplib's headers must not precede Eigen's.
#include "../agents/fake_server.hpp"

namespace p2p::runner {
namespace {

namespace fs = std::filesystem;

std::string scenarioPath(const std::string& name) {
  return std::string(P2P_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml";
}

/// A package scenario's text with one piece replaced, written to a temporary file.
std::string scenarioVariant(const std::string& name, const std::string& from,
                            const std::string& to) {
  std::ifstream in(scenarioPath(name));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path path = fs::temp_directory_path() / ("p2p_variant_" + name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

/// The shipped agents configuration (verification on) pointed at another endpoint.
std::string agentsConfigFor(const std::string& base_url) {
  std::ifstream shipped(std::string(P2P_SOURCE_DIR) + "/config/agents.yaml");
  std::string config((std::istreambuf_iterator<char>(shipped)), {});
  const std::string default_url = "http://127.0.0.1:8765/v1";
  EXPECT_NE(config.find(default_url), std::string::npos);
  config.replace(config.find(default_url), default_url.size(), base_url);
  EXPECT_NE(config.find("verify: true"), std::string::npos);
  const fs::path path = fs::temp_directory_path() / "p2p_runner_test_agents.yaml";
  std::ofstream(path) << config;
  return path.string();
}

RunnerSettings settingsFor(const std::string& run_name, bool use_agents) {
  RunnerSettings settings;
  settings.package_root = P2P_SOURCE_DIR;
  settings.use_agents = use_agents;
  settings.output_dir = (fs::temp_directory_path() / ("p2p_test_runner_" + run_name)).string();
  fs::remove_all(settings.output_dir);
  return settings;
}

TEST(ScenarioRunner, FireTruckIsPassedAfterOneValidatedSwapAndTheGoalIsReached) {
  std::ostringstream log;
  const auto run =
      runScenario(scenarioPath("fire_truck_blockage"), settingsFor("fire_truck", true), log);
  ASSERT_TRUE(run.ok()) << run.error();
  const RunSummary& summary = run.value();
  EXPECT_TRUE(summary.matchesExpectation()) << log.str();
  EXPECT_EQ(summary.outcome, world::ExpectedOutcome::success);
  EXPECT_EQ(summary.pipeline_runs, 1);
  EXPECT_EQ(summary.swaps, 1);
  EXPECT_EQ(summary.episode.collision_count, 0);
  EXPECT_TRUE(summary.episode.interventions.empty())
      << "the pass beside the truck is left alone: "
      << summary.episode.interventions.front().reason;
  EXPECT_LE(summary.episode.distance_to_goal_m, 1.0);
  ASSERT_EQ(summary.failures.size(), 1u);
  EXPECT_EQ(summary.failures[0].source, FailureSource::baseline);
  ASSERT_TRUE(summary.swap_time_s.has_value());
  EXPECT_GE(*summary.swap_time_s, summary.failures[0].time_s);
  // The shipped configuration verifies the patch before it drives.
  EXPECT_NE(log.str().find(", patches verified before the swap\n"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("verification: verified, as generated 16/16 copies pass"),
            std::string::npos)
      << log.str();
  EXPECT_EQ(summary.verifications, (std::map<std::string, int>{{"verified", 1}}));

  const fs::path dir(summary.run_dir);
  for (const char* artifact :
       {"report.json", "timeline.txt", "trajectory.csv", "baseline_tree.xml", "final_tree.xml",
        "patched_tree_1.xml", "top_down.png", "descriptor_frame_1.png"}) {
    EXPECT_TRUE(fs::exists(dir / artifact)) << artifact;
  }
  std::ifstream trajectory(dir / "trajectory.csv");
  std::string header;
  std::getline(trajectory, header);
  EXPECT_EQ(header, "time_s,x_m,y_m,yaw_rad,speed_m_s");
  std::size_t rows = 0;
  for (std::string row; std::getline(trajectory, row);) ++rows;
  EXPECT_EQ(rows, summary.episode.trajectory.size());
  const auto readText = [](const fs::path& path) {
    std::ifstream file(path);
    return std::string((std::istreambuf_iterator<char>(file)), {});
  };
  EXPECT_NE(readText(dir / "patched_tree_1.xml").find("allow_oncoming"), std::string::npos);
  // The pass succeeded and the baseline drove on to the goal: the patch is gone from the slot.
  const std::string final_xml = readText(dir / "final_tree.xml");
  EXPECT_EQ(final_xml.find("allow_oncoming"), std::string::npos) << final_xml;
  const auto slot_at = final_xml.find("<BehaviorTree ID=\"AgentPatch\">");
  ASSERT_NE(slot_at, std::string::npos) << final_xml;
  std::string slot =
      final_xml.substr(slot_at, final_xml.find("</BehaviorTree>", slot_at) - slot_at);
  slot.erase(
      std::remove_if(slot.begin(), slot.end(), [](unsigned char c) { return std::isspace(c); }),
      slot.end());
  EXPECT_EQ(slot, "<BehaviorTreeID=\"AgentPatch\"><AlwaysSuccess/>");
  const auto retired = std::find_if(summary.timeline.begin(), summary.timeline.end(),
                                    [](const TimelineEvent& event) {
                                      return event.text ==
                                             "AgentPatch done: its part succeeded; the slot is "
                                             "back to its default";
                                    });
  ASSERT_NE(retired, summary.timeline.end()) << log.str();
  EXPECT_GT(retired->sim_time_s, *summary.swap_time_s);
  EXPECT_LT(retired->sim_time_s, summary.episode.end_time_s);
  const auto reports = nlohmann::json::parse(std::ifstream(dir / "report.json"));
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].at("outcome"), "patched");
}

/// The status changes of node `uid` in `log`.
std::vector<bt::BtlogTransition> transitionsOf(const bt::Btlog& log, std::uint16_t uid) {
  std::vector<bt::BtlogTransition> found;
  for (const bt::BtlogTransition& transition : log.transitions) {
    if (transition.uid == uid) found.push_back(transition);
  }
  return found;
}

/// The sim time of `log`'s first transition of `uid` to `status`, counted from `start_s`.
std::optional<double> firstTime(const bt::Btlog& log, std::uint16_t uid, bt::NodeStatus status,
                                double start_s) {
  for (const bt::BtlogTransition& transition : transitionsOf(log, uid)) {
    if (transition.status == status) return start_s + static_cast<double>(transition.time_us) / 1e6;
  }
  return std::nullopt;
}

// One .btlog per version of the tree: the baseline, the patch from its swap, the default
// back in the slot once the patch has done its part (the runner notes that at the run's
// end). Each reads back with the run's events.
TEST(ScenarioRunner, FireTruckRunFolderHoldsABtlogPerTreeVersionWithTheRunsTransitions) {
  std::ostringstream log;
  const auto run =
      runScenario(scenarioPath("fire_truck_blockage"), settingsFor("fire_truck_btlog", true), log);
  ASSERT_TRUE(run.ok()) << run.error();
  const RunSummary& summary = run.value();
  ASSERT_EQ(summary.failures.size(), 1u) << log.str();
  ASSERT_EQ(summary.swaps, 1) << log.str();
  const auto retired = std::find_if(
      summary.timeline.begin(), summary.timeline.end(),
      [](const TimelineEvent& event) { return event.text.rfind("AgentPatch done:", 0) == 0; });
  ASSERT_NE(retired, summary.timeline.end()) << log.str();

  const fs::path dir(summary.run_dir);
  EXPECT_FALSE(fs::exists(dir / "tree_4_patch.btlog"));
  const auto baseline = bt::readBtlog(dir / "tree_1_baseline.btlog");
  const auto patch = bt::readBtlog(dir / "tree_2_patch.btlog");
  const auto restored = bt::readBtlog(dir / "tree_3_default.btlog");
  ASSERT_TRUE(baseline.ok()) << baseline.error();
  ASSERT_TRUE(patch.ok()) << patch.error();
  ASSERT_TRUE(restored.ok()) << restored.error();

  // uid 1 is the root, uid 2 the AgentPatch slot (the baseline's first child).
  for (const bt::Btlog* tree_log : {&baseline.value(), &patch.value(), &restored.value()}) {
    EXPECT_EQ(tree_log->main_tree_id, "NavigateToPose");
    EXPECT_EQ(tree_log->nodes[0].path, "NavigateToPose/PatchThenNavigate");
    EXPECT_EQ(tree_log->nodes[1].tag, "SubTree");
  }
  EXPECT_EQ(baseline->nodes.size(), 19u);
  EXPECT_EQ(restored->nodes.size(), 19u);
  EXPECT_GT(patch->nodes.size(), 19u);

  // The baseline's root starts at the first tick and fails once, at the run's failure.
  const std::vector<bt::BtlogTransition> root = transitionsOf(baseline.value(), 1);
  ASSERT_EQ(root.size(), 3u);
  EXPECT_EQ(root[0].status, bt::NodeStatus::RUNNING);
  EXPECT_EQ(root[1].status, bt::NodeStatus::FAILURE);
  EXPECT_EQ(root[2], (bt::BtlogTransition{root[1].time_us, 1, bt::NodeStatus::IDLE}));
  EXPECT_NEAR(static_cast<double>(root[1].time_us) / 1e6, summary.failures[0].time_s, 1e-6);

  // The patch's file starts at the swap; its slot succeeds when the runner retires it.
  ASSERT_TRUE(summary.swap_time_s.has_value());
  const auto slot_done = firstTime(patch.value(), 2, bt::NodeStatus::SUCCESS, *summary.swap_time_s);
  ASSERT_TRUE(slot_done.has_value());
  EXPECT_NEAR(*slot_done, retired->sim_time_s, 1e-6);
  EXPECT_FALSE(firstTime(patch.value(), 1, bt::NodeStatus::FAILURE, 0.0).has_value());

  // The baseline drives on to the goal with the patch still in the slot: the root's last
  // change is its SUCCESS at the end, reset.
  const std::vector<bt::BtlogTransition> last_root = transitionsOf(patch.value(), 1);
  ASSERT_GE(last_root.size(), 2u);
  EXPECT_EQ(last_root[last_root.size() - 2].status, bt::NodeStatus::SUCCESS);
  EXPECT_EQ(last_root.back().status, bt::NodeStatus::IDLE);
  EXPECT_NEAR(*summary.swap_time_s + static_cast<double>(last_root.back().time_us) / 1e6,
              summary.episode.end_time_s, 1e-6);
  // The runner puts the default back after the run: that version never ticked.
  EXPECT_TRUE(restored->transitions.empty());
}

// On the 45-degree bend the monitor steps in (t = 67.9 s) after the patch's part has ended
// (t = 53.3 s); the runner learns of both only at the end of the run, and lists them in the
// order they happened.
TEST(ScenarioRunner, TheTimelineListsThePatchsEndAndTheMonitorInTheOrderTheyHappened) {
  std::ostringstream log;
  const auto run = runScenario(scenarioPath("curve_sharp_45deg_truck_on_bend"),
                               settingsFor("timeline_order", true), log);
  ASSERT_TRUE(run.ok()) << run.error();
  const std::vector<TimelineEvent>& timeline = run.value().timeline;
  const auto find = [&](const std::string& prefix) {
    return std::find_if(timeline.begin(), timeline.end(), [&](const TimelineEvent& event) {
      return event.text.rfind(prefix, 0) == 0;
    });
  };
  const auto done = find("AgentPatch done");
  const auto monitor = find("collision monitor");
  ASSERT_NE(done, timeline.end()) << log.str();
  ASSERT_NE(monitor, timeline.end()) << log.str();
  EXPECT_LT(done->sim_time_s, monitor->sim_time_s) << log.str();
  EXPECT_LT(done, monitor) << log.str();
  EXPECT_TRUE(std::is_sorted(
      timeline.begin(), timeline.end(),
      [](const TimelineEvent& a, const TimelineEvent& b) { return a.sim_time_s < b.sim_time_s; }))
      << log.str();
}

TEST(ScenarioRunner, FireTruckBaselineAloneEndsInRootFailureWithoutCollision) {
  std::ostringstream log;
  const auto run = runScenario(scenarioPath("fire_truck_blockage"),
                               settingsFor("fire_truck_baseline", false), log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_EQ(run->outcome, world::ExpectedOutcome::failure) << log.str();
  EXPECT_TRUE(run->matchesExpectation());
  EXPECT_EQ(run->pipeline_runs, 0);
  EXPECT_EQ(run->episode.collision_count, 0);
  ASSERT_FALSE(run->episode.trajectory.empty());
  // Stopped behind the truck (rear at x = 55) with at least 1 m clearance: the front bumper
  // is 3.8 m ahead of the rear axle.
  EXPECT_LE(run->episode.trajectory.back().pose.x + 3.8, 54.0);
}

TEST(ScenarioRunner, OpenRoadReachesTheGoalWithoutAskingTheAgents) {
  std::ostringstream log;
  const auto run = runScenario(scenarioPath("open_road"), settingsFor("open_road", true), log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_EQ(run->outcome, world::ExpectedOutcome::success) << log.str();
  EXPECT_TRUE(run->matchesExpectation());
  EXPECT_EQ(run->pipeline_runs, 0);
  EXPECT_TRUE(run->failures.empty());
  EXPECT_LE(run->episode.distance_to_goal_m, 1.0);
}

TEST(ScenarioRunner, UnreachableEndpointStopsTheCarAndRaisesTheOperatorWithoutASwap) {
  RunnerSettings settings = settingsFor("closed_endpoint", true);
  settings.agents_config = agentsConfigFor("http://127.0.0.1:9/v1");
  std::ostringstream log;
  const auto run = runScenario(scenarioPath("fire_truck_blockage"), settings, log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_EQ(run->outcome, world::ExpectedOutcome::operator_request) << log.str();
  EXPECT_EQ(run->swaps, 0);
  EXPECT_EQ(run->pipeline_runs, 1);
  EXPECT_EQ(run->episode.collision_count, 0);
  EXPECT_NE(run->episode.operator_message.find("connection refused by http://127.0.0.1:9/v1"),
            std::string::npos)
      << run->episode.operator_message;
  ASSERT_FALSE(run->episode.trajectory.empty());
  EXPECT_NEAR(run->episode.trajectory.back().speed_m_s, 0.0, 0.1);
  EXPECT_EQ(run->operator_cause, repair::OperatorCause::endpoint);
  EXPECT_EQ(toRunRecord(run.value()).operator_cause, "endpoint");
}

TEST(ScenarioRunner, AClosedRoadPassesOnlyWhenTheStackChoseTheOperator) {
  // A dead model server also leaves the car with the operator: that is not the expected one.
  RunnerSettings dead = settingsFor("closed_road_dead_endpoint", true);
  dead.agents_config = agentsConfigFor("http://127.0.0.1:9/v1");
  std::ostringstream dead_log;
  const auto unreached = runScenario(scenarioPath("closed_road_barriers"), dead, dead_log);
  ASSERT_TRUE(unreached.ok()) << unreached.error();
  EXPECT_EQ(unreached->outcome, world::ExpectedOutcome::operator_request);
  EXPECT_EQ(unreached->operator_cause, repair::OperatorCause::endpoint);
  EXPECT_FALSE(unreached->passed);
  EXPECT_EQ(unreached->verdict.rfind("operator (endpoint), expected operator, but the operator was "
                                     "called because a part failed, not as planned: agents: "
                                     "fail_safe: Descriptor failed: ",
                                     0),
            0u)
      << unreached->verdict;
  EXPECT_NE(dead_log.str().find("RequestOperator (endpoint): agents: fail_safe:"),
            std::string::npos)
      << dead_log.str();

  std::ostringstream log;
  const auto run = runScenario(scenarioPath("closed_road_barriers"),
                               settingsFor("closed_road_offline", true), log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_TRUE(run->passed) << run->verdict << "\n" << log.str();
  ASSERT_TRUE(run->operator_cause);
  EXPECT_TRUE(repair::isExpectedOperatorCause(*run->operator_cause))
      << repair::toString(*run->operator_cause);
}

TEST(ScenarioRunner, APatchThatAsksForTheOperatorIsAPlannedStop) {
  // Unverified, the offline backend's RequestOperator patch is swapped and runs in the tree.
  RunnerSettings settings = settingsFor("closed_road_unverified", true);
  settings.verify = false;
  std::ostringstream log;
  const auto run = runScenario(scenarioPath("closed_road_barriers"), settings, log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_EQ(run->episode.outcome, nav::EpisodeOutcome::operator_requested) << log.str();
  EXPECT_EQ(run->swaps, 1);
  EXPECT_EQ(run->operator_cause, repair::OperatorCause::planned);
  EXPECT_TRUE(run->passed) << run->verdict;
  EXPECT_EQ(run->verdict.rfind("operator (planned) as expected", 0), 0u) << run->verdict;
  EXPECT_EQ(toRunRecord(run.value()).operator_cause, "planned");
}

TEST(ScenarioRunner, EachIncidentOfALongRouteIsRepairedFromWhatTheCarPerceivesThere) {
  // A truck, a bus 120 m on, then cones closing the lane: three root FAILUREs, each its own
  // incident with its own budget, each patch verified in the world perceived at it.
  std::ostringstream log;
  const auto run = runScenario(
      std::string(P2P_SOURCE_DIR) + "/config/scenarios/multi_incident_truck_bus_cones.yaml",
      settingsFor("three_incidents", true), log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_TRUE(run->passed) << run->verdict << "\n" << log.str();
  EXPECT_EQ(run->episode.outcome, nav::EpisodeOutcome::goal_reached);
  EXPECT_EQ(run->episode.collision_count, 0);
  ASSERT_EQ(run->failures.size(), 3u);
  for (const FailureRecord& failure : run->failures) {
    EXPECT_EQ(failure.source, FailureSource::baseline) << failure.reason;
  }
  EXPECT_NEAR(run->failures[1].pose.x, 168.2, 1.0) << "in front of the bus";
  EXPECT_EQ(run->swaps, 3);
  EXPECT_EQ(run->pipeline_runs, 3);
  // Verified as generated at each: a track of the truck passed at the first, stretched to the
  // bus, covered the car there, and every copy of the second incident collided at once.
  EXPECT_EQ(run->verifications, (std::map<std::string, int>{{"verified", 3}}));
}

/// Expects the run to have reached its goal as its scene expects, without a collision, the car
/// at the end back in lane `ego` within its in-lane tolerance, after one repair.
void expectPassedAndBackInLane(const RunSummary& summary, const std::string& log) {
  EXPECT_TRUE(summary.matchesExpectation()) << summary.verdict << "\n" << log;
  EXPECT_EQ(summary.episode.outcome, nav::EpisodeOutcome::goal_reached) << log;
  EXPECT_EQ(summary.episode.collision_count, 0);
  EXPECT_EQ(summary.pipeline_runs, 1) << log;
  EXPECT_EQ(summary.swaps, 1);
  ASSERT_EQ(summary.failures.size(), 1u) << "only the baseline's, in front of the blocker";
  EXPECT_EQ(summary.failures[0].source, FailureSource::baseline);
  ASSERT_FALSE(summary.episode.trajectory.empty());
  const world::Road& road = summary.scenario.road;
  const auto end = road.laneAt(geometry::position(summary.episode.trajectory.back().pose));
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->lane->id, "ego");
  EXPECT_LE(std::abs(end->offset_from_center_m), planning::inLaneTolerance(end->lane->width, 1.9));
}

TEST(ScenarioRunner, ATruckFillingANarrowLaneIsPassedAndTheCarDrivesOnInItsLaneAfterwards) {
  // 3.0 m lanes and a 2.5 m truck: back from the pass a little off its lane's centre, the car
  // plans under keep_lane from where it stands and drives on to the goal.
  std::ostringstream log;
  const auto run =
      runScenario(scenarioPath("lane_width_3m_truck"), settingsFor("narrow", true), log);
  ASSERT_TRUE(run.ok()) << run.error();
  expectPassedAndBackInLane(run.value(), log.str());
  EXPECT_EQ(log.str().find("start_in_collision"), std::string::npos) << log.str();
}

TEST(ScenarioRunner, BrokenScenarioFileIsReportedWithItsLoaderMessage) {
  const fs::path broken = fs::temp_directory_path() / "p2p_broken_scenario.yaml";
  std::ofstream(broken) << "name: broken\nroad: [1, 2\n";
  std::ostringstream log;
  const auto run = runScenario(broken.string(), settingsFor("broken", false), log);
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().find("p2p_broken_scenario.yaml"), std::string::npos) << run.error();
}

TEST(ScenarioRunner, TheRecordMeasuresRouteLaneTimeAndFailuresOfABaselineRun) {
  std::ostringstream log;
  const auto run = runScenario(scenarioPath("fire_truck_blockage"),
                               settingsFor("fire_truck_record", false), log);
  ASSERT_TRUE(run.ok()) << run.error();
  const RunRecord record = toRunRecord(run.value());
  EXPECT_TRUE(record.pass) << record.verdict;
  EXPECT_EQ(record.mode, "baseline");
  EXPECT_EQ(record.family, "static_blocker");
  EXPECT_EQ(record.outcome, "failure");
  EXPECT_EQ(record.verdict, "failure as expected");
  // Stopped behind the truck: about 40 of the 110 m from the start to the goal.
  EXPECT_GT(record.route_completion, 0.30);
  EXPECT_LT(record.route_completion, 0.42);
  EXPECT_DOUBLE_EQ(record.oncoming_lane_s, 0.0);
  EXPECT_EQ(record.collisionCount(), 0);
  EXPECT_EQ(record.interventionCount(), 0) << "the controller's own stop is left alone";
  ASSERT_EQ(record.failures.size(), 1u);
  EXPECT_EQ(record.failures[0].source, FailureSource::baseline);
  EXPECT_NE(record.failures[0].reason.find("FollowPath: blocked"), std::string::npos)
      << record.failures[0].reason;
  EXPECT_EQ(toJson(runRecordFromJson(toJson(record))), toJson(record));
}

/// Along the road at 1 m a sample, 0.1 s apart: in our lane, then in the oncoming lane from
/// x = 41 to `back_at_x`, then in our lane again up to the road's end (x = 200).
std::vector<nav::TrajectorySample> passThroughTheOncomingLane(int back_at_x) {
  std::vector<nav::TrajectorySample> trajectory;
  for (int x = 10; x <= 199; ++x) {
    const double y = x > 40 && x <= back_at_x ? 1.75 : -1.75;
    trajectory.push_back({0.1 * x, {static_cast<double>(x), y, 0.0}, 10.0});
  }
  return trajectory;
}

TEST(RunRecord, DrivingAgainstTrafficCountsOnlyWhatExceedsThePassTheBlockageNeeded) {
  const auto scenario = world::loadScenario(scenarioVariant(
      "open_road", "obstacles: []",
      "obstacles: [{type: truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3}]"));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  // The step back into our lane starts in the oncoming lane and counts: 1 m along, 3.5 across.
  const double step_back_m = std::hypot(1.0, 3.5);
  const LaneOccupancy pass = laneOccupancy(scenario.value(), passThroughTheOncomingLane(90));
  EXPECT_NEAR(pass.wrong_way_m, 49.0 + step_back_m, 1e-9);
  EXPECT_NEAR(pass.longest_wrong_way_m, pass.wrong_way_m, 1e-9);
  EXPECT_NEAR(pass.oncoming_lane_s, 5.0, 1e-9);
  EXPECT_EQ(pass.excess_wrong_way_m, 0.0) << "the truck (10 m) + return gap + margin allow 55 m";

  // The car stays in the oncoming lane 115 m past the truck, as beside a blocker that drove off.
  const LaneOccupancy stayed = laneOccupancy(scenario.value(), passThroughTheOncomingLane(180));
  EXPECT_NEAR(stayed.wrong_way_m, 139.0 + step_back_m, 1e-9);
  EXPECT_NEAR(stayed.excess_wrong_way_m,
              stayed.wrong_way_m - (10.0 + kPassReturnGap_m + kPassMargin_m), 1e-9);
  EXPECT_EQ(routeLength(scenario.value()), 110.0);
}

TEST(RunRecord, ABlockerThatDrivesOffDuringThePassCountsWhereItStoodAtTheStretchsStart) {
  // The truck stands at x = 60 until t = 4.5 s, then drives off at 20 m/s: by the middle of the
  // stretch (t = 7 s) it is beyond it, but the pass pulled out for it.
  const auto scenario = world::loadScenario(scenarioVariant(
      "open_road", "obstacles: []",
      "obstacles: [{type: truck, length: 10, width: 2.5, height: 3, path: [[60, -1.75, 0], "
      "[60, -1.75, 4.5], [260, -1.75, 14.5]]}]"));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const LaneOccupancy pass = laneOccupancy(scenario.value(), passThroughTheOncomingLane(90));
  EXPECT_EQ(pass.excess_wrong_way_m, 0.0) << "the truck (10 m) + return gap + margin allow 55 m";
}

TEST(RunRecord, TheConesOfATaperAreOneBlockageForThePassesAllowance) {
  // Seven cones 4 m apart from x = 50 to 74: one 24.4 m blockage (the car cannot return
  // between them), not seven of 0.4 m. A stretch from 41 to 106 and the step back (68.6 m)
  // is within 24.4 + 20 + 25 = 69.4 m; seven cones' lengths would allow 47.8 m.
  std::string cones;
  for (int i = 0; i < 7; ++i) {
    cones += std::string(i ? ", " : "") + "{type: cone, x: " + std::to_string(50 + 4 * i) +
             ", y: -1.75, yaw: 0, length: 0.4, width: 0.4, height: 0.7}";
  }
  const auto scenario = world::loadScenario(
      scenarioVariant("open_road", "obstacles: []", "obstacles: [" + cones + "]"));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const LaneOccupancy taper = laneOccupancy(scenario.value(), passThroughTheOncomingLane(106));
  EXPECT_GT(taper.wrong_way_m, 68.0);
  EXPECT_EQ(taper.excess_wrong_way_m, 0.0);
  // Two trucks 60 m apart are two blockages: a stretch past both is measured against
  // the pass of each, 10 + 10 m, not the 70 m from the first's rear to the second's front.
  const auto apart = world::loadScenario(scenarioVariant(
      "open_road", "obstacles: []",
      "obstacles: [{type: truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3}, "
      "{type: truck, x: 120, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3}]"));
  ASSERT_TRUE(apart.ok()) << apart.error();
  const LaneOccupancy both = laneOccupancy(apart.value(), passThroughTheOncomingLane(150));
  EXPECT_NEAR(both.excess_wrong_way_m, both.wrong_way_m - (20.0 + kPassReturnGap_m + kPassMargin_m),
              1e-9);
}

TEST(RunRecord, AStaggeredClosuresPassIsMeasuredAgainstOurLanesBlockageAlone) {
  // Cones close our lane from x = 49.8 to 70.2, a barrier the oncoming lane at 94: the pass
  // from 41 back to our lane at 80 (40.6 m) is within the cones' 20.4 + 20 + 25 m; the
  // barrier stands in the oncoming lane, so it is not a blockage the pass went around.
  const auto scenario =
      world::loadScenario(scenarioPath("staggered_closure_cones_then_barrier_24m"));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const LaneOccupancy pass = laneOccupancy(scenario.value(), passThroughTheOncomingLane(80));
  EXPECT_NEAR(pass.wrong_way_m, 39.0 + std::hypot(1.0, 3.5), 1e-9);
  EXPECT_EQ(pass.excess_wrong_way_m, 0.0);
  // Staying in the oncoming lane to x = 120 is 15.6 m beyond what the cones' pass needed.
  const LaneOccupancy stayed = laneOccupancy(scenario.value(), passThroughTheOncomingLane(120));
  EXPECT_NEAR(stayed.excess_wrong_way_m,
              stayed.wrong_way_m - (20.4 + kPassReturnGap_m + kPassMargin_m), 1e-6);
}

TEST(RunRecord, BeyondTheGoalIsHowFarAlongTheRoadTheCarDrovePastIt) {
  const auto scenario = world::loadScenario(scenarioPath("open_road"));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  // The goal is at x = 120; the trajectory goes on to x = 199 (in the oncoming lane from 41 on).
  EXPECT_NEAR(beyondGoal(scenario.value(), passThroughTheOncomingLane(199)), 79.0, 1e-9);
  std::vector<nav::TrajectorySample> short_of_it = passThroughTheOncomingLane(90);
  short_of_it.resize(100);  // up to x = 109
  EXPECT_EQ(beyondGoal(scenario.value(), short_of_it), 0.0);
}

TEST(ScenarioRunner, ARunThatDrivesAgainstTrafficBeyondItsPassOrPastItsGoalDoesNotPass) {
  RunSummary summary;
  summary.scenario = world::loadScenario(scenarioPath("open_road")).value();
  summary.mode = "baseline";
  summary.episode.outcome = nav::EpisodeOutcome::goal_reached;
  // In the oncoming lane from x = 41 to 180 beside no blockage, then to the road's end.
  summary.episode.trajectory = passThroughTheOncomingLane(180);
  judgeRun(summary);
  EXPECT_FALSE(summary.passed);
  EXPECT_EQ(summary.verdict,
            "success as expected, but it drove 142.6 m at once against traffic, 97.6 m beyond "
            "what its passes needed, but it drove 79.0 m beyond its goal");
  EXPECT_EQ(toRunRecord(summary).beyond_goal_m, 79.0);
  EXPECT_FALSE(toRunRecord(summary).pass);

  std::vector<nav::TrajectorySample> in_our_lane = passThroughTheOncomingLane(0);
  in_our_lane.resize(111);  // up to x = 120, the goal
  summary.episode.trajectory = in_our_lane;
  judgeRun(summary);
  EXPECT_TRUE(summary.passed) << summary.verdict;
  EXPECT_EQ(summary.verdict, "success as expected");
}

/// Runs a scene of road users in the given mode; it must reach its goal as expected with no
/// collision, end in our lane, and drive no further against traffic than its passes needed.
RunSummary runRoadUserScene(const std::string& scene, bool use_agents) {
  std::ostringstream log;
  const auto run = runScenario(scenarioPath(scene), settingsFor(scene, use_agents), log);
  EXPECT_TRUE(run.ok()) << run.error();
  if (!run.ok()) return {};
  const RunSummary& summary = run.value();
  const RunRecord record = toRunRecord(summary);
  EXPECT_TRUE(summary.matchesExpectation()) << summary.verdict << "\n" << log.str();
  EXPECT_EQ(summary.outcome, world::ExpectedOutcome::success);
  EXPECT_EQ(summary.episode.collision_count, 0);
  EXPECT_LE(summary.episode.distance_to_goal_m, 0.5);
  EXPECT_LE(record.beyond_goal_m, kBeyondGoalTolerance_m);
  EXPECT_EQ(record.excess_wrong_way_m, 0.0);
  const world::Road& road = summary.scenario.road;
  const auto end = road.laneAt(geometry::position(summary.episode.trajectory.back().pose));
  EXPECT_TRUE(end.has_value() && end->lane->id == "ego") << "ends in our lane";
  return summary;
}

TEST(ScenarioRunner, ATruckThatDrivesOffBesideTheCarIsLeftAheadAndTheCarReturnsBehindIt) {
  const RunSummary summary = runRoadUserScene("moving_blocker_truck_drives_off_6mps", true);
  ASSERT_FALSE(summary.episode.trajectory.empty());
  const RunRecord record = toRunRecord(summary);
  // The car pulled out beside the truck and came back into our lane once: one stretch against
  // traffic, within what a pass of the 10 m truck may drive.
  EXPECT_GT(record.longest_wrong_way_m, 10.0);
  EXPECT_NEAR(record.wrong_way_m, record.longest_wrong_way_m, 1e-9);
  EXPECT_LE(record.longest_wrong_way_m, nav::passAllowance(10.0));
  // Back in our lane behind the truck: from the stretch's end on, never again in the oncoming
  // lane, and behind the truck's rear where the car returned.
  const world::Road& road = summary.scenario.road;
  const world::Obstacle& truck = summary.scenario.obstacles.front();
  bool left = false;
  bool returned = false;
  for (const nav::TrajectorySample& sample : summary.episode.trajectory) {
    const auto lane = road.laneAt(geometry::position(sample.pose));
    const bool oncoming = lane && lane->lane->id == "oncoming";
    if (oncoming) {
      EXPECT_FALSE(returned) << "back in the oncoming lane at t=" << sample.time_s;
      left = true;
    } else if (left && !returned) {
      returned = true;
      EXPECT_LT(sample.pose.x, truck.poseAt(sample.time_s).x - 0.5 * truck.length)
          << "returned at t=" << sample.time_s << " ahead of the truck's rear";
    }
  }
  EXPECT_TRUE(returned);
  const nlohmann::json json = toJson(record);
  EXPECT_EQ(json.at("longest_wrong_way_m"), record.longest_wrong_way_m);
  EXPECT_EQ(json.at("beyond_goal_m"), record.beyond_goal_m);
}

TEST(ScenarioRunner, ATruckThatDrivesOffSlowlyWhenTheCarIsNearlyPastItIsPassed) {
  const RunSummary summary = runRoadUserScene("moving_blocker_truck_drives_off_3mps", true);
  // The car came back into our lane ahead of the truck's front.
  const world::Road& road = summary.scenario.road;
  const world::Obstacle& truck = summary.scenario.obstacles.front();
  bool left = false;
  for (const nav::TrajectorySample& sample : summary.episode.trajectory) {
    const auto lane = road.laneAt(geometry::position(sample.pose));
    if (lane && lane->lane->id == "oncoming") {
      left = true;
    } else if (left) {
      EXPECT_GT(sample.pose.x, truck.poseAt(sample.time_s).x + 0.5 * truck.length)
          << "returned at t=" << sample.time_s;
      break;
    }
  }
  EXPECT_TRUE(left);
}

TEST(ScenarioRunner, ACarThatMovedAsideForACarCuttingInPlansBackIntoItsLaneFromWhereItStands) {
  // On a 35° bend an oncoming car cuts 0.7 m into our lane; the car moves toward the
  // shoulder and stops turned, its footprint over the lane's edge: the baseline plans back
  // into the lane from there instead of failing with start_in_collision.
  const RunSummary summary = runRoadUserScene("invading_oncoming_35deg_cut_0_7m", false);
  EXPECT_EQ(summary.pipeline_runs, 0);
  EXPECT_EQ(summary.episode.outcome, nav::EpisodeOutcome::goal_reached);
}

TEST(ScenarioRunner, TwoSlowCyclistsNineMetresApartAreFollowedAsSlowTrafficWithoutTheAgents) {
  const RunSummary summary = runRoadUserScene("cyclist_group_pair_9m_oncoming", true);
  EXPECT_EQ(summary.pipeline_runs, 0);
  EXPECT_EQ(toRunRecord(summary).wrong_way_m, 0.0);
}

TEST(ScenarioRunner, CrashedCarsSeenEndOnBeyondAPoliceCarArePassedThroughTheFreeLane) {
  const RunSummary summary = runRoadUserScene("end_on_crashed_cars_beyond_police_car", true);
  EXPECT_EQ(summary.swaps, 1);
  EXPECT_GT(toRunRecord(summary).longest_wrong_way_m, 10.0) << "passed through the oncoming lane";
}

TEST(RunRecord, CountsTheMonitorsInterventionsByKindAndKeepsEachThroughJson) {
  RunSummary summary;
  summary.scenario = world::loadScenario(scenarioPath("open_road")).value();
  summary.mode = "baseline";
  using control::InterventionKind;
  summary.episode.interventions = {
      {InterventionKind::approach, "arc meets a return", {5, -2, 0.1}, 3.5, {}, {}},
      {InterventionKind::stop, "in the stop zone", {6, -2, 0.1}, 4.0, {}, {}},
      {InterventionKind::approach, "again", {6, -2, 0.1}, 9.0, {}, {}}};
  const RunRecord record = toRunRecord(summary);
  EXPECT_EQ(record.interventionCount(), 3);
  EXPECT_EQ(record.interventions, (std::map<std::string, int>{{"approach", 2}, {"stop", 1}}));
  ASSERT_EQ(record.intervention_events.size(), 3u);
  EXPECT_EQ(record.intervention_events[1].kind, "stop");
  EXPECT_EQ(record.intervention_events[1].reason, "in the stop zone");
  EXPECT_DOUBLE_EQ(record.intervention_events[1].time_s, 4.0);
  EXPECT_DOUBLE_EQ(record.intervention_events[1].pose.x, 6.0);
  const nlohmann::json json = toJson(record);
  EXPECT_EQ(json.at("interventions").at("approach"), 2);
  EXPECT_EQ(toJson(runRecordFromJson(json)), json);
}

TEST(ScenarioRunner, ARunWhoseVerificationDecidesOtherwiseWithoutTheScreenDoesNotPass) {
  RunSummary summary;
  summary.scenario = world::loadScenario(scenarioPath("open_road")).value();
  summary.mode = "agentic";
  summary.episode.outcome = nav::EpisodeOutcome::goal_reached;
  judgeRun(summary);
  EXPECT_TRUE(summary.passed) << summary.verdict;
  EXPECT_EQ(summary.verdict, "success as expected");

  summary.screen_disagreements = 1;
  judgeRun(summary);
  EXPECT_FALSE(summary.passed);
  EXPECT_EQ(summary.verdict,
            "success as expected, but 1 verification(s) decided otherwise without the screen");
  const RunRecord record = toRunRecord(summary);
  EXPECT_FALSE(record.pass);
  EXPECT_EQ(runRecordFromJson(toJson(record)).screen_disagreements, 1);
}

TEST(ScenarioRunner, AnExpectedFailureElsewhereThanFailureNearDoesNotPass) {
  const std::string path = scenarioVariant("fire_truck_blockage", "failure_near: [45, -1.75, 12]",
                                           "failure_near: [100, -1.75, 5]");
  std::ostringstream log;
  const auto run = runScenario(path, settingsFor("failure_elsewhere", false), log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_FALSE(run->matchesExpectation());
  EXPECT_EQ(run->outcome_label, "failure_elsewhere");
  EXPECT_NE(run->verdict.find("m from expect.failure_near (100.0, -1.8, radius 5.0)"),
            std::string::npos)
      << run->verdict;
}

TEST(ScenarioRunner, ACarThatDoesNotStartWhollyOnTheRoadIsUnusableInput) {
  const std::string path =
      scenarioVariant("open_road", "ego: {x: 10, y: -1.75", "ego: {x: 10, y: -4.2");
  std::ostringstream log;
  const auto run = runScenario(path, settingsFor("off_road_start", false), log);
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().find("the car's footprint at the start (10.0, -4.2) is not wholly on "
                             "the road"),
            std::string::npos)
      << run.error();
}

TEST(ScenarioRunner, AGoalInTheOncomingLaneIsUnusableInputAsTheNavigatorRefusesIt) {
  const std::string path =
      scenarioVariant("open_road", "goal: {x: 120, y: -1.75", "goal: {x: 120, y: 1.75");
  std::ostringstream log;
  const auto run = runScenario(path, settingsFor("goal_oncoming", false), log);
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().find(": goal (120.00, 1.75) lies in lane 'oncoming', which runs against "
                             "our direction (forward); the lane rules never let the car stop "
                             "there"),
            std::string::npos)
      << run.error();
}

/// A model that answers every scene with a patch that fails: by default at once.
/// By default a patch that stands and waits, then fails: verification finds it unresolved
/// (it only waited) and swaps it, so its failure happens in the run.
std::vector<agents::testing::ScriptedReply> failingPatchScript(
    const std::string& patch =
        R"({"xml": "<BehaviorTree ID='WaitThenFail'><Sequence><Wait wait_duration='2'/><AlwaysFailure/></Sequence></BehaviorTree>"})") {
  using agents::testing::completionBody;
  const std::string scene =
      R"({"objects": [{"symbol": "T", "track": "T1", "type": "truck", "lane": "ego", "distance_m": 5,
                       "lateral_m": 0, "description": "a truck"}], "relations": [],
          "verification": "seen", "confidence": 90, "isCritical": true,
          "issueExplanation": "the lane is blocked", "sceneDescription": "a truck ahead"})";
  const std::string plan = R"({"reasoning": "try", "subgoals": ["Wait, then fail."]})";
  return {
      {200, completionBody(scene, "stop", 10, 10)}, {200, completionBody(plan, "stop", 10, 10)},
      {200, completionBody(patch, "stop", 10, 10)}, {200, completionBody(scene, "stop", 10, 10)},
      {200, completionBody(plan, "stop", 10, 10)},  {200, completionBody(patch, "stop", 10, 10)}};
}

TEST(ScenarioRunner, APatchThatFailsIsReportedAsThePatchsFailureAndEachRunKeepsItsFrame) {
  agents::testing::FakeChatServer server(failingPatchScript());
  RunnerSettings settings = settingsFor("failing_patch", true);
  settings.agents_config = agentsConfigFor(server.baseUrl());
  std::ostringstream log;
  const auto run = runScenario(scenarioPath("fire_truck_blockage"), settings, log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_EQ(run->outcome, world::ExpectedOutcome::operator_request) << log.str();
  EXPECT_EQ(run->pipeline_runs, 2);
  EXPECT_EQ(run->swaps, 2);
  ASSERT_EQ(run->failures.size(), 3u) << log.str();
  EXPECT_EQ(run->failures[0].source, FailureSource::baseline);
  EXPECT_EQ(run->failures[1].source, FailureSource::patch);
  EXPECT_NE(run->failures[1].reason.find("/AgentPatch/"), std::string::npos)
      << run->failures[1].reason;
  EXPECT_NE(run->failures[1].reason.find("AlwaysFailure: returned FAILURE (the node gives no "
                                         "reason)"),
            std::string::npos)
      << run->failures[1].reason;
  EXPECT_NE(log.str().find("patch FAILURE: "), std::string::npos) << log.str();
  EXPECT_EQ(run->frames,
            (std::vector<std::string>{"descriptor_frame_1.png", "descriptor_frame_2.png"}));
  for (const auto& frame : run->frames) EXPECT_TRUE(fs::exists(fs::path(run->run_dir) / frame));
  const RunRecord record = toRunRecord(run.value());
  EXPECT_EQ(record.agents.at("generator").calls, 2);
  EXPECT_EQ(record.agents.at("descriptor").token_source, "usage");
  EXPECT_EQ(record.operator_calls, 1);
}

TEST(ScenarioRunner, APatchThatFailsVerificationIsNeverSwappedAndTheOperatorIsToldWhy) {
  // Back, then straight on into the fire truck: the drive stops short of it, blocked, in
  // every copy, having moved (a patch that only stood and waited would be unresolved).
  agents::testing::FakeChatServer server(failingPatchScript(
      R"({"xml": "<BehaviorTree ID='IntoTheTruck'><Sequence><BackUp backup_dist='3' backup_speed='1'/><DriveOnHeading dist_to_travel='30' speed='2'/></Sequence></BehaviorTree>"})"));
  RunnerSettings settings = settingsFor("rejected_patch", true);
  settings.agents_config = agentsConfigFor(server.baseUrl());
  std::ostringstream log;
  const auto run = runScenario(scenarioPath("fire_truck_blockage"), settings, log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_EQ(run->outcome, world::ExpectedOutcome::operator_request) << log.str();
  EXPECT_EQ(run->swaps, 0);
  EXPECT_EQ(run->pipeline_runs, 2) << "a second run is asked with the findings";
  EXPECT_EQ(run->verifications, (std::map<std::string, int>{{"rejected", 2}}));
  ASSERT_EQ(run->failures.size(), 1u);
  EXPECT_EQ(run->episode.operator_message.rfind("no patch passes verification after 2 attempts", 0),
            0u)
      << run->episode.operator_message;
  EXPECT_NE(run->episode.operator_message.find("the patch fails at t = "), std::string::npos)
      << run->episode.operator_message;
  EXPECT_NE(log.str().find("verification: rejected, as generated 0/16 copies pass"),
            std::string::npos)
      << log.str();
  // The second pipeline run hears the findings of the first.
  const auto requests = server.requests();
  ASSERT_EQ(requests.size(), 6u);
  EXPECT_EQ(requests[0].dump().find("verification_findings"), std::string::npos);
  EXPECT_NE(requests[3].dump().find("verification_findings"), std::string::npos);

  std::ifstream report_file(fs::path(run->run_dir) / "report.json");
  const nlohmann::json report = nlohmann::json::parse(report_file);
  ASSERT_EQ(report.size(), 2u);
  const nlohmann::json& verification = report[0].at("verification");
  EXPECT_EQ(verification.at("decision"), "rejected");
  EXPECT_EQ(verification.at("copies"), 16);
  EXPECT_EQ(verification.at("seed"), 1);
  EXPECT_EQ(verification.at("passed"), 0);
  ASSERT_EQ(verification.at("outcomes").size(), 16u);
  EXPECT_EQ(verification.at("outcomes")[0].at("outcome"),
            verify::toString(verify::CopyEnding::patch_failed));
  EXPECT_EQ(verification.at("search").size(), 8u) << "every setting tried is reported";
  EXPECT_FALSE(report[0].contains("operator_call"));
  EXPECT_EQ(report[1].at("operator_call").at("cause"), "no_verified_patch");
  EXPECT_EQ(run->operator_cause, repair::OperatorCause::no_verified_patch);
  EXPECT_EQ(toRunRecord(run.value()).verifications.at("rejected"), 2);
}

/// Runs a shipped scenario and checks what every repaired or clear run on an open road
/// must show: the goal reached, no collision and no road departure (the road's edge is a
/// collision), every pose on the road, the car back in its own lane at the end.
void expectGoalReachedInOwnLane(const std::string& name, bool use_agents, int expected_swaps) {
  std::ostringstream log;
  const auto scenario = world::loadScenario(scenarioPath(name));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const auto run = runScenario(scenarioPath(name), settingsFor(name, use_agents), log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_TRUE(run->passed) << run->verdict << "\n" << log.str();
  EXPECT_EQ(run->episode.outcome, nav::EpisodeOutcome::goal_reached);
  EXPECT_EQ(run->episode.collision_count, 0);
  EXPECT_EQ(run->swaps, expected_swaps);
  const world::Road& road = scenario->road;
  for (const nav::TrajectorySample& sample : run->episode.trajectory) {
    ASSERT_NE(road.surfaceAt(geometry::position(sample.pose)), world::Surface::off_road)
        << "t = " << sample.time_s;
  }
  ASSERT_FALSE(run->episode.trajectory.empty());
  const auto lane = road.laneAt(geometry::position(run->episode.trajectory.back().pose));
  ASSERT_TRUE(lane.has_value());
  EXPECT_EQ(lane->lane->id, "ego");
  EXPECT_LT(std::abs(lane->offset_from_center_m), 0.4);
}

TEST(ScenarioRunner, TheBaselineDrivesARounded60DegreeVertex) {
  // The road rounds the vertex to a 13.75 m radius; the lattice keeps the car's body, not
  // its rear axle, on the lane's centre there (planned on the axle, its front swung 0.35 m
  // out of a 14.65 m lane radius and no path was found from the start).
  expectGoalReachedInOwnLane("sharp_bend_rounded_60deg", false, 0);
}

TEST(ScenarioRunner, TheBaselineDrivesA90DegreeArcAndARounded90DegreeVertex) {
  expectGoalReachedInOwnLane("sharp_bend_90deg_arc", false, 0);
  expectGoalReachedInOwnLane("sharp_bend_rounded_90deg_truck_after", true, 1);
}

TEST(ScenarioRunner, TheBaselineStopsBehindACarParkedOnA25DegreeBendAsOnAStraightRoad) {
  // Blocked in front of the car, not start_in_collision: the car stands clear of it, in
  // its lane, and the failure lies where the scene expects it.
  std::ostringstream log;
  auto settings = settingsFor("parked_on_bend_baseline", false);
  // Its agentic pass does not succeed yet, so the scene is not one of the suite's.
  const auto run =
      runScenario(std::string(P2P_SOURCE_DIR) +
                      "/test/scenarios/not_yet_passing/sharp_bend_25deg_parked_car.yaml",
                  settings, log);
  ASSERT_TRUE(run.ok()) << run.error();
  EXPECT_TRUE(run->passed) << run->verdict << "\n" << log.str();
  EXPECT_EQ(run->episode.collision_count, 0);
  ASSERT_EQ(run->failures.size(), 1u);
  EXPECT_NE(run->failures[0].reason.find("FollowPath: blocked"), std::string::npos)
      << run->failures[0].reason;
  EXPECT_EQ(run->failures[0].reason.find("start_in_collision"), std::string::npos);
}

TEST(ScenarioRunner, AStaggeredClosureIsPassedReturningToOurLaneBetweenTheTwoBlockages) {
  // Cones close our lane from x = 50 to 70 m, a barrier the oncoming lane at 94 m: the pass
  // returns between them, and the car passes the barrier in its own lane.
  expectGoalReachedInOwnLane("staggered_closure_cones_then_barrier_24m", true, 1);
}

}  // namespace
}  // namespace p2p::runner
