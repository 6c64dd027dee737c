#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "prompts_to_pavement/eval/suite.hpp"

namespace p2p::eval {
namespace {

namespace fs = std::filesystem;
using runner::RunRecord;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("p2p_test_eval_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string packageScenario(const std::string& name) {
  return std::string(P2P_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml";
}

/// open_road with its expectations or its ego replaced.
std::string openRoadWith(const std::string& from, const std::string& to) {
  std::ifstream in(packageScenario("open_road"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

/// wrong_expect.yaml (open road expected to fail) and inside.yaml (the car starts in a cone).
void writeOpenRoadVariants(const fs::path& dir) {
  std::ofstream(dir / "wrong_expect.yaml")
      << openRoadWith("expect: {baseline: success", "expect: {baseline: failure");
  std::ofstream(dir / "inside.yaml")
      << openRoadWith("obstacles: []",
                      "obstacles:\n  - {type: cone, x: 11, y: -1.75, length: 0.4, width: 0.4, "
                      "height: 0.7}");
}

RunRecord record(const std::string& file, const std::string& mode) {
  RunRecord r;
  r.scenario = fs::path(file).stem().string();
  r.file = file;
  r.mode = mode;
  r.outcome = "success";
  r.expected = "success";
  r.pass = true;
  r.verdict = "success as expected";
  return r;
}

void writeResults(const fs::path& dir, const std::vector<RunRecord>& records) {
  fs::create_directories(dir);
  std::ofstream out(dir / "results.jsonl");
  for (const auto& r : records) out << runner::toJson(r).dump() << '\n';
}

TEST(Suite, ListsTheYamlFilesOfAFolderSortedAndTheFilesOfAList) {
  const fs::path dir = freshDir("list");
  for (const char* name : {"b.yaml", "a.yaml", "notes.md"}) std::ofstream(dir / name) << "x";
  const auto folder = listScenarioFiles(dir.string());
  ASSERT_TRUE(folder.ok()) << folder.error();
  EXPECT_EQ(folder.value(),
            (std::vector<std::string>{(dir / "a.yaml").string(), (dir / "b.yaml").string()}));
  std::ofstream(dir / "subset.txt") << "# CI subset\nb.yaml\n\n  a.yaml  # trailing comment\n";
  const auto list = listScenarioFiles((dir / "subset.txt").string());
  ASSERT_TRUE(list.ok()) << list.error();
  EXPECT_EQ(list->size(), 2u);
  std::ofstream(dir / "broken.txt") << "a.yaml\nmissing.yaml\n";
  const auto broken = listScenarioFiles((dir / "broken.txt").string());
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().find("broken.txt:2: no scenario file"), std::string::npos)
      << broken.error();
}

TEST(Suite, ShardsAreDisjointAndCoverTheSuite) {
  const auto jobs =
      makeJobs({"a.yaml", "b.yaml", "c.yaml", "d.yaml", "e.yaml"}, {"baseline", "agentic"});
  ASSERT_EQ(jobs.size(), 10u);
  std::vector<std::string> seen;
  for (int i = 0; i < 3; ++i) {
    const auto shard = selectShard(jobs, i, 3);
    ASSERT_TRUE(shard.ok());
    // Scenes 0 and 3, 1 and 4, then 2: each in both modes.
    EXPECT_EQ(shard->size(), i < 2 ? 4u : 2u);
    for (std::size_t j = 0; j < shard->size(); j += 2) {
      EXPECT_EQ(shard.value()[j].scenario_file, shard.value()[j + 1].scenario_file);
      EXPECT_EQ(shard.value()[j].mode, "baseline");
      EXPECT_EQ(shard.value()[j + 1].mode, "agentic");
    }
    for (const auto& job : shard.value()) seen.push_back(job.name());
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end());
  EXPECT_EQ(seen.size(), 10u);
  const auto bad = selectShard(jobs, 3, 3);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "--shard 3/3: expected i/n with n >= 1 and 0 <= i < n");
}

TEST(Suite, MergeCombinesShardsAndRefusesOverlaps) {
  const fs::path root = freshDir("merge");
  writeResults(root / "s0", {record("b.yaml", "agentic"), record("a.yaml", "baseline")});
  writeResults(root / "s1", {record("a.yaml", "agentic")});
  const auto merged = mergeResults({(root / "s0").string(), (root / "s1").string()});
  ASSERT_TRUE(merged.ok()) << merged.error();
  ASSERT_EQ(merged->size(), 3u);
  EXPECT_EQ(merged.value()[0].file, "a.yaml");
  EXPECT_EQ(merged.value()[0].mode, "agentic");
  EXPECT_EQ(merged.value()[2].file, "b.yaml");

  writeResults(root / "s2", {record("a.yaml", "agentic")});
  const auto overlap = mergeResults({(root / "s1").string(), (root / "s2").string()});
  ASSERT_FALSE(overlap.ok());
  EXPECT_NE(overlap.error().find("a.yaml (agentic) is in both"), std::string::npos)
      << overlap.error();

  std::ofstream(root / "s2" / "results.jsonl", std::ios::app) << "{\"scenario\": 1}\n";
  const auto bad = readResults((root / "s2" / "results.jsonl").string());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("results.jsonl:2: not a run record"), std::string::npos)
      << bad.error();
}

TEST(Suite, WritesResultsSummariesAndPlotsThatReadBack) {
  const fs::path dir = freshDir("outputs");
  const std::vector<RunRecord> records = {record("a.yaml", "baseline"),
                                          record("a.yaml", "agentic")};
  const auto written = writeSuiteOutputs(records, dir.string());
  ASSERT_TRUE(written.ok()) << written.error();
  for (const char* name :
       {"results.jsonl", "summary.md", "summary.json", "pass_rate.png", "agent_costs.png"}) {
    EXPECT_GT(fs::file_size(dir / name), 0u) << name;
  }
  const auto back = readResults((dir / "results.jsonl").string());
  ASSERT_TRUE(back.ok());
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ(runner::toJson(back.value()[1]), runner::toJson(records[1]));
}

int exitCodeOf(const std::string& arguments) {
  const int status =
      std::system((std::string(P2P_RUN_SCENARIO) + " " + arguments + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RunScenarioCommand, ExitsZeroOnTheExpectedOutcomeOneOnAnotherTwoOnUnusableInput) {
  const fs::path dir = freshDir("exit_codes");
  writeOpenRoadVariants(dir);
  const std::string out = " --baseline-only --out " + (dir / "run").string();
  EXPECT_EQ(exitCodeOf(packageScenario("open_road") + out), 0);
  EXPECT_EQ(exitCodeOf((dir / "wrong_expect.yaml").string() + out), 1);
  EXPECT_EQ(exitCodeOf((dir / "inside.yaml").string() + out), 2);
  EXPECT_EQ(exitCodeOf((dir / "missing.yaml").string() + out), 2);
  EXPECT_EQ(exitCodeOf("--no-such-option"), 2);
}

TEST(RunScenarioCommand, TheMainJobVerifiesThePatchAndSaysWhereTheArtifactsAre) {
  const fs::path dir = freshDir("main_job");
  const fs::path printed = dir / "stdout.txt";
  const std::string command = std::string(P2P_RUN_SCENARIO) + " " +
                              packageScenario("fire_truck_blockage") + " --out " +
                              (dir / "run").string() + " > " + printed.string() + " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  std::ifstream in(printed);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const std::string& line :
       {std::string("offline rule-based reference backend (p2p-rules-v1, no neural model)"),
        std::string(", patches verified before the swap\n"),
        std::string("verification: verified, as generated 16/16 copies pass"),
        std::string("ms wall (agents + validation + verification + swap)\n"),
        std::string("result: success (expected success) -> PASS\n"),
        "run folder: " + (dir / "run").string() + "\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << "missing '" << line << "' in\n" << text;
  }
  EXPECT_TRUE(fs::exists(dir / "run" / "report.json"));
}

TEST(Suite, WorkersRecordPassesMissesUnusableInputAndWallTimeouts) {
  const fs::path dir = freshDir("workers");
  writeOpenRoadVariants(dir);
  WorkerOptions options;
  options.runner_binary = P2P_RUN_SCENARIO;
  options.out_dir = (dir / "out").string();
  options.jobs = 2;
  const std::vector<EvalJob> jobs = {{packageScenario("open_road"), "baseline"},
                                     {(dir / "wrong_expect.yaml").string(), "baseline"},
                                     {(dir / "inside.yaml").string(), "baseline"}};
  std::ostringstream progress;
  const auto records = runJobs(jobs, options, progress);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_TRUE(records[0].pass) << records[0].verdict;
  EXPECT_EQ(records[0].outcome, "success");
  EXPECT_EQ(records[0].family, "clear");
  EXPECT_DOUBLE_EQ(records[0].route_completion, 1.0);
  EXPECT_EQ(records[0].collisionCount(), 0);
  EXPECT_FALSE(records[1].pass);
  EXPECT_EQ(records[1].outcome, "success");
  EXPECT_EQ(records[1].expected, "failure");
  EXPECT_FALSE(records[2].pass);
  EXPECT_EQ(records[2].outcome, "error");
  EXPECT_NE(records[2].verdict.find("unusable input (exit 2)"), std::string::npos)
      << records[2].verdict;
  EXPECT_NE(records[2].verdict.find("the car starts inside obstacles[0] (cone at (11.0, -1.8))"),
            std::string::npos)
      << records[2].verdict;
  EXPECT_NE(progress.str().find("[p2p_eval] 3/3 done, 1 pass"), std::string::npos)
      << progress.str();

  options.timeout_s = 0.0;
  const auto killed = runJobs({jobs[0]}, options, progress);
  ASSERT_EQ(killed.size(), 1u);
  EXPECT_EQ(killed[0].outcome, "wall_timeout");
  EXPECT_FALSE(killed[0].pass);
  EXPECT_EQ(killed[0].expected, "success");
}

TEST(Suite, TheSameScenarioFailsAtTheSamePlaceInTwoProcessesRunningSideBySide) {
  // The planner's search is bounded by iterations, not seconds: two runs competing for the
  // cores end alike.
  const fs::path dir = freshDir("reproducible");
  WorkerOptions options;
  options.runner_binary = P2P_RUN_SCENARIO;
  options.out_dir = (dir / "out").string();
  options.jobs = 2;
  const std::string copy = (dir / "fire_truck_copy.yaml").string();
  fs::copy_file(packageScenario("fire_truck_blockage"), copy);
  std::ostringstream progress;
  const auto records =
      runJobs({{packageScenario("fire_truck_blockage"), "baseline"}, {copy, "baseline"}}, options,
              progress);
  ASSERT_EQ(records.size(), 2u);
  ASSERT_EQ(records[0].failures.size(), 1u) << records[0].verdict;
  ASSERT_EQ(records[1].failures.size(), 1u) << records[1].verdict;
  EXPECT_DOUBLE_EQ(records[0].failures[0].time_s, records[1].failures[0].time_s);
  EXPECT_DOUBLE_EQ(records[0].failures[0].pose.x, records[1].failures[0].pose.x);
  EXPECT_DOUBLE_EQ(records[0].failures[0].pose.y, records[1].failures[0].pose.y);
  EXPECT_EQ(records[0].failures[0].reason, records[1].failures[0].reason);
}

}  // namespace
}  // namespace p2p::eval
