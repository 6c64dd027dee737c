#include "prompts_to_pavement/eval/report_html.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "prompts_to_pavement/eval/scores.hpp"
#include "prompts_to_pavement/eval/summary.hpp"

namespace p2p::eval {
namespace {

namespace fs = std::filesystem;
using runner::RunRecord;

/// The file's bytes, or nothing when it cannot be opened.
std::optional<std::string> readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

/// A relative path as a URL path: every byte but the unreserved ones and '/' as %XX, so
/// that a name with '#', '?', '%' or a space still names the file.
std::string urlPath(const fs::path& path) {
  std::string url;
  for (const unsigned char c : path.generic_string()) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      url += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof(hex), "%%%02X", c);
      url += hex;
    }
  }
  return url;
}

/// Escaped text with `backtick` spans as <code>, as summary.md writes names.
std::string inlineText(const std::string& text) {
  std::string html;
  bool in_code = false;
  std::size_t from = 0;
  for (std::size_t at = text.find('`'); at != std::string::npos; at = text.find('`', from)) {
    html += escapeHtml(std::string_view(text).substr(from, at - from));
    html += in_code ? "</code>" : "<code>";
    in_code = !in_code;
    from = at + 1;
  }
  html += escapeHtml(std::string_view(text).substr(from));
  if (in_code) html += "</code>";
  return html;
}

void writeSection(std::ostream& out, const SummarySection& section) {
  out << "<section class=\"summary\" id=\"" << escapeHtml(section.id) << "\">\n";
  if (!section.title.empty()) {
    out << "<h" << section.level << '>' << escapeHtml(section.title) << "</h" << section.level
        << ">\n";
  }
  if (!section.intro.empty()) out << "<p>" << inlineText(section.intro) << "</p>\n";
  if (!section.header.empty()) {
    out << "<table class=\"summary\" id=\"table-" << escapeHtml(section.id) << "\">\n<tr>";
    for (const auto& column : section.header) out << "<th>" << escapeHtml(column) << "</th>";
    out << "</tr>\n";
    for (std::size_t r = 0; r < section.rows.size(); ++r) {
      const bool total = section.total_row && r + 1 == section.rows.size();
      out << (total ? "<tr class=\"total\">" : "<tr>");
      for (const auto& cell : section.rows[r]) out << "<td>" << escapeHtml(cell) << "</td>";
      out << "</tr>\n";
    }
    out << "</table>\n";
  }
  if (section.items.empty() && !section.if_no_items.empty()) {
    out << "<p>" << escapeHtml(section.if_no_items) << "</p>\n";
  }
  if (!section.items.empty()) {
    out << "<ul>\n";
    for (const auto& item : section.items) out << "<li>" << escapeHtml(item) << "</li>\n";
    out << "</ul>\n";
  }
  if (!section.outro.empty()) out << "<p>" << inlineText(section.outro) << "</p>\n";
  out << "</section>\n";
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Which lines of `before` and of `after` are outside their longest common subsequence:
/// the lines a patch removed and those it added.
std::pair<std::vector<bool>, std::vector<bool>> changedLines(
    const std::vector<std::string>& before, const std::vector<std::string>& after) {
  const std::size_t n = before.size();
  const std::size_t m = after.size();
  std::vector<std::vector<int>> common(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t j = m; j-- > 0;) {
      common[i][j] = before[i] == after[j] ? common[i + 1][j + 1] + 1
                                           : std::max(common[i + 1][j], common[i][j + 1]);
    }
  }
  std::vector<bool> removed(n, true);
  std::vector<bool> added(m, true);
  for (std::size_t i = 0, j = 0; i < n && j < m;) {
    if (before[i] == after[j]) {
      removed[i++] = false;
      added[j++] = false;
    } else if (common[i + 1][j] >= common[i][j + 1]) {
      ++i;
    } else {
      ++j;
    }
  }
  return {removed, added};
}

void writeTreeLines(std::ostream& out, const std::vector<std::string>& lines,
                    const std::vector<bool>& marked, const char* mark_class) {
  out << "<pre class=\"tree\">";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (marked[i]) {
      out << "<span class=\"" << mark_class << "\">" << escapeHtml(lines[i]) << "</span>\n";
    } else {
      out << escapeHtml(lines[i]) << '\n';
    }
  }
  out << "</pre>\n";
}

