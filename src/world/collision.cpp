#include "prompts_to_pavement/world/collision.hpp"

namespace p2p::world {

std::vector<Collision> findCollisions(const geometry::OrientedBox& car,
                                      const std::vector<Obstacle>& obstacles, const Road& road,
                                      double t) {
  std::vector<Collision> collisions;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (geometry::overlaps(car, obstacles[i].footprintAt(t))) {
      collisions.push_back({Collision::Kind::obstacle, i});
    }
  }
  if (!road.containsBox(car)) collisions.push_back({Collision::Kind::road_edge, 0});
  return collisions;
}

bool collidesWithObstacle(const geometry::OrientedBox& car, const std::vector<Obstacle>& obstacles,
                          double t) {
  for (const Obstacle& obstacle : obstacles) {
    if (geometry::overlaps(car, obstacle.footprintAt(t))) return true;
  }
  return false;
}

}  // namespace p2p::world
