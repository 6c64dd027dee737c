#pragma once

#include <optional>
#include <string>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::world {

/// Why a car driving `our_direction` may not take `goal`, or nullopt. The goal must lie on
/// the road (a lane or a shoulder), in a lane of our direction or on the shoulder beside
/// one, and face along it. Both stacks apply it: the navigator to each goal it is sent, the
/// headless runner to a scenario's goal.
std::optional<std::string> goalRefusal(const geometry::Pose2D& goal, const Road& road,
                                       LaneDirection our_direction);

}  // namespace p2p::world
