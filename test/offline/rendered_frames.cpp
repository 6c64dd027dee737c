#include "rendered_frames.hpp"

#include <stdexcept>

#include "prompts_to_pavement/sim/renderer.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::offline::testing {

cv::Mat renderScenarioFrame(const std::string& scenario_name, double distance_m, int width,
                            int height) {
  return renderScenarioFileFrame(
      std::string(P2P_SOURCE_DIR) + "/config/scenarios/" + scenario_name + ".yaml", distance_m,
      width, height);
}

cv::Mat renderScenarioFileFrame(const std::string& path, double distance_m, int width, int height) {
  const auto scenario = world::loadScenario(path);
  if (!scenario.ok()) throw std::runtime_error(scenario.error());
  const world::Road& road = scenario->road;
  const auto ego_lane = road.laneAt({scenario->ego.x, scenario->ego.y});
  if (!ego_lane) throw std::runtime_error(path + ": ego start is not on a lane");
  const auto camera = sim::CameraModel::withResolution(width, height);
  double camera_station =
      road.locate({scenario->ego.x, scenario->ego.y}).station_m + camera.mount().forward_m;
  if (!scenario->obstacles.empty()) {
    const world::Obstacle& target = scenario->obstacles.front();
    camera_station =
        road.locate({target.pose.x, target.pose.y}).station_m - 0.5 * target.length - distance_m;
  }
  const auto vehicle_pose =
      road.lanePoseAt(*ego_lane->lane, camera_station - camera.mount().forward_m);
  return sim::CameraRenderer(camera).render(road, scenario->obstacles, 0.0, vehicle_pose);
}

}  // namespace p2p::offline::testing
