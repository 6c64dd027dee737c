#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "prompts_to_pavement/perception/tracker.hpp"
#include "prompts_to_pavement/sim/simulation.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::perception::test {

/// A two-lane road of `length_m` (ego lane right, oncoming left, 1 m shoulders) with the car
/// at (ego_x, ego_y) driving at ego_speed, and the obstacles given as YAML flow maps.
inline world::Scenario twoLaneScene(double length_m, double ego_x, double ego_y,
                                    const std::vector<std::string>& obstacles,
                                    double ego_speed = 0.0) {
  std::string yaml = "name: tracker_scene\nroad:\n  centerline: [[0, 0], [" +
                     std::to_string(length_m) +
                     ", 0]]\n  lanes:\n"
                     "    - {id: ego, offset: -1.75, width: 3.5, direction: forward}\n"
                     "    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}\n"
                     "  shoulder: 1\n  resolution: 0.2\n" +
                     "ego: {x: " + std::to_string(ego_x) + ", y: " + std::to_string(ego_y) +
                     ", yaw: 0, speed: " + std::to_string(ego_speed) +
                     "}\ngoal: {x: " + std::to_string(length_m - 5.0) +
                     ", y: -1.75, yaw: 0}\nobstacles:" + (obstacles.empty() ? " []\n" : "\n");
  for (const std::string& obstacle : obstacles) yaml += "  - " + obstacle + "\n";
  yaml += "expect: {baseline: success, agentic: success}\ntime_limit: 60\n";
  auto scenario = world::parseScenario(yaml, "tracker_scene");
  if (!scenario.ok()) ADD_FAILURE() << scenario.error();
  return std::move(scenario).value();
}

/// Returns of a scan on the carriageway (the curb left out, as nav::RoadPerception keeps
/// them), in beam order.
inline std::vector<geometry::Vec2> objectReturns(const sim::LidarScan& scan,
                                                 const world::Road& road) {
  return carriagewayReturns(road, scan.hitPoints(), 0.3);
}

/// The project's simulator with its LiDAR feeding a tracker on every scan; the car drives
/// straight at a set speed.
class ScanWorld {
 public:
  explicit ScanWorld(world::Scenario scenario, const TrackerSettings& settings = {})
      : sim_(scenario, world::VehicleParams{}), tracker_(scenario.road, settings) {
    feed();
  }

  /// Drives the car at `speed_m_s` for `duration_s`, feeding each new scan.
  void run(double duration_s, double speed_m_s = 0.0) {
    const double end = sim_.time() + duration_s - 1e-9;
    while (sim_.time() < end) {
      sim_.setCommand({speed_m_s, 0.0});
      sim_.step();
      if (feed() && on_scan_) on_scan_();
    }
  }
  /// Called after each scan the tracker got.
  template <typename Function>
  void onEachScan(Function&& function) {
    on_scan_ = std::forward<Function>(function);
  }

  const sim::Simulation& sim() const { return sim_; }
  const Tracker& tracker() const { return tracker_; }

 private:
  /// True when there was a new scan.
  bool feed() {
    if (sim_.scanCount() == fed_ || !sim_.latestScan()) return false;
    fed_ = sim_.scanCount();
    const sim::LidarScan& scan = *sim_.latestScan();
    tracker_.update(geometry::position(scan.sensor_pose), objectReturns(scan, sim_.scenario().road),
                    scan.stamp_s);
    return true;
  }

  sim::Simulation sim_;
  Tracker tracker_;
  std::uint64_t fed_ = 0;
  std::function<void()> on_scan_;
};

}  // namespace p2p::perception::test