void writeTrees(std::ostream& out, const RunFolder& folder) {
  if (folder.baseline_tree.empty()) return;
  const std::vector<std::string> before = splitLines(folder.baseline_tree);
  if (folder.patched_trees.empty()) {
    out << "<details><summary>tree (no patch was swapped in)</summary>\n";
    writeTreeLines(out, before, std::vector<bool>(before.size(), false), "");
    out << "</details>\n";
    return;
  }
  for (std::size_t k = 0; k < folder.patched_trees.size(); ++k) {
    const std::vector<std::string> after = splitLines(folder.patched_trees[k]);
    const auto [removed, added] = changedLines(before, after);
    out << "<details class=\"trees\"><summary>trees before and after patch " << k + 1
        << "</summary>\n<div class=\"side\"><div><h4>baseline_tree.xml</h4>\n";
    writeTreeLines(out, before, removed, "removed");
    out << "</div><div><h4>patched_tree_" << k + 1 << ".xml</h4>\n";
    writeTreeLines(out, after, added, "added");
    out << "</div></div>\n</details>\n";
  }
}

/// A JSON value as table text: strings as they are, numbers to 2 decimals, the rest dumped.
std::string cellText(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) return fixed(value.get<double>(), 2);
  if (value.is_null()) return "";
  return value.dump();
}

void writeVerification(std::ostream& out, const nlohmann::json& pipeline_run, std::size_t k) {
  const std::string outcome = cellText(pipeline_run.value("outcome", nlohmann::json()));
  const auto verification = pipeline_run.find("verification");
  if (verification == pipeline_run.end() || !verification->is_object()) {
    out << "<p>pipeline run " << k << ": " << escapeHtml(outcome);
    const std::string reason = cellText(pipeline_run.value("reason", nlohmann::json()));
    if (!reason.empty()) out << " (" << escapeHtml(reason) << ')';
    out << "; no verification</p>\n";
    return;
  }
  const auto field = [&](const char* name) {
    return cellText(verification->value(name, nlohmann::json()));
  };
  const nlohmann::json outcomes = verification->value("outcomes", nlohmann::json::array());
  out << "<details class=\"verification\"><summary>pipeline run " << k << ": "
      << escapeHtml(outcome) << ", verification " << escapeHtml(field("decision")) << ", "
      << escapeHtml(field("passed")) << " of " << escapeHtml(field("rolled_out"))
      << " copies rolled out passed (" << escapeHtml(field("copies")) << " copies, seed "
      << escapeHtml(field("seed")) << ")";
  if (!field("chosen").empty()) out << ", chosen " << escapeHtml(field("chosen"));
  out << "</summary>\n";
  const nlohmann::json findings = verification->value("findings", nlohmann::json::array());
  if (findings.is_array() && !findings.empty()) {
    out << "<ul class=\"findings\">\n";
    for (const auto& finding : findings)
      out << "<li>" << escapeHtml(cellText(finding)) << "</li>\n";
    out << "</ul>\n";
  }
  static const char* const kColumns[] = {
      "index",           "seed",       "outcome",          "passed",         "leaf",
      "min_clearance_m", "end_time_s", "reaction_delay_s", "screen_outcome", "finding"};
  out << "<table class=\"copies\">\n<tr>";
  for (const char* column : kColumns) out << "<th>" << column << "</th>";
  out << "</tr>\n";
  if (outcomes.is_array()) {
    for (const auto& copy : outcomes) {
      const bool passed = copy.is_object() && copy.value("passed", false);
      out << (passed ? "<tr class=\"pass\">" : "<tr class=\"fail\">");
      for (const char* column : kColumns) {
        const std::string cell =
            copy.is_object() ? cellText(copy.value(column, nlohmann::json())) : "";
        out << "<td>" << escapeHtml(cell) << "</td>";
      }
      out << "</tr>\n";
    }
  }
  out << "</table>\n";
  const nlohmann::json search = verification->value("search", nlohmann::json::array());
  if (search.is_array() && !search.empty()) {
    out << "<p>search of the numeric ports:</p>\n<ul class=\"search\">\n";
    for (const auto& step : search) out << "<li>" << escapeHtml(step.dump()) << "</li>\n";
    out << "</ul>\n";
  }
  out << "</details>\n";
}

std::string passWord(const RunRecord& record) {
  return record.pass ? "pass" : "fail";
}

