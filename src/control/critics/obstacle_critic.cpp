#include "prompts_to_pavement/control/critics/obstacle_critic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../batch_loop.hpp"
#include "grid_lookup.hpp"

namespace p2p::control {

void ObstacleCritic::initialize(const CriticParameters& parameters) {
  const auto r = parameters.read(
      {"weight", "collision_cost", "repulsion_distance", "near_goal_distance", "step_stride"});
  settings_.weight = r.nonNegativeNumber("weight", settings_.weight);
  settings_.collision_cost = r.nonNegativeNumber("collision_cost", settings_.collision_cost);
  settings_.repulsion_distance_m =
      r.nonNegativeNumber("repulsion_distance", settings_.repulsion_distance_m);
  settings_.near_goal_distance_m =
      r.nonNegativeNumber("near_goal_distance", settings_.near_goal_distance_m);
  settings_.step_stride = r.positiveInteger("step_stride", settings_.step_stride);
}

namespace {

/// Over the scored steps, the smallest margin of each sample's footprint cover to the
/// nearest lethal cell and its summed repulsion within `repulsion_distance`.
P2P_BATCH_LOOP
int scoreSteps(const GridLookup& clearance, const Trajectories& trajectories,
               const planning::CircleCover& cover, int stride, float repulsion_distance,
               Eigen::ArrayXXi& cells, float* min_margin, float* repulsion) {
  const int batch = static_cast<int>(trajectories.x.rows());
  const int steps = static_cast<int>(trajectories.x.cols());
  const int circles = static_cast<int>(cover.offsets_m.size());
  const float radius = static_cast<float>(cover.radius_m);
  int scored = 0;
  for (int t = stride - 1; t < steps; t += stride, ++scored) {
    const float* x = trajectories.x.col(t).data();
    const float* y = trajectories.y.col(t).data();
    const float* c = trajectories.cos_yaw.col(t).data();
    const float* s = trajectories.sin_yaw.col(t).data();
    // The cells of every circle first (vectorised), then the reads.
    for (int k = 0; k < circles; ++k) {
      const float offset = static_cast<float>(cover.offsets_m[k]);
      int* cells_k = cells.col(k).data();
      for (int i = 0; i < batch; ++i) {
        cells_k[i] = clearance.cellOf(x[i] + offset * c[i], y[i] + offset * s[i]);
      }
    }
    for (int i = 0; i < batch; ++i) {
      float nearest = std::numeric_limits<float>::infinity();
      for (int k = 0; k < circles; ++k) nearest = std::min(nearest, clearance.valueAt(cells(i, k)));
      const float margin = nearest - radius;
      min_margin[i] = std::min(min_margin[i], margin);
      repulsion[i] += std::max(0.0f, repulsion_distance - margin);
    }
  }
  return scored;
}

}  // namespace

void ObstacleCritic::score(CriticData& data) {
  const planning::Costmap& costmap = data.costmap;
  const planning::CircleCover& cover = costmap.footprintCover();
  const GridLookup clearance(costmap.clearanceField(), costmap.geometry(), 0.0f);
  const int batch = static_cast<int>(data.trajectories.x.rows());
  min_margin_.setConstant(batch, std::numeric_limits<float>::infinity());
  repulsion_.setZero(batch);
  cells_.resize(batch, static_cast<int>(cover.offsets_m.size()));
  const int scored =
      scoreSteps(clearance, data.trajectories, cover, std::max(1, settings_.step_stride),
                 static_cast<float>(settings_.repulsion_distance_m), cells_, min_margin_.data(),
                 repulsion_.data());
  const float collision_cost = static_cast<float>(settings_.collision_cost);
  data.costs += (min_margin_ <= 0.0f).cast<float>() * collision_cost;
  const geometry::Pose2D& goal = data.path.goal();
  if (std::hypot(goal.x - data.pose.x, goal.y - data.pose.y) < settings_.near_goal_distance_m) {
    return;
  }
  const float per_step = static_cast<float>(settings_.weight) / std::max(1, scored);
  data.costs += per_step * repulsion_;
}

}  // namespace p2p::control
