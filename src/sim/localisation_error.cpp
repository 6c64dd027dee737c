#include "prompts_to_pavement/sim/localisation_error.hpp"

#include <cmath>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::sim {

LocalisationError::LocalisationError(const LocalisationNoise& noise, std::uint64_t seed)
    : noise_(noise), rng_(seed) {
  if (!noise_.active()) return;
  // Drawn from the stationary distribution: the error at t = 0 is as large as later on.
  std::normal_distribution<double> unit(0.0, 1.0);
  along_m_ = noise_.position_std_m * unit(rng_);
  across_m_ = noise_.position_std_m * unit(rng_);
  heading_rad_ = noise_.heading_std_rad * unit(rng_);
}

void LocalisationError::advance(double dt_s) {
  if (!noise_.active() || dt_s <= 0.0) return;
  const double keep =
      noise_.correlation_time_s > 0.0 ? std::exp(-dt_s / noise_.correlation_time_s) : 0.0;
  const double innovation = std::sqrt(1.0 - keep * keep);
  std::normal_distribution<double> unit(0.0, 1.0);
  along_m_ = keep * along_m_ + innovation * noise_.position_std_m * unit(rng_);
  across_m_ = keep * across_m_ + innovation * noise_.position_std_m * unit(rng_);
  heading_rad_ = keep * heading_rad_ + innovation * noise_.heading_std_rad * unit(rng_);
}

geometry::Pose2D LocalisationError::estimate(const geometry::Pose2D& truth) const {
  const double c = std::cos(truth.yaw), s = std::sin(truth.yaw);
  return {truth.x + c * along_m_ - s * across_m_, truth.y + s * along_m_ + c * across_m_,
          geometry::normalizeAngle(truth.yaw + heading_rad_)};
}

}  // namespace p2p::sim
