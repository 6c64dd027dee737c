#pragma once

#include "prompts_to_pavement/control/critic_function.hpp"

namespace p2p::control {

/// Soft limits the motion model does not clamp: speed above the current speed limit
/// (SetSpeedLimit), and curvature changing faster than the steering rate limit allows
/// (d kappa / dt <= max_steering_rate / wheelbase for small steering angles), which the car
/// would only follow with a lag.
class ConstraintCritic : public CriticFunction {
 public:
  const char* name() const override { return "constraint"; }
  void initialize(const MppiSettings& settings) override;
  void score(CriticData& data) override;

 private:
  ConstraintSettings settings_;
  float max_curvature_rate_ = 0.0f;  // 1/(m s)
};

}  // namespace p2p::control
