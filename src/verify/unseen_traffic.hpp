#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "prompts_to_pavement/sim/simulation.hpp"
#include "prompts_to_pavement/verify/verifier.hpp"

namespace p2p::verify::detail {

/// Adds to `copy` the unseen traffic of CopySettings: in each of `lanes`, a car just beyond
/// the LiDAR's range driving toward the car, drawn from `rng`.
void addUnseenTraffic(WorldCopy& copy, const PerceivedWorld& world,
                      const std::vector<std::string>& lanes, const CopySettings& settings,
                      std::mt19937_64& rng);

/// The unseen traffic of a copy in its rollout: each car keeps its lane at its speed and, as
/// a driver would, edges past the car or brakes for it (CopySettings).
class UnseenTraffic {
 public:
  /// Starts every unseen car of `copy` down its lane in `simulation`, with a path that lasts
  /// past `time_limit_s`.
  UnseenTraffic(const world::Road& road, const WorldCopy& copy, sim::Simulation& simulation,
                double time_limit_s);

  /// Each driver, after its reaction time, edges past the car within its lane or, where the
  /// car leaves no room, brakes to a stop while the car blocks its lane within its stopping
  /// distance; it drives on at its speed once the lane is free again.
  void react();

 private:
  struct Driver {
    UnseenVehicle vehicle;
    const world::Lane* lane = nullptr;
    std::optional<double> noticed_at_s;
    /// What it does now: its line's offset from the centerline and whether it has stopped
    /// for the car.
    double offset_m = 0.0;
    bool yielding = false;
  };

  const world::Road& road_;
  const WorldCopy& copy_;
  sim::Simulation& simulation_;
  double path_end_s_ = 0.0;
  std::vector<Driver> drivers_;
};

}  // namespace p2p::verify::detail
