#pragma once

#include <memory>
#include <string>

#include "prompts_to_pavement/control/critic_data.hpp"
#include "prompts_to_pavement/control/mppi_settings.hpp"
#include "prompts_to_pavement/world/result.hpp"

namespace p2p::control {

/// One term of the MPPI cost. initialize() reads the critic's settings once; score() adds
/// the term for every sample to data.costs.
class CriticFunction {
 public:
  virtual ~CriticFunction() = default;
  virtual const char* name() const = 0;
  virtual void initialize(const MppiSettings& settings) = 0;
  virtual void score(CriticData& data) = 0;
};

/// The critic called `name` in config/mppi.yaml ("path_follow", "path_align", "goal",
/// "goal_angle", "obstacle", "constraint", "prefer_forward").
world::Result<std::unique_ptr<CriticFunction>> makeCritic(const std::string& name);

}  // namespace p2p::control
