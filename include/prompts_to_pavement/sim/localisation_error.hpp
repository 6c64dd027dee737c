#pragma once

#include <cstdint>
#include <random>

#include "prompts_to_pavement/geometry/pose2d.hpp"

namespace p2p::sim {

/// How wrong the stack's estimate of the car's pose is. Each axis (along the car, across it,
/// heading) is a first-order Gauss-Markov error, stationary at its standard deviation, so the
/// estimate drifts slowly as a localiser's does instead of jumping every step.
struct LocalisationNoise {
  double position_std_m = 0.0;
  double heading_std_rad = 0.0;
  double correlation_time_s = 2.0;

  bool active() const { return position_std_m > 0.0 || heading_std_rad > 0.0; }
};

/// The error process of LocalisationNoise, seeded: equal seeds give equal errors.
class LocalisationError {
 public:
  LocalisationError(const LocalisationNoise& noise, std::uint64_t seed);

  /// Advances the error by `dt_s`.
  void advance(double dt_s);
  /// `truth` as the stack sees it.
  geometry::Pose2D estimate(const geometry::Pose2D& truth) const;

 private:
  LocalisationNoise noise_;
  std::mt19937_64 rng_;
  double along_m_ = 0.0;
  double across_m_ = 0.0;
  double heading_rad_ = 0.0;
};

}  // namespace p2p::sim
