#include "rendered_frames.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "prompts_to_pavement/sim/lidar.hpp"
#include "prompts_to_pavement/sim/renderer.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::offline::testing {

cv::Mat renderScenarioFrame(const std::string& scenario_name, double distance_m, int width,
                            int height) {
  return renderScenarioFileFrame(
      std::string(P2P_SOURCE_DIR) + "/config/scenarios/" + scenario_name + ".yaml", distance_m,
      width, height);
}

SensedScene senseScenarioFile(const std::string& path, double distance_m,
                              const sim::CameraModel& camera) {
  const auto scenario = world::loadScenario(path);
  if (!scenario.ok()) throw std::runtime_error(scenario.error());
  const world::Road& road = scenario->road;
  const auto ego_lane = road.laneAt({scenario->ego.x, scenario->ego.y});
  if (!ego_lane) throw std::runtime_error(path + ": ego start is not on a lane");
  // Stations grow along the map's centerline; ahead is the other way in a backward lane.
  const double ahead = ego_lane->lane->direction == world::LaneDirection::forward ? 1.0 : -1.0;
  double camera_station =
      road.locate({scenario->ego.x, scenario->ego.y}).station_m + ahead * camera.mount().forward_m;
  if (!scenario->obstacles.empty()) {
    const world::Obstacle& target = scenario->obstacles.front();
    camera_station = road.locate({target.pose.x, target.pose.y}).station_m -
                     ahead * (0.5 * target.length + distance_m);
  }
  SensedScene sensed{
      cv::Mat(),
      road.lanePoseAt(*ego_lane->lane, camera_station - ahead * camera.mount().forward_m),
      {},
      road,
      world::egoLaneDirection(scenario.value())};
  sensed.frame =
      sim::CameraRenderer(camera).render(road, scenario->obstacles, 0.0, sensed.vehicle_pose);
  std::vector<geometry::OrientedBox> boxes;
  for (const auto& obstacle : scenario->obstacles) boxes.push_back(obstacle.footprintAt(0.0));
  sim::Lidar lidar(sim::LidarConfig{});
  const auto sensor = geometry::offsetPose(sensed.vehicle_pose, lidar.config().mount_forward_m);
  sensed.scan_hits = lidar.scan(sensor, road, boxes, 0.0).hitPoints();
  return sensed;
}

cv::Mat shiftedPalette(const cv::Mat& frame, int hue_deg, double brightness, double noise_sigma) {
  cv::Mat hsv;
  cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
  for (int row = 0; row < hsv.rows; ++row) {
    for (int col = 0; col < hsv.cols; ++col) {
      auto& pixel = hsv.at<cv::Vec3b>(row, col);
      pixel[0] = static_cast<uchar>((pixel[0] + hue_deg / 2 + 180) % 180);
      pixel[2] = cv::saturate_cast<uchar>(pixel[2] * brightness);
    }
  }
  cv::Mat shifted;
  cv::cvtColor(hsv, shifted, cv::COLOR_HSV2BGR);
  cv::Mat noise(shifted.size(), CV_16SC3);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0, noise_sigma);
  shifted.convertTo(shifted, CV_16SC3);
  shifted += noise;
  shifted.convertTo(shifted, CV_8UC3);
  return shifted;
}

cv::Mat renderScenarioFileFrame(const std::string& path, double distance_m, int width, int height) {
  return senseScenarioFile(path, distance_m, sim::CameraModel::withResolution(width, height)).frame;
}

}  // namespace p2p::offline::testing
