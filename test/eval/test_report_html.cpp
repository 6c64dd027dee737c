#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "prompts_to_pavement/eval/report_html.hpp"
#include "prompts_to_pavement/eval/suite.hpp"

namespace p2p::eval {
namespace {

namespace fs = std::filesystem;
using runner::RunRecord;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("p2p_test_report_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

RunRecord record(const std::string& scenario, const std::string& family, const std::string& mode,
                 bool pass, const fs::path& run_dir) {
  RunRecord r;
  r.scenario = scenario;
  r.family = family;
  r.file = scenario + ".yaml";
  r.mode = mode;
  r.outcome = pass ? "success" : "failure";
  r.expected = "success";
  r.pass = pass;
  r.verdict = pass ? "success as expected" : "failure, expected success";
  r.route_completion = pass ? 1.0 : 0.4;
  r.run_dir = run_dir.string();
  return r;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

const char* const kBaselineTree =
    "<root BTCPP_format=\"4\">\n"
    "  <BehaviorTree ID=\"AgentPatch\">\n"
    "    <AlwaysSuccess/>\n"
    "  </BehaviorTree>\n"
    "</root>\n";
const char* const kPatchedTree =
    "<root BTCPP_format=\"4\">\n"
    "  <BehaviorTree ID=\"AgentPatch\">\n"
    "    <BackUp backup_dist=\"9.0\"/>\n"
    "  </BehaviorTree>\n"
    "</root>\n";

/// The text between `<table ... id="table-ID">` and its `</table>`.
std::string tableOf(const std::string& html, const std::string& id) {
  const auto start = html.find("id=\"table-" + id + "\"");
  if (start == std::string::npos) return "";
  return html.substr(start, html.find("</table>", start) - start);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class ReportHtml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir("page");
    const fs::path patched = dir_ / "runs" / "truck-agentic";
    write(patched / "top_down.png", "png");
    write(patched / "timeline.txt", "t=0.0 s  goal sent\nt=33.1 s  swap: <AgentPatch> & go\n");
    write(patched / "baseline_tree.xml", kBaselineTree);
    write(patched / "patched_tree_1.xml", kPatchedTree);
    write(patched / "report.json", R"([{"outcome": "patched", "verification": {
        "decision": "verified", "passed": 2, "rolled_out": 2, "copies": 2, "seed": 1,
        "chosen": "", "findings": [], "outcomes": [
          {"index": 0, "seed": 11, "outcome": "patch_succeeded", "passed": true,
           "leaf": "PassObstacle", "min_clearance_m": 0.876, "end_time_s": 24.7},
          {"index": 1, "seed": 12, "outcome": "patch_failed", "passed": false,
           "leaf": "PassObstacle", "min_clearance_m": 0.2, "end_time_s": 9.0,
           "finding": "blocked <b>here</b>"}]}}])");
    const fs::path hostile = dir_ / "runs" / "hostile-baseline";
    write(hostile / "top_down.png", "png");
    write(hostile / "timeline.txt", "t=0.0 s  goal sent\n");
    // A shard's run folder beside the report's folder, as `p2p_eval merge` leaves them.
    const fs::path sharded = dir_.parent_path() / "p2p_test_report_shard" / "runs" / "a#1-baseline";
    fs::remove_all(sharded.parent_path().parent_path());
    write(sharded / "top_down.png", "png");

    records_ = {record("truck", "static_blocker", "agentic", true, patched),
                record("<img src=x onerror=alert(1)>", "curve", "baseline", false, hostile),
                record("a#1", "static_blocker", "baseline", true, sharded)};
    records_[0].pipeline_runs = 1;
    records_[0].swaps = 1;
    records_[0].agents["descriptor"] = {1, 2000.0, 800, 200, "estimated"};
    records_[1].verdict = "failure, expected success: the agent said \"</td><script>x()</script>\"";
    records_[1].collisions = {{"truck", 1}};
    html_ = reportHtml(records_, dir_.string());
  }

  fs::path dir_;
  std::vector<RunRecord> records_;
  std::string html_;
};

TEST_F(ReportHtml, HoldsTheSummaryTablesWithTheSummarysNumbers) {
  const std::string rates = tableOf(html_, "pass_rates");
  EXPECT_NE(rates.find("<tr><td>curve</td><td>0/1 (0 %)</td><td>—</td></tr>"), std::string::npos)
      << rates;
  EXPECT_NE(rates.find("<tr><td>static_blocker</td><td>1/1 (100 %)</td><td>1/1 (100 %)</td></tr>"),
            std::string::npos)
      << rates;
  EXPECT_NE(rates.find("<tr class=\"total\"><td>all</td><td>1/2 (50 %)</td><td>1/1 (100 %)</td>"),
            std::string::npos)
      << rates;
  // Baseline: RC (1.0 + 0.4) / 2, IS (1 + 0.6) / 2, DS (1 + 0.4 × 0.6) / 2.
  const std::string scores = tableOf(html_, "driving_score");
  EXPECT_NE(
      scores.find("<tr><td>baseline</td><td>0.620</td><td>0.700</td><td>0.800</td><td>1</td>"),
      std::string::npos)
      << scores;
  const std::string table_1 = tableOf(html_, "table_1");
  EXPECT_NE(table_1.find("<th>TC (estimated) mean</th>"), std::string::npos) << table_1;
  EXPECT_NE(table_1.find("<tr><td>descriptor</td><td>2.000</td>"), std::string::npos) << table_1;
  EXPECT_NE(table_1.find("<td>21.36</td><td>45111</td>"), std::string::npos) << table_1;
  for (const char* id : {"infractions", "operator_causes"}) {
    EXPECT_FALSE(tableOf(html_, id).empty()) << id;
  }
  EXPECT_NE(html_.find("<p>3 runs, 2 passed (67 %).</p>"), std::string::npos);
  EXPECT_NE(html_.find("<code>expect: operator</code>"), std::string::npos);
}

