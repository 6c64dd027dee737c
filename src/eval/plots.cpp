#include "prompts_to_pavement/eval/plots.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace p2p::eval {
namespace {

const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(215, 215, 215);
const cv::Scalar kModeColors[] = {cv::Scalar(200, 130, 40), cv::Scalar(60, 170, 60),
                                  cv::Scalar(60, 90, 220)};

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale = 0.45) {
  cv::putText(image, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

std::string formatValue(double value) {
  char out[32];
  std::snprintf(out, sizeof(out), value >= 100.0 ? "%.0f" : value >= 10.0 ? "%.1f" : "%.2f", value);
  return out;
}

/// One bar chart in `area`: groups of bars (one per series) with labels under each group;
/// `ticks` (same shape as values, may be empty) draws a whisker per bar.
void barChart(cv::Mat& image, const cv::Rect& area, const std::string& title,
              const std::vector<std::string>& groups, const std::vector<std::string>& series,
              const std::vector<std::vector<double>>& values,
              const std::vector<std::vector<double>>& ticks, double max_value, bool percent) {
  text(image, title, {area.x, area.y + 16}, 0.55);
  const int top = area.y + 30;
  const int bottom = area.y + area.height - 40;
  const int left = area.x + 45;
  const int right = area.x + area.width - 10;
  if (max_value <= 0.0) max_value = 1.0;
  for (int i = 0; i <= 4; ++i) {
    const int y = bottom - (bottom - top) * i / 4;
    cv::line(image, {left, y}, {right, y}, kGrid, 1);
    const double value = max_value * i / 4.0;
    text(image, percent ? std::to_string(static_cast<int>(value * 100)) + "%" : formatValue(value),
         {area.x, y + 4}, 0.35);
  }
  const int group_width = groups.empty() ? 1 : (right - left) / static_cast<int>(groups.size());
  const int bar_width =
      std::max(4, (group_width - 12) / std::max<int>(1, static_cast<int>(series.size())));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const int x0 = left + static_cast<int>(g) * group_width + 6;
    for (std::size_t s = 0; s < series.size(); ++s) {
      const double value = values[s][g];
      const int height = static_cast<int>((bottom - top) * std::min(1.0, value / max_value));
      const cv::Rect bar(x0 + static_cast<int>(s) * bar_width, bottom - height, bar_width - 2,
                         std::max(height, 1));
      cv::rectangle(image, bar, kModeColors[s % 3], cv::FILLED);
      if (!ticks.empty()) {
        const int y =
            bottom - static_cast<int>((bottom - top) * std::min(1.0, ticks[s][g] / max_value));
        cv::line(image, {bar.x + bar.width / 2, bar.y}, {bar.x + bar.width / 2, y}, kInk, 1);
        cv::line(image, {bar.x + 2, y}, {bar.x + bar.width - 2, y}, kInk, 1);
      }
      text(image,
           percent ? std::to_string(static_cast<int>(value * 100 + 0.5)) : formatValue(value),
           {bar.x, bar.y - 3}, 0.33);
    }
    text(image, groups[g], {x0, bottom + 16}, 0.38);
  }
  for (std::size_t s = 0; s < series.size(); ++s) {
    const cv::Point at(left + static_cast<int>(s) * 150, area.y + area.height - 10);
    cv::rectangle(image, {at.x, at.y - 9, 10, 10}, kModeColors[s % 3], cv::FILLED);
    text(image, series[s], {at.x + 14, at.y});
  }
}

}  // namespace