void writeRun(std::ostream& out, const RunRecord& record, const RunFolder& folder) {
  const std::string family = familyOf(record);
  const DrivingScore score = drivingScore(record);
  out << "<tr class=\"run " << passWord(record) << "\" data-family=\"" << escapeHtml(family)
      << "\" data-mode=\"" << escapeHtml(record.mode) << "\" data-outcome=\""
      << escapeHtml(record.outcome) << "\" data-pass=\"" << passWord(record) << "\">\n<td><b>"
      << escapeHtml(record.scenario) << "</b><br>" << escapeHtml(family) << " · "
      << escapeHtml(record.mode) << "<br><span class=\"badge " << passWord(record) << "\">"
      << (record.pass ? "PASS" : "FAIL") << "</span> " << escapeHtml(record.outcome)
      << " (expected " << escapeHtml(record.expected) << ")</td>\n<td>";
  if (!folder.top_down.empty()) {
    out << "<a href=\"" << escapeHtml(folder.top_down) << "\"><img class=\"top-down\" src=\""
        << escapeHtml(folder.top_down) << "\" loading=\"lazy\" alt=\"top-down view of "
        << escapeHtml(record.scenario) << "\"></a>\n";
  }
  out << "<p class=\"verdict\">" << escapeHtml(record.verdict) << "</p>\n<p class=\"numbers\">sim "
      << fixed(record.sim_time_s, 1) << " s · DS " << fixed(score.driving_score, 3) << " · RC "
      << fixed(score.route_completion, 3) << " · IS " << fixed(score.infraction_score, 3)
      << " · collisions " << record.collisionCount() << " · against traffic "
      << fixed(record.wrong_way_m, 1) << " m · pipeline runs " << record.pipeline_runs
      << " · swaps " << record.swaps;
  if (!record.operator_cause.empty()) {
    out << " · operator (" << escapeHtml(record.operator_cause) << ')';
  }
  out << "</p>\n";
  for (const auto& problem : folder.problems) {
    out << "<p class=\"problem\">" << escapeHtml(problem) << "</p>\n";
  }
  if (!folder.timeline.empty()) {
    out << "<details><summary>timeline</summary>\n<pre class=\"timeline\">"
        << escapeHtml(folder.timeline) << "</pre>\n</details>\n";
  }
  writeTrees(out, folder);
  if (folder.pipeline_runs.is_array()) {
    for (std::size_t k = 0; k < folder.pipeline_runs.size(); ++k) {
      if (folder.pipeline_runs[k].is_object())
        writeVerification(out, folder.pipeline_runs[k], k + 1);
    }
  }
  out << "</td>\n</tr>\n";
}

/// A <select> of every value one data attribute takes, "all" first.
void writeFilter(std::ostream& out, const std::string& attribute, const std::string& label,
                 const std::set<std::string>& values) {
  out << "<label>" << label << " <select id=\"filter-" << attribute << "\" data-attribute=\""
      << attribute << "\">\n<option value=\"\">all</option>\n";
  for (const auto& value : values) {
    out << "<option value=\"" << escapeHtml(value) << "\">" << escapeHtml(value) << "</option>\n";
  }
  out << "</select></label>\n";
}

