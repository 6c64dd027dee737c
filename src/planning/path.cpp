#include "prompts_to_pavement/planning/path.hpp"

#include <cmath>

namespace p2p::planning {

double Path::length() const {
  double total = 0.0;
  for (size_t i = 1; i < poses.size(); ++i) {
    total += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
  }
  return total;
}

}  // namespace p2p::planning
