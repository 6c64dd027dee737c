#pragma once

#include <vector>

#include "prompts_to_pavement/control/critic_function.hpp"

namespace p2p::control {

struct DynamicObstacleSettings {
  double weight = 60.0;  ///< per metre of margin below repulsion_distance_m
  /// For a sample that touches a predicted box at the first scored state; one that touches
  /// it later pays the share of the horizon left from there.
  double collision_cost = 1.0e4;
  /// Footprint margins to a predicted box below this distance cost linearly. Oncoming
  /// traffic in its lane keeps about 1.44 m from the cover of a car centred in a 3.5 m lane,
  /// so it costs next to nothing; an oncoming car cutting into our lane pushes the car toward our
  /// lane's right side while it is still seconds away, so that it stops there clear of the car's
  /// sweep instead of being stopped by the collision monitor where it stands.
  double repulsion_distance_m = 1.5;
  /// Score every n-th state. 3 steps are 0.15 s: two cars closing at 24 m/s move 3.6 m
  /// against each other, less than the two lengths, so no crossing slips between them.
  int step_stride = 3;
};

/// The car's footprint (the costmap's circle cover) at every scored state against each
/// moving obstacle's box where constant velocity puts it at that state's time. A trajectory
/// that touches a box gets collision_cost, scaled by the share of the horizon left at the
/// first contact: the noise barely changes a sample's mean speed, so nearly every sample
/// meets an obstacle that crosses ahead, and only meeting it later, as the slower ones do,
/// tells MPPI to brake (a far prediction is also the least certain). Margins below
/// repulsion_distance_m cost linearly, summed over the obstacles. Without moving obstacles
/// it adds nothing.
class DynamicObstacleCritic : public CriticFunction {
 public:
  void initialize(const CriticParameters& parameters) override;
  void score(CriticData& data) override;

 private:
  /// A predicted obstacle box: centre, unit vector along its length, half sizes.
  struct BoxAt {
    float centre_x, centre_y, along_x, along_y, half_length, half_width;
  };

  /// nearest_squared_(i) = the squared distance from `box` to the nearest cover-circle centre
  /// of sample i at step t (0 inside the box).
  void updateNearestSquared(const Trajectories& trajectories, int t, const BoxAt& box,
                            const std::vector<double>& offsets);

  DynamicObstacleSettings settings_;
  // Per sample, kept between calls to spare the allocations.
  Eigen::ArrayXf first_contact_;    // in scored steps, interpolated
  Eigen::ArrayXf previous_margin_;  // nearest box, previous scored state
  Eigen::ArrayXf step_margin_;      // nearest box, this scored state
  Eigen::ArrayXf repulsion_;
  // One obstacle, one scored state: the rear axle's position and heading in the box's frame,
  // the nearest cover circle's squared distance and margin.
  Eigen::ArrayXf axle_along_, axle_across_, heading_along_, heading_across_;
  Eigen::ArrayXf nearest_squared_;
  Eigen::ArrayXf margin_;
};

}  // namespace p2p::control