cv::Mat plotPassRates(const SuiteSummary& summary) {
  // Horizontal bars, one row per family: names of any length and number stay on their own
  // line, and the legend has its own line above the bars.
  std::vector<std::string> rows = summary.families();
  rows.push_back("all");
  const std::vector<std::string> modes = modeOrder(summary);
  constexpr double kLabelScale = 0.45;
  constexpr int kBarHeight = 14;
  constexpr int kRowGap = 10;
  constexpr int kBarsWidth = 500;
  int label_width = 0;
  for (const auto& row : rows) {
    int baseline = 0;
    label_width =
        std::max(label_width,
                 cv::getTextSize(row, cv::FONT_HERSHEY_SIMPLEX, kLabelScale, 1, &baseline).width);
  }
  const int left = 10 + label_width + 12;
  const int top = 80;
  const int row_height = kBarHeight * std::max<int>(1, static_cast<int>(modes.size())) + kRowGap;
  const int width = std::max(640, left + kBarsWidth + 110);
  const int height = top + row_height * static_cast<int>(rows.size()) + 10;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(image, "pass rate per family", {10, 22}, 0.55);
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const cv::Point at(left + static_cast<int>(m) * 150, 48);
    cv::rectangle(image, {at.x, at.y - 9, 10, 10}, kModeColors[m % 3], cv::FILLED);
    text(image, modes[m], {at.x + 14, at.y});
  }
  const int bottom = height - 10;
  for (int i = 0; i <= 4; ++i) {
    const int x = left + kBarsWidth * i / 4;
    cv::line(image, {x, top - 6}, {x, bottom}, kGrid, 1);
    text(image, std::to_string(25 * i) + "%", {x - 12, top - 10}, 0.35);
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int y0 = top + static_cast<int>(r) * row_height;
    if (rows[r] == "all" && r + 1 == rows.size()) {
      cv::line(image, {10, y0 - kRowGap / 2}, {width - 10, y0 - kRowGap / 2}, kInk, 1);
    }
    const int bars = kBarHeight * static_cast<int>(modes.size());
    text(image, rows[r], {10, y0 + bars / 2 + 5}, kLabelScale);
    for (std::size_t m = 0; m < modes.size(); ++m) {
      const ModeSummary& mode = summary.modes.at(modes[m]);
      const auto found = mode.families.find(rows[r]);
      const bool is_total = r + 1 == rows.size();
      if (!is_total && found == mode.families.end()) continue;
      const PassRate rate = is_total ? mode.overall : found->second;
      const int y = y0 + static_cast<int>(m) * kBarHeight;
      const int length = static_cast<int>(kBarsWidth * rate.rate() + 0.5);
      cv::rectangle(image, cv::Rect(left, y, std::max(length, 1), kBarHeight - 2),
                    kModeColors[m % 3], cv::FILLED);
      text(image,
           std::to_string(static_cast<int>(100 * rate.rate() + 0.5)) + "% (" +
               std::to_string(rate.passed) + "/" + std::to_string(rate.total) + ")",
           {left + length + 4, y + kBarHeight - 4}, 0.35);
    }
  }
  return image;
}

cv::Mat plotAgentCosts(const SuiteSummary& summary) {
  const std::vector<std::string> agents = {"descriptor", "planner", "generator", "total"};
  std::vector<std::vector<double>> time_mean(1), time_p95(1), tokens_mean(1), tokens_p95(1);
  double max_time = 0.0;
  double max_tokens = 0.0;
  std::string token_source = "usage";
  for (const auto& agent : agents) {
    const auto found = summary.agents.find(agent);
    const AgentCost cost = found == summary.agents.end() ? AgentCost{} : found->second;
    time_mean[0].push_back(cost.time_s.mean);
    time_p95[0].push_back(cost.time_s.p95);
    tokens_mean[0].push_back(cost.tokens.mean);
    tokens_p95[0].push_back(cost.tokens.p95);
    max_time = std::max(max_time, cost.time_s.p95);
    max_tokens = std::max(max_tokens, cost.tokens.p95);
    if (cost.token_source == "estimated") token_source = "estimated";
  }
  cv::Mat image(360, 1000, CV_8UC3, cv::Scalar(255, 255, 255));
  const std::string scenes = " (" + std::to_string(summary.pipeline_scenes) + " scenes)";
  barChart(image, {10, 5, 480, 350}, "generation time per scene, s" + scenes, agents,
           {"mean (tick: p95)"}, time_mean, time_p95, max_time * 1.15, false);
  barChart(image, {510, 5, 480, 350}, "tokens per scene, " + token_source, agents,
           {"mean (tick: p95)"}, tokens_mean, tokens_p95, max_tokens * 1.15, false);
  return image;
}

}  // namespace p2p::eval
