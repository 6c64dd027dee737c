#include "prompts_to_pavement/planning/lane_policy.hpp"

namespace p2p::planning {

std::string_view toString(LanePolicy policy) {
  switch (policy) {
    case LanePolicy::keep_lane:
      return "keep_lane";
    case LanePolicy::allow_oncoming:
      return "allow_oncoming";
    case LanePolicy::allow_shoulder:
      return "allow_shoulder";
  }
  return "keep_lane";
}

std::optional<LanePolicy> parseLanePolicy(std::string_view text) {
  for (LanePolicy policy :
       {LanePolicy::keep_lane, LanePolicy::allow_oncoming, LanePolicy::allow_shoulder}) {
    if (text == toString(policy)) return policy;
  }
  return std::nullopt;
}

}  // namespace p2p::planning
