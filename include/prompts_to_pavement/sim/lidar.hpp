#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::sim {

struct LidarConfig {
  int beam_count = 360;
  double fov_rad = 6.283185307179586;  ///< centred on the sensor's forward axis
  /// Far enough to see traffic that could meet a pass, as long-range automotive LiDARs
  /// do: a pass of 45 to 60 m takes 14 to 18 s, in which a car at 10 m/s covers 140 to
  /// 180 m.
  double max_range_m = 250.0;
  double noise_std_m = 0.0;  ///< Gaussian range noise, seeded
  /// Chance that a beam which met something returns nothing (a dropped return), seeded.
  double dropout_probability = 0.0;
  double rate_hz = 10.0;
  double mount_forward_m = 1.5;  ///< ahead of the rear axle
};

/// A planar scan in the convention of sensor_msgs/LaserScan (REP 117): beam i points at
/// angle_min + i * angle_increment in the sensor frame; a beam without a return holds
/// +infinity.
struct LidarScan {
  double stamp_s = 0.0;
  geometry::Pose2D sensor_pose;  ///< world pose of the sensor when the scan was taken
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_max_m = 0.0;
  double period_s = 0.0;  ///< time to the next scan (1 / rate_hz); 0 when not scanning
  std::vector<float> ranges;

  /// World positions of the beams that returned.
  std::vector<geometry::Vec2> hitPoints() const;
};

/// Raycasts against obstacle boxes and the road edges (shoulder boundaries, as curbs): a
/// beam returns the nearest obstacle it meets, else the curb (a roof sensor sees a vehicle
/// over a curb), else nothing.
class Lidar {
 public:
  explicit Lidar(const LidarConfig& config, std::uint64_t seed = 0);

  const LidarConfig& config() const { return config_; }

  /// One scan from `sensor_pose` (world) against `boxes` (obstacle footprints now).
  LidarScan scan(const geometry::Pose2D& sensor_pose, const world::Road& road,
                 const std::vector<geometry::OrientedBox>& boxes, double stamp_s);

 private:
  LidarConfig config_;
  std::mt19937_64 rng_;
};

}  // namespace p2p::sim
