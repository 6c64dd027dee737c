#pragma once

#include <string>

#include "prompts_to_pavement/geometry/vec2.hpp"

namespace p2p::verify::detail {

/// Numbers as the verifier writes them in findings, the timeline and patches.
/// `value` with one decimal: "7.4".
std::string fixed1(double value);
/// A point with one decimal per coordinate: "(71.2, 1.6)".
std::string place(const geometry::Vec2& point);
/// A port's value rounded to hundredths, up to 4 significant digits: "12.5".
std::string portValueText(double value);

}  // namespace p2p::verify::detail