const char* const kStyle = R"css(
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1600px; }
h1 { margin-bottom: 0.2em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
table.summary td:not(:first-child) { text-align: right; }
#table-infractions td { text-align: left !important; }
tr.total td { font-weight: bold; }
code { background: #f3f3f3; padding: 0 3px; }
.plots img { max-width: 49%; vertical-align: top; border: 1px solid #ddd; }
.filters { position: sticky; top: 0; background: #fff; padding: 0.5em 0; border-bottom: 1px solid #ccc; }
.filters label { margin-right: 1.2em; }
table.runs { width: 100%; table-layout: fixed; }
table.runs > tbody > tr > td { overflow-wrap: anywhere; }
table.runs col.run { width: 230px; }
table.copies td { overflow-wrap: normal; }
img.top-down { width: 720px; max-width: 100%; height: auto; border: 1px solid #ddd; }
.badge { font-weight: bold; padding: 0 5px; border-radius: 3px; color: #fff; }
.badge.pass { background: #2a8a2a; }
.badge.fail { background: #c03030; }
tr.run.fail > td:first-child { border-left: 4px solid #c03030; }
.verdict { margin: 0 0 0.3em; }
.numbers { margin: 0 0 0.3em; color: #555; font-size: 90%; }
.problem { color: #a05000; margin: 0.2em 0; }
pre { background: #fafafa; border: 1px solid #e4e4e4; padding: 4px; font-size: 12px; overflow-x: auto; margin: 0.2em 0; }
.side { display: flex; gap: 8px; }
.side > div { flex: 1; min-width: 0; }
pre.timeline { white-space: pre-wrap; }
h4 { margin: 0.3em 0 0; font-size: 90%; }
.added { background: #d4f5d4; display: inline-block; width: 100%; }
.removed { background: #f8d4d4; display: inline-block; width: 100%; }
table.copies { font-size: 12px; }
table.copies tr.fail td { background: #fbeaea; }
details { margin: 0.2em 0; }
summary { cursor: pointer; }
)css";

const char* const kScript = R"js(
function applyFilters() {
  const selects = Array.from(document.querySelectorAll('.filters select'));
  let shown = 0;
  for (const row of document.querySelectorAll('tr.run')) {
    const visible = selects.every(s => s.value === '' || row.dataset[s.dataset.attribute] === s.value);
    row.hidden = !visible;
    if (visible) ++shown;
  }
  document.getElementById('shown').textContent = shown;
}
for (const select of document.querySelectorAll('.filters select')) {
  select.addEventListener('change', applyFilters);
}
applyFilters();
)js";

}  // namespace

std::string escapeHtml(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&#39;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

RunFolder readRunFolder(const std::string& run_dir, const std::string& report_dir) {
  RunFolder folder;
  if (run_dir.empty()) {
    folder.problems.push_back("no run folder");
    return folder;
  }
  const fs::path dir = fs::absolute(run_dir).lexically_normal();
  if (!fs::is_directory(dir)) {
    folder.problems.push_back("the run folder " + run_dir + " is missing");
    return folder;
  }
  if (fs::exists(dir / "top_down.png")) {
    folder.top_down = urlPath(
        (dir / "top_down.png").lexically_relative(fs::absolute(report_dir).lexically_normal()));
  } else {
    folder.problems.push_back("no top_down.png in the run folder");
  }
  const auto timeline = readText(dir / "timeline.txt");
  if (timeline) {
    folder.timeline = *timeline;
  } else {
    folder.problems.push_back("no timeline.txt in the run folder");
  }
  folder.baseline_tree = readText(dir / "baseline_tree.xml").value_or("");
  for (int k = 1;; ++k) {
    const auto patched = readText(dir / ("patched_tree_" + std::to_string(k) + ".xml"));
    if (!patched) break;
    folder.patched_trees.push_back(*patched);
  }
  if (const auto report = readText(dir / "report.json")) {
    try {
      folder.pipeline_runs = nlohmann::json::parse(*report);
      if (!folder.pipeline_runs.is_array()) {
        folder.problems.push_back("report.json is not a list of pipeline runs");
        folder.pipeline_runs = nlohmann::json::array();
      }
    } catch (const nlohmann::json::exception& error) {
      folder.problems.push_back(std::string("report.json is not JSON: ") + error.what());
    }
  }
  return folder;
}

std::string reportHtml(const std::vector<RunRecord>& records, const std::string& report_dir) {
  const SuiteSummary summary = summarize(records);
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<title>p2p_eval report</title>\n<style>"
      << kStyle << "</style>\n</head>\n<body>\n<h1>p2p_eval report</h1>\n<p>"
      << escapeHtml(summaryHeadline(summary)) << "</p>\n"
      << "<div class=\"plots\"><img src=\"pass_rate.png\" alt=\"pass rate per family\"> "
         "<img src=\"agent_costs.png\" alt=\"generation time and tokens per agent\"></div>\n";
  for (const SummarySection& section : summarySections(summary)) writeSection(out, section);

  std::set<std::string> families, modes, outcomes;
  for (const RunRecord& record : records) {
    families.insert(familyOf(record));
    modes.insert(record.mode);
    outcomes.insert(record.outcome);
  }
  out << "<h2 id=\"runs\">Runs</h2>\n<div class=\"filters\">\n";
  writeFilter(out, "family", "family", families);
  writeFilter(out, "mode", "mode", modes);
  writeFilter(out, "outcome", "outcome", outcomes);
  writeFilter(out, "pass", "result", {"pass", "fail"});
  out << "<span><span id=\"shown\">" << records.size() << "</span> of " << records.size()
      << " runs shown</span>\n</div>\n<table class=\"runs\">\n<colgroup><col "
         "class=\"run\"><col></colgroup>\n<tbody>\n";
  for (const RunRecord& record : records) {
    writeRun(out, record, readRunFolder(record.run_dir, report_dir));
  }
  out << "</tbody>\n</table>\n<script>" << kScript << "</script>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace p2p::eval
