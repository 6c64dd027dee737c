#include "prompts_to_pavement/control/critics/dynamic_obstacle_critic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace p2p::control {

void DynamicObstacleCritic::initialize(const CriticParameters& parameters) {
  const auto r = parameters.read({"weight", "collision_cost", "repulsion_distance", "step_stride"});
  settings_.weight = r.nonNegativeNumber("weight", settings_.weight);
  settings_.collision_cost = r.nonNegativeNumber("collision_cost", settings_.collision_cost);
  settings_.repulsion_distance_m =
      r.nonNegativeNumber("repulsion_distance", settings_.repulsion_distance_m);
  settings_.step_stride = r.positiveInteger("step_stride", settings_.step_stride);
}

void DynamicObstacleCritic::updateNearestSquared(const Trajectories& trajectories, int t,
                                                 const BoxAt& box,
                                                 const std::vector<double>& offsets) {
  // A cover circle's centre lies `offset` along the heading from the rear axle, so in the
  // box's frame it is the axle's coordinates plus offset times the heading's: those come
  // first, then two multiply-adds per circle. Eigen expressions, so that the loops run on
  // vector min/max/sqrt, which plain loops here do not get (selects, errno).
  const auto dx = trajectories.x.col(t) - box.centre_x;
  const auto dy = trajectories.y.col(t) - box.centre_y;
  axle_along_ = dx * box.along_x + dy * box.along_y;
  axle_across_ = dy * box.along_x - dx * box.along_y;
  const auto c = trajectories.cos_yaw.col(t);
  const auto s = trajectories.sin_yaw.col(t);
  heading_along_ = c * box.along_x + s * box.along_y;
  heading_across_ = s * box.along_x - c * box.along_y;
  nearest_squared_.setConstant(axle_along_.size(), std::numeric_limits<float>::infinity());
  for (double offset_m : offsets) {
    const float offset = static_cast<float>(offset_m);
    nearest_squared_ = nearest_squared_.min(
        ((axle_along_ + offset * heading_along_).abs() - box.half_length).max(0.0f).square() +
        ((axle_across_ + offset * heading_across_).abs() - box.half_width).max(0.0f).square());
  }
}

void DynamicObstacleCritic::score(CriticData& data) {
  if (data.moving_obstacles.empty()) return;
  const planning::CircleCover& cover = data.costmap.footprintCover();
  const Trajectories& trajectories = data.trajectories;
  const int batch = static_cast<int>(trajectories.x.rows());
  const int steps = static_cast<int>(trajectories.x.cols());
  const int stride = settings_.step_stride;
  const float radius = static_cast<float>(cover.radius_m);
  const float repulsion_distance = static_cast<float>(settings_.repulsion_distance_m);
  float farthest_offset = 0.0f;
  for (double offset : cover.offsets_m) {
    farthest_offset = std::max(farthest_offset, static_cast<float>(std::abs(offset)));
  }
  // Scored steps are counted from 0; a sample that never touches a box keeps `never`.
  const float never = std::numeric_limits<float>::infinity();
  first_contact_.setConstant(batch, never);
  previous_margin_.setConstant(batch, never);
  repulsion_.setZero(batch);
  margin_.resize(batch);
  int scored = 0;
  for (int t = stride - 1; t < steps; t += stride, ++scored) {
    const float step = static_cast<float>(scored);
    const float min_x = trajectories.x.col(t).minCoeff(), max_x = trajectories.x.col(t).maxCoeff();
    const float min_y = trajectories.y.col(t).minCoeff(), max_y = trajectories.y.col(t).maxCoeff();
    const double time_s = (t + 1) * data.model_dt_s;
    step_margin_.setConstant(batch, never);
    for (const MovingObstacle& obstacle : data.moving_obstacles) {
      const geometry::Vec2 centre = obstacle.predictedPosition(time_s);
      const float half_length = static_cast<float>(0.5 * obstacle.length_m);
      const float half_width = static_cast<float>(0.5 * obstacle.width_m);
      // No sample's footprint comes within the repulsion distance of this box: skip the step.
      const float reach =
          std::hypot(half_length, half_width) + farthest_offset + radius + repulsion_distance;
      const float ox = static_cast<float>(centre.x());
      const float oy = static_cast<float>(centre.y());
      if (ox + reach < min_x || ox - reach > max_x || oy + reach < min_y || oy - reach > max_y) {
        continue;
      }
      const double yaw = obstacle.predictedYaw(time_s);
      const BoxAt box{ox,
                      oy,
                      static_cast<float>(std::cos(yaw)),
                      static_cast<float>(std::sin(yaw)),
                      half_length,
                      half_width};
      updateNearestSquared(trajectories, t, box, cover.offsets_m);
      margin_ = nearest_squared_.sqrt() - radius;
      step_margin_ = step_margin_.min(margin_);
      repulsion_ += (repulsion_distance - margin_).max(0.0f);
    }
    // The contact time in steps, where the margin crosses 0 between the previous scored state
    // and this one: continuous, so that a slightly slower sample always costs a little less.
    const auto crosses_from_outside = previous_margin_ > 0.0f && previous_margin_ < never;
    const auto contact =
        (step - 1.0f) +
        crosses_from_outside.select(previous_margin_ / (previous_margin_ - step_margin_), 1.0f);
    first_contact_ = (step_margin_ <= 0.0f).select(first_contact_.min(contact), first_contact_);
    previous_margin_ = step_margin_;
  }
  const float per_step = 1.0f / static_cast<float>(std::max(1, scored));
  data.costs += static_cast<float>(settings_.collision_cost) * per_step *
                (static_cast<float>(scored) - first_contact_).max(0.0f);
  data.costs += static_cast<float>(settings_.weight) * per_step * repulsion_;
}

}  // namespace p2p::control
