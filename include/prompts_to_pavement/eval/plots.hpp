#pragma once

#include <opencv2/core.hpp>

#include "prompts_to_pavement/eval/summary.hpp"

namespace p2p::eval {

/// Horizontal bars of the pass rate per family and over all, one bar per mode, the legend
/// above them (BGR image).
cv::Mat plotPassRates(const SuiteSummary& summary);
/// Generation time and tokens per agent: mean bars with a p95 tick (BGR image).
cv::Mat plotAgentCosts(const SuiteSummary& summary);

}  // namespace p2p::eval
