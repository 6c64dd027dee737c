#include "prompts_to_pavement/control/critics/path_align_critic.hpp"

#include <algorithm>

#include "grid_lookup.hpp"

namespace p2p::control {

void PathAlignCritic::score(CriticData& data) {
  const PathTracker& path = data.path;
  const GridLookup distance(path.distanceField(), path.fieldGeometry(), path.fieldBand());
  const Trajectories& trajectories = data.trajectories;
  const int batch = static_cast<int>(trajectories.x.rows());
  const int steps = static_cast<int>(trajectories.x.cols());
  const int stride = std::max(1, settings_.step_stride);
  int scored = 0;
  float* costs = data.costs.data();
  const float weight = static_cast<float>(settings_.weight);
  for (int t = stride - 1; t < steps; t += stride) ++scored;
  const float per_step = weight / std::max(1, scored);
  for (int t = stride - 1; t < steps; t += stride) {
    const float* x = trajectories.x.col(t).data();
    const float* y = trajectories.y.col(t).data();
    for (int i = 0; i < batch; ++i) costs[i] += per_step * distance(x[i], y[i]);
  }
}

}  // namespace p2p::control
