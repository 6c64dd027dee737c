#pragma once

#include "prompts_to_pavement/control/critic_function.hpp"

namespace p2p::control {

/// Penalises reverse speed, so the car backs up only when nothing forward is feasible.
class PreferForwardCritic : public CriticFunction {
 public:
  const char* name() const override { return "prefer_forward"; }
  void initialize(const MppiSettings& settings) override { settings_ = settings.prefer_forward; }
  void score(CriticData& data) override;

 private:
  PreferForwardSettings settings_;
};

}  // namespace p2p::control
