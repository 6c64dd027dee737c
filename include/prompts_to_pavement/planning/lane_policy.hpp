#pragma once

#include <optional>
#include <string_view>

namespace p2p::planning {

/// Which parts of the road the costmap treats as drivable. Off-road cells are always lethal.
enum class LanePolicy {
  keep_lane,       ///< only lanes whose direction matches ours
  allow_oncoming,  ///< our lanes and the oncoming lanes (overtaking)
  allow_shoulder,  ///< our lanes and the shoulder (pulling over)
};

std::string_view toString(LanePolicy policy);

/// Parses "keep_lane", "allow_oncoming" or "allow_shoulder"; nullopt for anything else.
std::optional<LanePolicy> parseLanePolicy(std::string_view text);

}  // namespace p2p::planning
