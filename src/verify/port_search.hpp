#pragma once

#include <string>
#include <vector>

#include "prompts_to_pavement/verify/verifier.hpp"

namespace p2p::verify::detail {

/// The values the search tries for `port`, in order: 1.5, 2, 3 and 0.5 times a positive
/// value, else a quarter and half of its range (none for a NaN); clamped to the range,
/// rounded to tenths, without the value itself and without repeats.
std::vector<double> candidateValues(const TunablePort& port);

/// A setting as the search reports it: "PassObstacle.return_gap 20 -> 40".
std::string settingText(const TunablePort& port, double value);

}  // namespace p2p::verify::detail
