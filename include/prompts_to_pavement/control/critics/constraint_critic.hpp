#pragma once

#include "prompts_to_pavement/control/critic_function.hpp"

namespace p2p::control {

/// Soft limits the motion model does not clamp: speed above the current speed limit
/// (SetSpeedLimit) and lateral acceleration v * omega above the comfort limit. (The steering
/// angle limit itself is a hard clamp in the motion model.)
class ConstraintCritic : public CriticFunction {
 public:
  const char* name() const override { return "constraint"; }
  void initialize(const MppiSettings& settings) override { settings_ = settings.constraint; }
  void score(CriticData& data) override;

 private:
  ConstraintSettings settings_;
};

}  // namespace p2p::control
