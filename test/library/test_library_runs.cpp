// The library of verified patches in headless runs: reuse with no model call, fallback to the
// agents where the nearest entry does not verify, and a run with a file it cannot use.
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "prompts_to_pavement/library/patch_library.hpp"
#include "prompts_to_pavement/offline/backend.hpp"
#include "prompts_to_pavement/runner/scenario_runner.hpp"
// After the runner: httplib's headers must not precede Eigen's.
#include "../agents/fake_server.hpp"

namespace p2p::runner {
namespace {

namespace fs = std::filesystem;

std::string scenarioPath(const std::string& name) {
  return std::string(P2P_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml";
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

/// A scenario's text with `from` replaced by `to`, written to a temporary file.
std::string scenarioVariant(const std::string& name, const std::string& from, const std::string& to,
                            const std::string& variant) {
  std::string text = readText(scenarioPath(name));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path path = fs::temp_directory_path() / ("p2p_library_" + variant + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

/// The offline reference backend behind a server that counts the model calls.
class CountingOfflineServer {
 public:
  CountingOfflineServer()
      : server_([this](const nlohmann::json& request) {
          const offline::OfflineBackend::Reply reply = backend_.complete(request);
          return agents::testing::ScriptedReply(reply.status, reply.body.dump());
        }) {}
  std::string baseUrl() const { return server_.baseUrl(); }
  std::size_t calls() const { return server_.requests().size(); }
  std::vector<nlohmann::json> requests() const { return server_.requests(); }

 private:
  offline::OfflineBackend backend_;
  agents::testing::FakeChatServer server_;
};

class LibraryRuns : public ::testing::Test {
 protected:
  LibraryRuns() : folder_(fs::temp_directory_path() / ("p2p_library_runs_" + testName())) {
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  ~LibraryRuns() override { fs::remove_all(folder_); }

  static std::string testName() {
    return ::testing::UnitTest::GetInstance()->current_test_info()->name();
  }

  /// A run with the library at `library` against `server`, with the runner's budget of
  /// pipeline runs unless `max_pipeline_runs` is given.
  RunSummary run(const std::string& scenario, const CountingOfflineServer& server,
                 const std::string& name, const std::string& library,
                 std::optional<int> max_pipeline_runs = std::nullopt) {
    RunnerSettings settings;
    if (max_pipeline_runs) settings.budget.max_pipeline_runs = *max_pipeline_runs;
    settings.package_root = P2P_SOURCE_DIR;
    settings.output_dir = (folder_ / name).string();
    settings.patch_library = library;
    std::string config = readText(std::string(P2P_SOURCE_DIR) + "/config/agents.yaml");
    const std::string default_url = "http://127.0.0.1:8765/v1";
    EXPECT_NE(config.find(default_url), std::string::npos);
    config.replace(config.find(default_url), default_url.size(), server.baseUrl());
    EXPECT_NE(config.find("verify: true"), std::string::npos);
    settings.agents_config = (folder_ / (name + "_agents.yaml")).string();
    std::ofstream(settings.agents_config) << config;
    std::ostringstream log;
    auto result = runScenario(scenario, settings, log);
    EXPECT_TRUE(result.ok()) << result.error();
    logs_ += log.str();
    return result.ok() ? std::move(result.value()) : RunSummary{};
  }

  std::string libraryPath() const { return (folder_ / "library.sqlite").string(); }

  static nlohmann::json report(const RunSummary& summary) {
    std::ifstream in(fs::path(summary.run_dir) / "report.json");
    return nlohmann::json::parse(in);
  }

  fs::path folder_;
  std::string logs_;
};

TEST_F(LibraryRuns, TheSecondFireTruckRunSwapsFromTheLibraryWithNoModelCall) {
  const CountingOfflineServer first_server;
  const RunSummary first =
      run(scenarioPath("fire_truck_blockage"), first_server, "first", libraryPath());
  EXPECT_TRUE(first.passed) << first.verdict << logs_;
  EXPECT_EQ(first.pipeline_runs, 1);
  EXPECT_GT(first_server.calls(), 0u);
  EXPECT_EQ(first.library_lookups, 1);
  EXPECT_EQ(first.library_stored, 1) << logs_;
  ASSERT_EQ(first.repairs.size(), 1u);
  EXPECT_EQ(first.repairs[0].source, "agents");
  EXPECT_EQ(report(first)[0].at("source"), "agents");

  const CountingOfflineServer second_server;
  const RunSummary second =
      run(scenarioPath("fire_truck_blockage"), second_server, "second", libraryPath());
  EXPECT_TRUE(second.passed) << second.verdict << logs_;
  EXPECT_EQ(second.outcome, world::ExpectedOutcome::success);
  EXPECT_LE(second.episode.distance_to_goal_m, 1.0);
  EXPECT_EQ(second.episode.collision_count, 0);
  EXPECT_EQ(second_server.calls(), 0u) << "no model call";
  EXPECT_EQ(second.pipeline_runs, 0);
  EXPECT_EQ(second.swaps, 1);
  ASSERT_EQ(second.repairs.size(), 1u);
  EXPECT_EQ(second.repairs[0].source, "library");
  EXPECT_EQ(second.repairs[0].tokens, 0);
  EXPECT_GT(second.repairs[0].tokens_saved, 0);
  EXPECT_EQ(second.library_stored, 0) << "a reuse is counted, not stored again";
  const nlohmann::json reports = report(second);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].at("source"), "library");
  EXPECT_EQ(reports[0].at("library").at("swapped"), true);
  EXPECT_EQ(reports[0].at("verification").at("copies"), 16) << "verified as a generated patch is";

  library::PatchLibrary::Opened opened = library::PatchLibrary::open(libraryPath());
  ASSERT_TRUE(opened.library) << opened.warning;
  const auto entries = opened.library->list().value();
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].reuses, 1);
  EXPECT_EQ(entries[0].good_ends, 1);
  EXPECT_EQ(entries[0].signature.blockers.size(), 1u);
}

TEST_F(LibraryRuns, TheBestEntryFailingVerificationHereFallsBackToTheAgents) {
  const CountingOfflineServer first_server;
  const RunSummary first =
      run(scenarioPath("fire_truck_blockage"), first_server, "first", libraryPath());
  ASSERT_EQ(first.library_stored, 1) << logs_;
  std::string stored_patch;
  {
    library::PatchLibrary::Opened opened = library::PatchLibrary::open(libraryPath());
    ASSERT_TRUE(opened.library) << opened.warning;
    const auto entries = opened.library->list().value();
    ASSERT_EQ(entries.size(), 1u);
    stored_patch = entries[0].patch_xml;
  }
  // Now a car that came the other way stands beside the fire truck: the stored pass only
  // waits there, which the library never swaps.
  const std::string blocked = scenarioVariant(
      "fire_truck_blockage",
      "  - {type: car, x: 150, y: 1.75, yaw: 3.14159, length: 4.5, width: 1.8, height: 1.5,\n     "
      "speed: 8.0}",
      "  - {type: car, x: 62, y: 1.75, yaw: 3.14159, length: 4.5, width: 1.8, height: 1.5}",
      "car_beside_truck");
  // One pipeline run: its patches do not pass here either, and each verification rolls a
  // patch that waits beside the truck out for the whole horizon.
  const CountingOfflineServer second_server;
  const RunSummary second = run(blocked, second_server, "second", libraryPath(), 1);
  EXPECT_GT(second_server.calls(), 0u) << "the agents were asked" << logs_;
  EXPECT_EQ(second.pipeline_runs, 1);
  const nlohmann::json reports = report(second);
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_EQ(reports[0].at("source"), "library");
  EXPECT_EQ(reports[0].at("library").at("swapped"), false);
  EXPECT_NE(reports[0].at("verification").at("decision"), "verified");
  EXPECT_NE(reports[0].at("verification").at("decision"), "tuned");
  EXPECT_EQ(reports[1].at("source"), "agents");
  EXPECT_EQ(reports[1].at("library_examples"), nlohmann::json::array({1}));
  for (const RepairRecord& repair : second.repairs) EXPECT_EQ(repair.source, "agents");
  // The entry that did not verify here is the Generator's example, in every sub-goal's
  // request; the Descriptor and the Planner are not shown it.
  // Message contents compared as JSON text: a content is a string or a list of parts.
  std::string example = nlohmann::json("Patch 1:\n" + stored_patch).dump();
  example = example.substr(1, example.size() - 2);
  int generator_requests = 0;
  for (const nlohmann::json& request : second_server.requests()) {
    const std::string system = request.at("messages").front().at("content").dump();
    const std::string messages = request.at("messages").dump();
    const bool shows_patch = messages.find(example) != std::string::npos;
    if (system.find("You are the Generator") == std::string::npos) {
      EXPECT_FALSE(shows_patch);
      continue;
    }
    ++generator_requests;
    EXPECT_TRUE(shows_patch) << messages;
  }
  EXPECT_GT(generator_requests, 0);
}

TEST_F(LibraryRuns, ARouteWithTwoSimilarBlockagesReusesTheFirstsPatchAtTheSecond) {
  // Two trucks 150 m apart in the own lane, nothing oncoming.
  const std::string route = scenarioVariant("fire_truck_blockage", "centerline: [[0, 0], [200, 0]]",
                                            "centerline: [[0, 0], [400, 0]]", "two_trucks_road");
  std::string text = readText(route);
  const std::string goal = "goal: {x: 120, y: -1.75, yaw: 0}";
  ASSERT_NE(text.find(goal), std::string::npos);
  text.replace(text.find(goal), goal.size(), "goal: {x: 300, y: -1.75, yaw: 0}");
  const std::string oncoming =
      "  - {type: car, x: 150, y: 1.75, yaw: 3.14159, length: 4.5, width: 1.8, height: 1.5,\n     "
      "speed: 8.0}";
  ASSERT_NE(text.find(oncoming), std::string::npos);
  text.replace(text.find(oncoming), oncoming.size(),
               "  - {type: truck, x: 210, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}");
  const std::string limit = "time_limit: 180";
  ASSERT_NE(text.find(limit), std::string::npos);
  text.replace(text.find(limit), limit.size(), "time_limit: 300");
  std::ofstream(route) << text;

  const CountingOfflineServer server;
  const RunSummary summary = run(route, server, "route", libraryPath());
  EXPECT_EQ(summary.outcome, world::ExpectedOutcome::success) << summary.verdict << logs_;
  EXPECT_EQ(summary.episode.collision_count, 0);
  ASSERT_EQ(summary.repairs.size(), 2u) << logs_;
  EXPECT_EQ(summary.repairs[0].source, "agents");
  EXPECT_EQ(summary.repairs[1].source, "library");
  EXPECT_EQ(summary.repairs[1].tokens, 0);
  EXPECT_EQ(summary.pipeline_runs, 1) << "the agents ran for the first truck only";
}

TEST_F(LibraryRuns, ALibraryThatCannotBeUsedIsAWarningAndTheRunGoesOnWithTheAgents) {
  const std::string corrupt = (folder_ / "corrupt.sqlite").string();
  std::ofstream(corrupt, std::ios::binary) << std::string(4096, '\x5a');
  const CountingOfflineServer server;
  const RunSummary summary = run(scenarioPath("fire_truck_blockage"), server, "corrupt", corrupt);
  EXPECT_TRUE(summary.passed) << summary.verdict;
  EXPECT_GT(server.calls(), 0u);
  EXPECT_EQ(summary.library_warning,
            "patch library " + corrupt +
                ": the file is not a readable SQLite database (corrupt?); running without the "
                "patch library");
  EXPECT_NE(logs_.find("warning: " + summary.library_warning), std::string::npos) << logs_;
  EXPECT_EQ(summary.library_lookups, 0);
  EXPECT_EQ(fs::file_size(corrupt), 4096u) << "the file is left as it was";
}

}  // namespace
}  // namespace p2p::runner
