#include "prompts_to_pavement/control/critics/goal_critic.hpp"

#include <cmath>

namespace p2p::control {

void GoalCritic::score(CriticData& data) {
  const geometry::Pose2D target = data.path.poseAt(data.target_station_m);
  const bool is_near =
      data.target_station_m - data.path.progressStation() < settings_.activation_distance_m ||
      std::hypot(target.x - data.pose.x, target.y - data.pose.y) < settings_.activation_distance_m;
  if (!is_near) return;
  const Trajectories& trajectories = data.trajectories;
  const auto dx = trajectories.x - static_cast<float>(target.x);
  const auto dy = trajectories.y - static_cast<float>(target.y);
  const float per_step = static_cast<float>(settings_.weight / trajectories.x.cols());
  data.costs += per_step * (dx * dx + dy * dy).sqrt().rowwise().sum();
}

}  // namespace p2p::control
