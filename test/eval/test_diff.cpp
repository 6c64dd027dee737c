// p2p_eval diff: two result sets compared run for run, and its exit code.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "prompts_to_pavement/eval/diff.hpp"

namespace p2p::eval {
namespace {

namespace fs = std::filesystem;
using runner::RunRecord;

RunRecord record(const std::string& scenario, const std::string& mode, bool pass) {
  RunRecord run;
  run.scenario = scenario;
  run.file = "config/scenarios/" + scenario + ".yaml";
  run.mode = mode;
  run.outcome = pass ? "success" : "operator";
  run.expected = "success";
  run.pass = pass;
  run.verdict = pass ? "success as expected" : "operator, expected success";
  run.sim_time_s = 60.04;
  run.wall_time_s = 1.3;
  run.distance_to_goal_m = pass ? 0.4 : 70.0;
  if (!pass) run.operator_cause = "no_verified_patch";
  run.verifications = {{pass ? "verified" : "rejected", 1}};
  return run;
}

TEST(ResultsDiff, IdenticalSetsChangeNothingAndWallTimesAreNotCompared) {
  std::vector<RunRecord> before = {record("fire_truck", "agentic", true),
                                   record("open_road", "baseline", true)};
  std::vector<RunRecord> after = before;
  after[0].wall_time_s = 9.9;
  after[1].sim_time_s = 60.01;  // the same to 0.1 s
  const ResultsDiff diff = diffResults(before, after);
  EXPECT_EQ(diff.compared, 2);
  EXPECT_TRUE(diff.changed.empty());
  EXPECT_FALSE(diff.regressed());
  EXPECT_EQ(formatDiff(diff), "2 runs compared, 0 changed\n");
}

TEST(ResultsDiff, AFlippedRunIsNamedWithEachFieldThatChanged) {
  const std::vector<RunRecord> before = {record("fire_truck", "agentic", true),
                                         record("bus_stop", "agentic", false)};
  const std::vector<RunRecord> after = {record("fire_truck", "agentic", false),
                                        record("bus_stop", "agentic", true),
                                        record("new_scene", "baseline", true)};
  const ResultsDiff diff = diffResults(before, after);
  EXPECT_TRUE(diff.regressed());
  ASSERT_EQ(diff.changed.size(), 2u);
  EXPECT_EQ(diff.only_after, std::vector<std::string>{"new_scene (baseline)"});
  EXPECT_EQ(formatDiff(diff),
            "fire_truck (agentic)  NOW FAILS\n"
            "  outcome: success -> operator\n"
            "  pass: PASS -> FAIL\n"
            "  distance to goal: 0.40 m -> 70.00 m\n"
            "  verifications: verified 1 -> rejected 1\n"
            "  operator cause: none -> no_verified_patch\n"
            "bus_stop (agentic)\n"
            "  outcome: operator -> success\n"
            "  pass: FAIL -> PASS\n"
            "  distance to goal: 70.00 m -> 0.40 m\n"
            "  verifications: rejected 1 -> verified 1\n"
            "  operator cause: no_verified_patch -> none\n"
            "new_scene (baseline)  only after\n"
            "2 runs compared, 2 changed, 1 passed before and fail now\n");
}

void writeResults(const fs::path& dir, const std::vector<RunRecord>& records) {
  fs::create_directories(dir);
  std::ofstream out(dir / "results.jsonl");
  for (const RunRecord& run : records) out << runner::toJson(run).dump() << '\n';
}

int exitCodeOf(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(EvalDiffCommand, ExitsZeroWithoutARegressionOneWithOneAndTwoForAMissingFolder) {
  const fs::path root = fs::temp_directory_path() / "p2p_eval_diff_test";
  fs::remove_all(root);
  writeResults(root / "before", {record("fire_truck", "agentic", true)});
  writeResults(root / "same", {record("fire_truck", "agentic", true)});
  writeResults(root / "flipped", {record("fire_truck", "agentic", false)});
  const std::string eval = std::string(P2P_EVAL) + " diff ";
  const std::string quiet = " > " + (root / "out.txt").string() + " 2>&1";
  EXPECT_EQ(exitCodeOf(eval + (root / "before").string() + " " + (root / "same").string() + quiet),
            0);
  EXPECT_EQ(
      exitCodeOf(eval + (root / "before").string() + " " + (root / "flipped").string() + quiet), 1);
  std::ifstream printed(root / "out.txt");
  const std::string text((std::istreambuf_iterator<char>(printed)), {});
  EXPECT_NE(text.find("fire_truck (agentic)  NOW FAILS"), std::string::npos) << text;
  EXPECT_EQ(
      exitCodeOf(eval + (root / "before").string() + " " + (root / "absent").string() + quiet), 2);
  fs::remove_all(root);
}

}  // namespace
}  // namespace p2p::eval
