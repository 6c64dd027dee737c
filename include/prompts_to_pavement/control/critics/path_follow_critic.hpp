#pragma once

#include "prompts_to_pavement/control/critic_function.hpp"

namespace p2p::control {

/// Pulls the end of each trajectory toward the path point one lookahead (reference speed
/// times lookahead_time_s) ahead of the car, capped at the target station: this is what
/// makes the car advance along the path at the reference speed. Inactive near the goal,
/// where the goal critics take over.
class PathFollowCritic : public CriticFunction {
 public:
  const char* name() const override { return "path_follow"; }
  void initialize(const MppiSettings& settings) override;
  void score(CriticData& data) override;

 private:
  PathFollowSettings settings_;
  double reference_speed_m_s_ = 0.0;
  double goal_activation_m_ = 0.0;
};

}  // namespace p2p::control
