// Runs every case of the BehaviorTree.CPP conformance pack (P2P_BT_CONFORMANCE_DIR) through
// the trace harness and compares the traces with the recorded ones: expected/ under
// tickExactlyOnce, expected_once/ (else expected/) under tickOnce. A case may differ only
// when docs/BT_COMPATIBILITY.md lists it for that tick mode, and a listed case must differ.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../../../src/bt/conformance/trace_harness.hpp"

namespace p2p::bt::conformance {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::vector<std::string> caseIds(const fs::path& pack) {
  std::vector<std::string> ids;
  std::istringstream index(readText(pack / "INDEX.tsv"));
  for (std::string line; std::getline(index, line);) {
    const std::string id = line.substr(0, line.find('\t'));
    if (!id.empty()) ids.push_back(id);
  }
  return ids;
}

const char* modeName(TickMode mode) {
  return mode == TickMode::kExactlyOnce ? "tickExactlyOnce" : "tickOnce";
}

// The rows of docs/BT_COMPATIBILITY.md: "| `case_id` | tickExactlyOnce|tickOnce|both | ...".
std::set<std::pair<std::string, TickMode>> listedDifferences(const std::string& document,
                                                             std::vector<std::string>& errors) {
  std::set<std::pair<std::string, TickMode>> listed;
  std::istringstream lines(document);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::size_t id_end = line.find('`', 3);
    const std::size_t mode_begin = line.find('|', id_end);
    const std::size_t mode_end = line.find('|', mode_begin + 1);
    if (id_end == std::string::npos || mode_end == std::string::npos) {
      errors.push_back("malformed row: " + line);
      continue;
    }
    const std::string id = line.substr(3, id_end - 3);
    std::string mode = line.substr(mode_begin + 1, mode_end - mode_begin - 1);
    mode.erase(0, mode.find_first_not_of(' '));
    mode.erase(mode.find_last_not_of(' ') + 1);
    if (mode == "both" || mode == "tickExactlyOnce") listed.emplace(id, TickMode::kExactlyOnce);
    if (mode == "both" || mode == "tickOnce") listed.emplace(id, TickMode::kOnce);
    if (mode != "both" && mode != "tickExactlyOnce" && mode != "tickOnce") {
      errors.push_back("row of " + id + " names the tick mode '" + mode +
                       "'; write tickExactlyOnce, tickOnce or both");
    }
  }
  return listed;
}

std::string firstDifference(const std::vector<std::string>& expected,
                            const std::vector<std::string>& actual) {
  for (std::size_t index = 0; index < std::max(expected.size(), actual.size()); ++index) {
    const std::string want = index < expected.size() ? expected[index] : "(no line)";
    const std::string got = index < actual.size() ? actual[index] : "(no line)";
    if (want != got) return "\n  expected: " + want + "\n  actual:   " + got;
  }
  return "";
}

/// True when the CI variable is set to anything but "", "0" or "false".
bool runningUnderCi() {
  const char* ci = std::getenv("CI");
  if (ci == nullptr) return false;
  const std::string value = ci;
  return !value.empty() && value != "0" && value != "false";
}

TEST(BtConformance, EveryCaseMatchesBehaviorTreeCppUnlessListed) {
  const fs::path pack = P2P_BT_CONFORMANCE_DIR;
  if (pack.empty() || !fs::exists(pack / "INDEX.tsv")) {
    const std::string missing = "no conformance pack at '" + pack.string() +
                                "'; configure with -DP2P_BT_CONFORMANCE_DIR=<pack directory>";
    // Under CI a missing pack is a failure: a skipped check would report green.
    if (runningUnderCi()) FAIL() << missing;
    GTEST_SKIP() << missing << " to run it";
  }
  std::vector<std::string> errors;
  const auto listed =
      listedDifferences(readText(fs::path(P2P_SOURCE_DIR) / "docs/BT_COMPATIBILITY.md"), errors);
  for (const std::string& error : errors) ADD_FAILURE() << "docs/BT_COMPATIBILITY.md: " << error;

  const std::vector<std::string> ids = caseIds(pack);
  ASSERT_FALSE(ids.empty()) << "INDEX.tsv lists no case";
  const std::set<std::string> known(ids.begin(), ids.end());
  for (const auto& [id, mode] : listed) {
    EXPECT_TRUE(known.count(id)) << "docs/BT_COMPATIBILITY.md lists " << id
                                 << ", which is not a case of the pack";
  }

  std::map<TickMode, int> matching;
  for (const TickMode mode : {TickMode::kExactlyOnce, TickMode::kOnce}) {
    for (const std::string& id : ids) {
      fs::path expected_path = pack / "expected" / (id + ".txt");
      if (mode == TickMode::kOnce && fs::exists(pack / "expected_once" / (id + ".txt"))) {
        expected_path = pack / "expected_once" / (id + ".txt");
      }
      std::ostringstream diagnostics;
      const auto actual = traceLines(runCase((pack / "cases" / (id + ".xml")).string(), mode,
                                             TimeSource::kSimulated, diagnostics));
      const auto expected = traceLines(readText(expected_path));
      const bool matches = actual == expected;
      const bool is_listed = listed.count({id, mode}) > 0;
      if (matches) ++matching[mode];
      if (!matches && !is_listed) {
        ADD_FAILURE() << id << " (" << modeName(mode) << ") differs from "
                      << expected_path.filename().string() << " of "
                      << expected_path.parent_path().filename().string()
                      << firstDifference(expected, actual) << "\n  loader: " << diagnostics.str();
      }
      if (matches && is_listed) {
        ADD_FAILURE() << id << " (" << modeName(mode)
                      << ") matches BehaviorTree.CPP but docs/BT_COMPATIBILITY.md lists it as a "
                         "difference; remove its row";
      }
    }
  }
  std::cout << "BehaviorTree.CPP conformance: " << matching[TickMode::kExactlyOnce] << " of "
            << ids.size() << " cases match under tickExactlyOnce, " << matching[TickMode::kOnce]
            << " of " << ids.size() << " under tickOnce; " << listed.size()
            << " listed deliberate differences (case and tick mode)\n";
}

}  // namespace
}  // namespace p2p::bt::conformance
