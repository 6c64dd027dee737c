#pragma once

#include "prompts_to_pavement/control/critic_function.hpp"

namespace p2p::control {

struct PathAlignSettings {
  double weight = 4.0;
  int step_stride = 2;  ///< score every n-th step
};

/// Mean distance of each trajectory's states to the path (from the tracker's distance
/// grid): keeps the car on the planned line.
class PathAlignCritic : public CriticFunction {
 public:
  void initialize(const CriticParameters& parameters) override;
  void score(CriticData& data) override;

 private:
  PathAlignSettings settings_;
  Eigen::ArrayXi cells_;  // per sample, kept between calls to spare the allocation
};

}  // namespace p2p::control
