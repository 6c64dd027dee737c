// The headless tools find the package's files from any working folder, take the files the
// user names relative to the working folder, and report a bad agents configuration with its
// file, line and key.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kSourceDir = P2P_SOURCE_DIR;

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

CommandResult runIn(const fs::path& dir, const std::string& command) {
  // Never in `dir`, which may be the checkout.
  const fs::path output = fs::path(::testing::TempDir()) / "p2p_command_output.txt";
  const int status = std::system(
      ("cd '" + dir.string() + "' && " + command + " > '" + output.string() + "' 2>&1").c_str());
  CommandResult result;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  std::ifstream in(output);
  result.output.assign(std::istreambuf_iterator<char>(in), {});
  return result;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("tool_paths_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The shipped agents configuration with `from` replaced by `to` at `dir`/agents.yaml; `line`
/// is set to the 1-based line of the change.
fs::path writeAgentsCopy(const fs::path& dir, const std::string& from, const std::string& to,
                         int& line) {
  std::ifstream in(kSourceDir + "/config/agents.yaml");
  std::ostringstream copy;
  line = 0;
  int number = 0;
  for (std::string text; std::getline(in, text);) {
    ++number;
    if (line == 0 && text == from) {
      text = to;
      line = number;
    }
    copy << text << '\n';
  }
  const fs::path path = dir / "agents.yaml";
  std::ofstream(path) << copy.str();
  return path;
}

TEST(ToolPaths, AgentsFindsItsDefaultConfigFromAnotherWorkingFolder) {
  const fs::path dir = freshDir("agents_default");
  const CommandResult result =
      runIn(dir, std::string(P2P_AGENTS) + " --image frame.png --context failure.json");
  // Past the config, the prompts and the catalog: the failure report the user named is
  // looked up in the working folder.
  EXPECT_EQ(result.output, "p2p_agents: cannot read the failure context failure.json\n");
  EXPECT_EQ(result.exit_code, 1);
}

TEST(ToolPaths, AgentsTakesAConfigTheUserNamesFromTheWorkingFolder) {
  const fs::path dir = freshDir("agents_named");
  int line = 0;
  writeAgentsCopy(dir, "    max_tokens: 600", "    max_token: 600", line);
  ASSERT_GT(line, 0);
  const CommandResult result =
      runIn(dir, std::string(P2P_AGENTS) + " --config agents.yaml --image f.png --context f.json");
  EXPECT_EQ(result.output, "p2p_agents: config: agents.yaml:" + std::to_string(line) +
                               ": agents.planner.max_token: unknown key (expected one of: "
                               "model, temperature, max_tokens, image_detail, image_width)\n");
  EXPECT_EQ(result.exit_code, 1);
}

TEST(ToolPaths, RunScenarioRefusesAMisspeltAgentsKeyWithFileLineAndKey) {
  const fs::path dir = freshDir("run_misspelt");
  int line = 0;
  const fs::path agents = writeAgentsCopy(
      dir, "  copies: 16                      # copy 0 is the perceived world itself",
      "  copys: 16", line);
  ASSERT_GT(line, 0);
  const CommandResult result =
      runIn(kSourceDir, std::string(P2P_RUN_SCENARIO) +
                            " config/scenarios/fire_truck_blockage.yaml --agents-config '" +
                            agents.string() + "' --out '" + (dir / "run").string() + "'");
  EXPECT_EQ(result.output,
            "p2p_run_scenario: config: " + agents.string() + ":" + std::to_string(line) +
                ": verification.copys: unknown key (expected one of: verify, copies, seed, "
                "horizon_s, rollout_batch_size, screen_batch_size, audit_screen, "
                "max_search_candidates, unseen_traffic, threads)\n");
  EXPECT_EQ(result.exit_code, 2) << "unusable input";
}

TEST(ToolPaths, RunScenarioReadsThePackageFilesUnderPackageRoot) {
  const fs::path dir = freshDir("run_root");
  const CommandResult result =
      runIn(dir, std::string(P2P_RUN_SCENARIO) + " '" + kSourceDir +
                     "/config/scenarios/open_road.yaml' --baseline-only --package-root elsewhere");
  EXPECT_EQ(result.output, "p2p_run_scenario: " + (dir / "elsewhere").string() +
                               "/config/vehicle.yaml: cannot open vehicle file\n");
  EXPECT_EQ(result.exit_code, 2) << "unusable input";
}

}  // namespace
