// p2p_render_frame <scenario.yaml> <distance_m> <out.png> [width height]
// Renders the front-camera frame of a car in the ego lane whose camera is `distance_m`
// behind the rear of the scenario's first fire truck (or first obstacle), at t = 0.

#include <cstdlib>
#include <iostream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "prompts_to_pavement/sim/camera.hpp"
#include "prompts_to_pavement/sim/renderer.hpp"
#include "prompts_to_pavement/world/scenario.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace {

int usage() {
  std::cerr << "usage: p2p_render_frame <scenario.yaml> <distance_m> <out.png> [width height]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace p2p;
  if (argc != 4 && argc != 6) return usage();
  const auto scenario = world::loadScenario(argv[1]);
  if (!scenario.ok()) {
    std::cerr << scenario.error() << "\n";
    return 1;
  }
  const double distance_m = std::atof(argv[2]);
  const int width = argc == 6 ? std::atoi(argv[4]) : 640;
  const int height = argc == 6 ? std::atoi(argv[5]) : 360;
  if (distance_m <= 0.0 || width < 16 || height < 16 || width > 1920 || height > 1080) {
    return usage();
  }
  const auto& obstacles = scenario->obstacles;
  if (obstacles.empty()) {
    std::cerr << argv[1] << ": the scenario has no obstacle to measure the distance to\n";
    return 1;
  }
  const world::Obstacle* target = &obstacles.front();
  for (const world::Obstacle& obstacle : obstacles) {
    if (obstacle.type == world::ObstacleType::fire_truck) {
      target = &obstacle;
      break;
    }
  }
  const world::Road& road = scenario->road;
  const auto ego_lane = road.laneAt({scenario->ego.x, scenario->ego.y});
  if (!ego_lane) {
    std::cerr << argv[1] << ": the ego start is not on a lane\n";
    return 1;
  }
  const sim::CameraModel camera = sim::CameraModel::withResolution(width, height);
  const double target_rear_station =
      road.locate({target->pose.x, target->pose.y}).station_m - 0.5 * target->length;
  const geometry::Pose2D vehicle_pose =
      road.lanePoseAt(*ego_lane->lane, target_rear_station - distance_m - camera.mount().forward_m);
  const cv::Mat frame = sim::CameraRenderer(camera).render(road, obstacles, 0.0, vehicle_pose);
  if (!cv::imwrite(argv[3], frame)) {
    std::cerr << argv[3] << ": cannot write the image\n";
    return 1;
  }
  return 0;
}
