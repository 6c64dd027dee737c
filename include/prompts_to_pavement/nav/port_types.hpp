#pragma once

#include <string_view>
#include <utility>

#include "prompts_to_pavement/bt/convert.hpp"
#include "prompts_to_pavement/planning/lane_policy.hpp"
#include "prompts_to_pavement/planning/path.hpp"

/// Port types of the navigation leaves, as the behavior-tree engine sees them. Include this
/// header wherever such ports are declared or read, so every translation unit agrees on the
/// conversions.

namespace p2p::bt {

template <>
struct EnumTraits<planning::LanePolicy> {
  static constexpr std::pair<std::string_view, planning::LanePolicy> values[] = {
      {"keep_lane", planning::LanePolicy::keep_lane},
      {"allow_oncoming", planning::LanePolicy::allow_oncoming},
      {"allow_shoulder", planning::LanePolicy::allow_shoulder},
  };
};

template <>
inline std::string typeName<planning::LanePolicy>() {
  return "LanePolicy";
}

template <>
inline std::string typeName<planning::Path>() {
  return "Path";
}

}  // namespace p2p::bt