TEST_F(ReportHtml, HasOneFilterableRowPerRun) {
  EXPECT_EQ(count(html_, "<tr class=\"run "), 3u);
  EXPECT_NE(
      html_.find("<tr class=\"run pass\" data-family=\"static_blocker\" data-mode=\"agentic\" "
                 "data-outcome=\"success\" data-pass=\"pass\">"),
      std::string::npos);
  EXPECT_NE(html_.find("data-family=\"curve\" data-mode=\"baseline\" data-outcome=\"failure\" "
                       "data-pass=\"fail\""),
            std::string::npos);
  for (const char* filter : {"family", "mode", "outcome", "pass"}) {
    EXPECT_NE(html_.find(std::string("<select id=\"filter-") + filter + "\" data-attribute=\"" +
                         filter + "\">"),
              std::string::npos)
        << filter;
  }
  EXPECT_NE(html_.find("<option value=\"curve\">curve</option>\n"
                       "<option value=\"static_blocker\">static_blocker</option>"),
            std::string::npos);
  EXPECT_NE(html_.find("row.dataset[s.dataset.attribute] === s.value"), std::string::npos);
}

TEST_F(ReportHtml, ShowsTimelineTreesWithThePatchMarkedAndTheVerificationsCopies) {
  EXPECT_NE(html_.find("t=33.1 s  swap: &lt;AgentPatch&gt; &amp; go"), std::string::npos);
  EXPECT_NE(
      html_.find("<span class=\"added\">    &lt;BackUp backup_dist=&quot;9.0&quot;/&gt;</span>"),
      std::string::npos)
      << html_;
  EXPECT_NE(html_.find("<span class=\"removed\">    &lt;AlwaysSuccess/&gt;</span>"),
            std::string::npos);
  // The lines both trees share are not marked.
  EXPECT_EQ(count(html_, "<span class=\"added\">"), 1u);
  EXPECT_NE(html_.find("pipeline run 1: patched, verification verified, 2 of 2 copies rolled out "
                       "passed"),
            std::string::npos);
  EXPECT_NE(html_.find("<tr class=\"fail\"><td>1</td><td>12</td><td>patch_failed</td><td>false</td>"
                       "<td>PassObstacle</td><td>0.20</td>"),
            std::string::npos)
      << html_;
  EXPECT_NE(html_.find("<td>blocked &lt;b&gt;here&lt;/b&gt;</td>"), std::string::npos);
}

TEST_F(ReportHtml, EscapesEveryTextFromTheRuns) {
  EXPECT_EQ(html_.find("<img src=x"), std::string::npos);
  EXPECT_EQ(html_.find("<script>x()"), std::string::npos);
  EXPECT_NE(html_.find("<b>&lt;img src=x onerror=alert(1)&gt;</b>"), std::string::npos);
  EXPECT_NE(html_.find("the agent said &quot;&lt;/td&gt;&lt;script&gt;x()&lt;/script&gt;&quot;"),
            std::string::npos);
  // The page's own script is the only one.
  EXPECT_EQ(count(html_, "<script>"), 1u);
  EXPECT_EQ(escapeHtml("a'b\"c<d>&"), "a&#39;b&quot;c&lt;d&gt;&amp;");
}

TEST_F(ReportHtml, LinksImagesRelativeToTheReportAndLoadsNothingFromTheNetwork) {
  EXPECT_NE(html_.find("<img class=\"top-down\" src=\"runs/truck-agentic/top_down.png\""),
            std::string::npos);
  EXPECT_NE(html_.find("src=\"../p2p_test_report_shard/runs/a%231-baseline/top_down.png\""),
            std::string::npos);
  EXPECT_NE(html_.find("<img src=\"pass_rate.png\""), std::string::npos);
  std::smatch match;
  EXPECT_FALSE(std::regex_search(html_, match, std::regex("(src|href)=\"(/|[a-z]+:)")))
      << match.str();
}

TEST_F(ReportHtml, SaysWhatARunFolderLacks) {
  const RunFolder missing = readRunFolder((dir_ / "runs" / "gone").string(), dir_.string());
  ASSERT_EQ(missing.problems.size(), 1u);
  EXPECT_NE(missing.problems[0].find("runs/gone is missing"), std::string::npos);
  EXPECT_NE(html_.find("<p class=\"problem\">no timeline.txt in the run folder</p>"),
            std::string::npos);
  write(dir_ / "runs" / "bad" / "report.json", "{not json");
  const RunFolder bad = readRunFolder((dir_ / "runs" / "bad").string(), dir_.string());
  ASSERT_EQ(bad.problems.size(), 3u);
  EXPECT_NE(bad.problems[2].find("report.json is not JSON"), std::string::npos) << bad.problems[2];
}

TEST_F(ReportHtml, IsWrittenWithTheSuitesOutputs) {
  const auto written = writeSuiteOutputs(records_, dir_.string());
  ASSERT_TRUE(written.ok()) << written.error();
  std::ifstream in(dir_ / "report.html");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, html_);
}

}  // namespace
}  // namespace p2p::eval
