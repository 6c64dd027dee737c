#include "prompts_to_pavement/control/critic_function.hpp"

#include <functional>
#include <utility>

#include "prompts_to_pavement/control/critics/constraint_critic.hpp"
#include "prompts_to_pavement/control/critics/goal_angle_critic.hpp"
#include "prompts_to_pavement/control/critics/goal_critic.hpp"
#include "prompts_to_pavement/control/critics/obstacle_critic.hpp"
#include "prompts_to_pavement/control/critics/path_align_critic.hpp"
#include "prompts_to_pavement/control/critics/path_follow_critic.hpp"
#include "prompts_to_pavement/control/critics/prefer_forward_critic.hpp"

namespace p2p::control {

world::Result<std::unique_ptr<CriticFunction>> makeCritic(const std::string& name) {
  using Maker = std::function<std::unique_ptr<CriticFunction>()>;
  static const std::pair<const char*, Maker> kMakers[] = {
      {"path_follow", [] { return std::make_unique<PathFollowCritic>(); }},
      {"path_align", [] { return std::make_unique<PathAlignCritic>(); }},
      {"goal", [] { return std::make_unique<GoalCritic>(); }},
      {"goal_angle", [] { return std::make_unique<GoalAngleCritic>(); }},
      {"obstacle", [] { return std::make_unique<ObstacleCritic>(); }},
      {"constraint", [] { return std::make_unique<ConstraintCritic>(); }},
      {"prefer_forward", [] { return std::make_unique<PreferForwardCritic>(); }},
  };
  std::string known;
  for (const auto& [critic_name, make] : kMakers) {
    if (name == critic_name) return make();
    known += known.empty() ? critic_name : std::string(", ") + critic_name;
  }
  return world::Error{"unknown MPPI critic '" + name + "'; expected one of: " + known};
}

}  // namespace p2p::control
