#pragma once

#include "prompts_to_pavement/control/critic_function.hpp"

namespace p2p::control {

/// Near the target point (the goal, or the stopping point before a blockage): distance of
/// each trajectory's final state to it, plus a penalty for every state that runs past it
/// along the path, so that the car arrives and stops there.
class GoalCritic : public CriticFunction {
 public:
  const char* name() const override { return "goal"; }
  void initialize(const MppiSettings& settings) override { settings_ = settings.goal; }
  void score(CriticData& data) override;

 private:
  GoalSettings settings_;
};

}  // namespace p2p::control
