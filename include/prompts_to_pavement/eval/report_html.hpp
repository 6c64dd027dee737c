#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/runner/run_record.hpp"

namespace p2p::eval {

/// What report.html shows of one run, read from its run folder.
struct RunFolder {
  /// top_down.png as the report links it: relative to the report's folder, URL-encoded;
  /// empty when the folder has none.
  std::string top_down;
  std::string timeline;       ///< timeline.txt
  std::string baseline_tree;  ///< baseline_tree.xml
  /// patched_tree_<k>.xml for k = 1, 2, ...: the tree with each patch as it was swapped in.
  std::vector<std::string> patched_trees;
  /// report.json: one object per pipeline run (its `verification` section among them).
  nlohmann::json pipeline_runs = nlohmann::json::array();
  /// What the folder lacks or holds unreadable, one sentence each.
  std::vector<std::string> problems;
};

/// Reads the run folder `run_dir` for a report written into `report_dir`.
RunFolder readRunFolder(const std::string& run_dir, const std::string& report_dir);

/// report.html: one page that needs nothing but the files beside it (images by relative
/// paths, CSS and script inline, no network). The summary's tables (summarySections), the
/// plots, and one row per run, filterable by family, mode, outcome and pass: its top-down
/// view, verdict, scores, timeline, the trees before and after each patch (the lines the patch
/// changed marked) and each verification's copies. Every text from the runs is escaped.
std::string reportHtml(const std::vector<runner::RunRecord>& records,
                       const std::string& report_dir);

/// `text` with & < > " ' replaced by their character references, for element content and
/// quoted attribute values alike.
std::string escapeHtml(std::string_view text);

}  // namespace p2p::eval
