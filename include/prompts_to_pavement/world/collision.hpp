#pragma once

#include <cstddef>
#include <vector>

#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/world/obstacle.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::world {

/// One ground-truth contact of the car's footprint.
struct Collision {
  enum class Kind { obstacle, road_edge };
  Kind kind = Kind::obstacle;
  std::size_t obstacle_index = 0;  ///< into the obstacle list; only for Kind::obstacle
};

/// Every obstacle whose footprint at time `t` overlaps `car`, plus a road_edge entry when
/// the car is not entirely between the road edges (shoulders count as road).
std::vector<Collision> findCollisions(const geometry::OrientedBox& car,
                                      const std::vector<Obstacle>& obstacles, const Road& road,
                                      double t);

/// True when `car` overlaps any obstacle at time `t` (the road edge is not considered).
bool collidesWithObstacle(const geometry::OrientedBox& car, const std::vector<Obstacle>& obstacles,
                          double t);

}  // namespace p2p::world
