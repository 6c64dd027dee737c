#include "scene_builder.hpp"

#include <iomanip>
#include <sstream>

namespace p2p::eval::scenes {

Size typicalSize(ObstacleType type, Random& random) {
  switch (type) {
    case ObstacleType::fire_truck:
      return {random.uniform(8.0, 11.0), random.uniform(2.4, 2.6), random.uniform(3.0, 3.6)};
    case ObstacleType::truck:
      return {random.uniform(7.0, 12.0), random.uniform(2.3, 2.6), random.uniform(3.0, 4.0)};
    case ObstacleType::bus:
      return {random.uniform(10.0, 13.0), random.uniform(2.5, 2.6), random.uniform(3.0, 3.4)};
    case ObstacleType::car:
      return {random.uniform(4.0, 5.0), random.uniform(1.7, 1.9), random.uniform(1.4, 1.6)};
    case ObstacleType::pedestrian:
      return {0.5, 0.6, random.uniform(1.6, 1.9)};
    case ObstacleType::cyclist:
      return {1.8, 0.7, 1.7};
    case ObstacleType::cone:
      return {0.4, 0.4, 0.7};
    case ObstacleType::barrier:
      return {random.uniform(1.5, 3.0), 0.5, 1.0};
  }
  return {1.0, 1.0, 1.0};
}

/// A road whose centerline runs straight, then through `bends` (each an arc of the given
/// signed angle), then straight again, sampled every 2 m along the arcs.
geometry::Polyline bendingCenterline(double length, double bend_start,
                                     const std::vector<double>& bends, double radius) {
  std::vector<Vec2> points = {{0.0, 0.0}};
  Vec2 at(0.0, 0.0);
  double heading = 0.0;
  const auto straight = [&](double distance) {
    at += distance * Vec2(std::cos(heading), std::sin(heading));
    points.push_back(at);
  };
  straight(bend_start);
  double used = bend_start;
  for (const double angle : bends) {
    const double arc = radius * std::abs(angle);
    const int steps = std::max(2, static_cast<int>(std::ceil(arc / 2.0)));
    for (int i = 0; i < steps; ++i) {
      const double mid = heading + 0.5 * angle / steps;
      at += (arc / steps) * Vec2(std::cos(mid), std::sin(mid));
      heading += angle / steps;
      points.push_back(at);
    }
    used += arc;
  }
  straight(std::max(20.0, length - used));
  return geometry::Polyline(std::move(points));
}

world::Road twoLaneRoad(const geometry::Polyline& centerline, double lane_width, double shoulder) {
  return world::Road(centerline,
                     {{"ego", -0.5 * lane_width, lane_width, world::LaneDirection::forward},
                      {"oncoming", 0.5 * lane_width, lane_width, world::LaneDirection::backward}},
                     shoulder);
}

geometry::Polyline straight(double length) {
  return geometry::Polyline({{0.0, 0.0}, {length, 0.0}});
}

const std::vector<ObstacleType> kBlockers = {ObstacleType::fire_truck, ObstacleType::truck,
                                             ObstacleType::bus, ObstacleType::car};

std::string describe(const SceneBuilder& scene, const std::string& what) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << what << "; " << scene.road().lanes().size()
      << " lanes, " << scene.road().length() << " m of road.";
  return out.str();
}

}  // namespace p2p::eval::scenes
