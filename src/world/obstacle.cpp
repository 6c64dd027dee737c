#include "prompts_to_pavement/world/obstacle.hpp"

#include <algorithm>
#include <cmath>

#include "prompts_to_pavement/geometry/vec2.hpp"

namespace p2p::world {

namespace {

struct TypeName {
  ObstacleType type;
  const char* name;
};

constexpr TypeName kTypeNames[] = {
    {ObstacleType::fire_truck, "fire_truck"},
    {ObstacleType::car, "car"},
    {ObstacleType::truck, "truck"},
    {ObstacleType::bus, "bus"},
    {ObstacleType::pedestrian, "pedestrian"},
    {ObstacleType::cyclist, "cyclist"},
    {ObstacleType::cone, "cone"},
    {ObstacleType::barrier, "barrier"},
};

}  // namespace

const char* toString(ObstacleType type) {
  for (const TypeName& entry : kTypeNames) {
    if (entry.type == type) return entry.name;
  }
  return "unknown";
}

std::optional<ObstacleType> parseObstacleType(const std::string& text) {
  for (const TypeName& entry : kTypeNames) {
    if (text == entry.name) return entry.type;
  }
  return std::nullopt;
}

const std::vector<ObstacleType>& allObstacleTypes() {
  static const std::vector<ObstacleType> types = [] {
    std::vector<ObstacleType> all;
    for (const TypeName& entry : kTypeNames) all.push_back(entry.type);
    return all;
  }();
  return types;
}

geometry::Pose2D Obstacle::poseAt(double t) const {
  if (path.size() >= 2) {
    const auto after =
        std::upper_bound(path.begin(), path.end(), t,
                         [](double time, const TimedWaypoint& w) { return time < w.t; });
    // Segment [from, to] in use; before the start and after the end the nearest one.
    const std::size_t to_index =
        std::clamp<std::size_t>(static_cast<std::size_t>(after - path.begin()), 1, path.size() - 1);
    const TimedWaypoint& from = path[to_index - 1];
    const TimedWaypoint& to = path[to_index];
    const double fraction = std::clamp((t - from.t) / (to.t - from.t), 0.0, 1.0);
    const double yaw =
        (to.x == from.x && to.y == from.y) ? pose.yaw : std::atan2(to.y - from.y, to.x - from.x);
    return {from.x + fraction * (to.x - from.x), from.y + fraction * (to.y - from.y), yaw};
  }
  if (path.size() == 1) return {path.front().x, path.front().y, pose.yaw};
  return geometry::offsetPose(pose, speed * t);
}

geometry::OrientedBox Obstacle::footprintAt(double t) const {
  const geometry::Pose2D now = poseAt(t);
  return {geometry::Vec2(now.x, now.y), now.yaw, length, width};
}

}  // namespace p2p::world
