#pragma once

#include "prompts_to_pavement/control/critic_function.hpp"

namespace p2p::control {

/// Close to the goal: mean (1 - cos) of the heading error to the goal's yaw.
class GoalAngleCritic : public CriticFunction {
 public:
  const char* name() const override { return "goal_angle"; }
  void initialize(const MppiSettings& settings) override { settings_ = settings.goal_angle; }
  void score(CriticData& data) override;

 private:
  GoalAngleSettings settings_;
};

}  // namespace p2p::control
